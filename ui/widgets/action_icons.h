// The application's own action icons, drawn as vector paths at the size
// asked for: sharp at every presentation zoom and device pixel ratio, in the
// palette's text colour (and its disabled colour), and with nothing to
// decode at start-up (the style's icons are PNG files in three sizes each,
// which took 6-8 ms of the first frame to read).
#pragma once

#include <QIcon>

namespace crashspeed::ui {

enum class ActionIcon {
    newCase,      // a sheet with a folded corner
    open,         // a folder
    save,         // a disk
    addToCase,    // a folder with a plus
    caseInfo,     // an "i" in a circle
    saveImage,    // a picture
    undo,         // an arrow turning back to the left
    redo,         // an arrow turning on to the right
    copyResults,  // two sheets
    reset,        // a circular arrow
    next,         // an arrow down
    previous,     // an arrow up
    warning,      // an amber triangle with "!" (its own colours)
    moreRight,    // a double chevron to the right (a toolbar's or menu bar's hidden rest)
    moreDown,     // a double chevron down
    range,        // a double arrow between two bars (a value's minimum and maximum)
    basis,        // a tag (where a value comes from)
    annexTable,   // a table of three columns with a heading row (GB/T 33195 Annex B)
};

QIcon actionIcon(ActionIcon which);

// The application's style: the platform's (Fusion offscreen and on most
// desktops), with the icons above for the style's standard pixmaps that the
// main window shows (the extension buttons of the menu bar and toolbars),
// whose PNG files the style would decode at start-up.
void installApplicationStyle();

} // namespace crashspeed::ui
