#!/usr/bin/python3
"""Walks CrashSpeed's accessibility tree through AT-SPI (a11y_check.sh).

Fails (exit 1) when a control -- button, edit, combo box, check box, radio
button, tab, menu item, table, tree, list, spin box, slider -- has an empty
name, or when any name or description contains an HTML tag (a screen
reader would read the tags out). Hidden subtrees (the other panels of a
stack, closed menus' windows) are skipped, except the menus of the menu
bar, whose items are walked. Prints every failure with its path.
"""
import argparse
import re
import sys
import time

import pyatspi

CONTROLS = {
    pyatspi.ROLE_PUSH_BUTTON, pyatspi.ROLE_TOGGLE_BUTTON, pyatspi.ROLE_CHECK_BOX,
    pyatspi.ROLE_RADIO_BUTTON, pyatspi.ROLE_TEXT, pyatspi.ROLE_ENTRY,
    pyatspi.ROLE_PASSWORD_TEXT, pyatspi.ROLE_COMBO_BOX, pyatspi.ROLE_PAGE_TAB,
    pyatspi.ROLE_MENU_ITEM, pyatspi.ROLE_CHECK_MENU_ITEM, pyatspi.ROLE_RADIO_MENU_ITEM,
    pyatspi.ROLE_MENU, pyatspi.ROLE_TABLE, pyatspi.ROLE_TREE_TABLE, pyatspi.ROLE_TREE,
    pyatspi.ROLE_LIST, pyatspi.ROLE_SPIN_BUTTON, pyatspi.ROLE_SLIDER,
}
MENUS = {pyatspi.ROLE_MENU_BAR, pyatspi.ROLE_MENU, pyatspi.ROLE_MENU_ITEM,
         pyatspi.ROLE_CHECK_MENU_ITEM, pyatspi.ROLE_RADIO_MENU_ITEM}
TAG = re.compile(r"<\s*/?\s*[A-Za-z][A-Za-z0-9]*(\s[^<>]*)?/?\s*>|&(lt|gt|amp|nbsp);")


def find_application(pid, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        desktop = pyatspi.Registry.getDesktop(0)
        for app in desktop:
            try:
                if app is not None and app.get_process_id() == pid and app.childCount > 0:
                    frame = app.getChildAtIndex(0)
                    # Wait until the window shows its panel (the case opened).
                    if frame is not None and frame.childCount > 0:
                        return app
            except Exception:  # an application going away while listed
                continue
        time.sleep(0.2)
    return None


def label(node):
    try:
        return "%s %r" % (node.getRoleName(), node.name)
    except Exception:
        return "?"


def walk(node, path, failures, counts, in_menu=False):
    try:
        role = node.getRole()
        name = node.name or ""
        description = node.description or ""
        states = node.getState()
    except Exception:
        return
    showing = states.contains(pyatspi.STATE_SHOWING)
    menu = in_menu or role in MENUS
    if not showing and not menu:
        return
    here = path + [label(node)]
    if role in CONTROLS:
        counts[0] += 1
        if not name.strip():
            failures.append("empty name: " + " > ".join(here[-4:]))
    for what, text in (("name", name), ("description", description)):
        if TAG.search(text):
            failures.append("HTML in %s: %s: %r" % (what, " > ".join(here[-3:]), text[:160]))
    # A table's cells are its contents, not controls: only the table is checked.
    if role in (pyatspi.ROLE_TABLE, pyatspi.ROLE_TREE_TABLE):
        return
    try:
        children = [node.getChildAtIndex(i) for i in range(node.childCount)]
    except Exception:
        return
    for child in children:
        if child is not None:
            walk(child, here, failures, counts, menu)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--pid", type=int, required=True)
    parser.add_argument("--timeout", type=float, default=20.0)
    args = parser.parse_args()
    start = time.monotonic()
    app = find_application(args.pid, args.timeout)
    if app is None:
        print("a11y: no accessible application with pid %d within %.0f s" % (args.pid, args.timeout))
        return 1
    time.sleep(0.5)  # the case's calculations and the first panel's results
    failures = []
    counts = [0]
    walk(app, [], failures, counts)
    elapsed = time.monotonic() - start
    print("a11y: %d controls checked in %.1f s" % (counts[0], elapsed))
    for failure in failures:
        print("a11y: " + failure)
    if counts[0] < 20:
        print("a11y: too few controls: the window was not walked")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
