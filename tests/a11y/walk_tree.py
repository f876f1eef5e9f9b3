#!/usr/bin/python3
"""Walks CrashSpeed's accessibility tree through AT-SPI (a11y_check.sh).

Fails (exit 1) when a control -- button, edit, combo box, check box, radio
button, tab, menu item, table, tree, list, spin box, slider -- has an empty
name, or when any name or description contains an HTML tag (a screen
reader would read the tags out). Hidden subtrees (the other panels of a
stack, closed menus' windows) are skipped, except the menus of the menu
bar, whose items are walked. Then each tab of the panel is pressed and its
page walked, and the user guide is opened (the menu item whose key is F1)
and its window walked. Prints every failure once, with its path.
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


def walk(node, path, failures, counts, in_menu=False, menus=True):
    try:
        role = node.getRole()
        name = node.name or ""
        description = node.description or ""
        states = node.getState()
    except Exception:
        return
    showing = states.contains(pyatspi.STATE_SHOWING)
    menu = in_menu or role in MENUS
    if (not showing and not menu) or (menu and not menus):
        return
    here = path + [label(node)]
    if role in CONTROLS:
        counts[0] += 1
        counts[1][node.getRoleName()] = counts[1].get(node.getRoleName(), 0) + 1
        if not name.strip():
            failures.append("empty name: " + " > ".join(here[-6:]))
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
            walk(child, here, failures, counts, menu, menus)


def find_all(node, role, found):
    try:
        if node.getRole() == role and node.getState().contains(pyatspi.STATE_SHOWING):
            found.append(node)
        children = [node.getChildAtIndex(i) for i in range(node.childCount)]
    except Exception:
        return found
    for child in children:
        if child is not None:
            find_all(child, role, found)
    return found


def press(node):
    try:
        action = node.queryAction()
        action.doAction(0)
        return True
    except Exception:
        return False


def menu_item_with_key(node, key):
    try:
        role = node.getRole()
        if role == pyatspi.ROLE_MENU_ITEM:
            action = node.queryAction()
            if any(action.getKeyBinding(i) == key for i in range(action.nActions)):
                return node
        children = [node.getChildAtIndex(i) for i in range(node.childCount)]
    except Exception:
        return None
    for child in children:
        if child is not None:
            found = menu_item_with_key(child, key)
            if found is not None:
                return found
    return None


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
    found = time.monotonic() - start
    time.sleep(0.5)  # the case's calculations and the first panel's results
    failures = []
    counts = [0, {}]
    walk(app, [], failures, counts)
    phases = ["window %.1f s" % (time.monotonic() - start - found)]
    # Each tab's page: the charts, the Uncertainty tab, the calculation steps.
    for tab in find_all(app, pyatspi.ROLE_PAGE_TAB, []):
        if press(tab):
            time.sleep(0.1)
            # The tab widget (the tab list's parent): its page, not the whole window again.
            try:
                widget = tab.parent.parent
            except Exception:
                widget = None
            if widget is not None:
                walk(widget, [label(widget)], failures, counts, menus=False)
    phases.append("tabs %.1f s" % (time.monotonic() - start - found))
    # The user guide (F1).
    guide = menu_item_with_key(app, "F1")
    if guide is None or not press(guide):
        failures.append("no menu item with the key F1 (Help > User Guide)")
    else:
        deadline = time.monotonic() + 5
        while app.childCount < 2 and time.monotonic() < deadline:
            time.sleep(0.1)
        if app.childCount < 2:
            failures.append("the user guide's window did not open")
        else:
            time.sleep(0.3)
            for i in range(1, app.childCount):
                walk(app.getChildAtIndex(i), [], failures, counts, menus=False)
    phases.append("guide %.1f s" % (time.monotonic() - start - found))
    failures = list(dict.fromkeys(failures))
    elapsed = time.monotonic() - start
    print("a11y: %d controls checked in %.1f s, the window found after %.1f s; %s (%s)" % (
        counts[0], elapsed, found, ", ".join(phases), ", ".join("%s %d" % kv for kv in sorted(counts[1].items()))))
    for failure in failures:
        print("a11y: " + failure)
    if counts[0] < 20:
        print("a11y: too few controls: the window was not walked")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
