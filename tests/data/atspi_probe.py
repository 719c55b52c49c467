#!/usr/bin/python3
"""Reads eulerlab's window as a screen reader does, through AT-SPI (tests/screen_reader.rs).

Run inside a D-Bus session (dbus-run-session) on an X display: it turns the session's
accessibility on (org.a11y.Status IsEnabled and ScreenReaderEnabled, which is what makes
AccessKit's Linux adapter register the application on the AT-SPI bus), starts the window
(the command after its options), and through pyatspi

  1. finds the theta slider and reads its value, and the 3D view's image and its description;
  2. sets the slider's value as a screen reader does (AT-SPI Value.SetCurrentValue, which
     AccessKit turns into a SetValue action request), and reads both again;
  3. presses the Right arrow key on the window (xdotool through XTEST, the window focused
     first), which nudges theta by 1 degree, and reads the slider, the view and the live
     region ("what changed") again.

It writes one JSON object with what it saw at each step (to the file after --report, else to
stdout) and exits 0, or 1 with the reason in "error". It kills the window at the end either
way.

    dbus-run-session -- python3 tests/data/atspi_probe.py --report out.json eulerlab view
"""

import json
import os
import subprocess
import sys
import time

SET_TO = 50.0
# The roles of what a student operates, as AT-SPI names them: each must have a name.
CONTROLS = {
    "push button",
    "toggle button",
    "slider",
    "spin button",
    "check box",
    "radio button",
    "combo box",
    "entry",
    "text",
}
# What the application announced (AT-SPI object:announcement events, which AccessKit sends
# when a live region's text changes): what a screen reader speaks without being asked.
ANNOUNCEMENTS = []
TIMEOUT = float(os.environ.get("ATSPI_PROBE_TIMEOUT", "60"))


def enable_accessibility():
    """Starts the AT-SPI bus (D-Bus activation of at-spi-bus-launcher) and switches it on."""
    from gi.repository import Gio, GLib

    bus = Gio.bus_get_sync(Gio.BusType.SESSION, None)
    for prop in ("IsEnabled", "ScreenReaderEnabled"):
        bus.call_sync(
            "org.a11y.Bus",
            "/org/a11y/bus",
            "org.freedesktop.DBus.Properties",
            "Set",
            GLib.Variant("(ssv)", ("org.a11y.Status", prop, GLib.Variant("b", True))),
            None,
            Gio.DBusCallFlags.NONE,
            10000,
            None,
        )
    address = bus.call_sync(
        "org.a11y.Bus",
        "/org/a11y/bus",
        "org.a11y.Bus",
        "GetAddress",
        None,
        GLib.VariantType.new("(s)"),
        Gio.DBusCallFlags.NONE,
        10000,
        None,
    ).unpack()[0]
    return address


def walk(node, depth=0, limit=12):
    """Every accessible below `node` (itself included)."""
    yield node
    if depth >= limit:
        return
    try:
        count = node.childCount
    except Exception:
        return
    for i in range(count):
        try:
            child = node.getChildAtIndex(i)
        except Exception:
            continue
        if child is not None:
            yield from walk(child, depth + 1, limit)


def role_name(node):
    try:
        return node.getRoleName()
    except Exception:
        return "?"


def name_of(node):
    try:
        return node.name or ""
    except Exception:
        return ""


def find_app(pyatspi, pid):
    desktop = pyatspi.Registry.getDesktop(0)
    for i in range(desktop.childCount):
        app = desktop.getChildAtIndex(i)
        if app is None:
            continue
        try:
            if app.get_process_id() == pid:
                return app
        except Exception:
            pass
        for child in walk(app, limit=1):
            if name_of(child).startswith("eulerlab"):
                return app
    return None


def snapshot(app):
    """The theta slider's value, the view's name and description, the live region's text."""
    seen = {"slider": None, "view": None, "live": None, "roles": {}, "unnamed": []}
    for node in walk(app):
        role, name = role_name(node), name_of(node)
        seen["roles"][role] = seen["roles"].get(role, 0) + 1
        if role in CONTROLS and not name.strip():
            seen["unnamed"].append(role)
        if role == "slider" and name == "θ" and seen["slider"] is None:
            value = node.queryValue()
            seen["slider"] = {
                "name": name,
                "value": value.currentValue,
                "min": value.minimumValue,
                "max": value.maximumValue,
                "node": node,
            }
        elif role == "image" and name.startswith("3D view") and seen["view"] is None:
            seen["view"] = {"name": name, "description": node.description}
        elif role == "status bar" and seen["live"] is None:
            seen["live"] = {"text": name}
    seen["announcements"] = list(ANNOUNCEMENTS)
    return seen


def public(seen):
    out = {k: v for k, v in seen.items() if k != "slider"}
    if seen["slider"] is not None:
        out["slider"] = {k: v for k, v in seen["slider"].items() if k != "node"}
    return out


def wait_for(app, ready, what):
    deadline = time.monotonic() + TIMEOUT
    seen = None
    while time.monotonic() < deadline:
        pump_events()
        try:
            seen = snapshot(app)
            if ready(seen):
                return seen
        except Exception as e:  # the tree changes under the walk: read it again
            seen = {"error": repr(e)}
        time.sleep(0.2)
    raise TimeoutError(f"{what}; last seen: {json.dumps(public(seen) if seen and 'roles' in seen else seen, ensure_ascii=False)}")


def pump_events():
    """Delivers the AT-SPI events that have come (the announcements)."""
    from gi.repository import GLib

    context = GLib.MainContext.default()
    while context.pending():
        context.iteration(False)


def listen_for_announcements(pyatspi):
    def heard(event):
        ANNOUNCEMENTS.append(str(event.any_data))

    pyatspi.Registry.registerEventListener(heard, "object:announcement")


def focus_window(window_pid):
    """The X window of the process `window_pid`, given the keyboard's focus; its id."""
    ids = subprocess.run(
        ["xdotool", "search", "--sync", "--pid", str(window_pid)],
        capture_output=True,
        text=True,
        timeout=20,
    ).stdout.split()
    if not ids:
        raise RuntimeError("xdotool found no window of the application")
    subprocess.run(["xdotool", "windowfocus", "--sync", ids[-1]], check=True, timeout=20)
    time.sleep(0.3)
    return ids[-1]


def press_right(window_pid):
    """Right arrow on the window, through XTEST (as a keyboard would)."""
    focus_window(window_pid)
    subprocess.run(["xdotool", "key", "Right"], check=True, timeout=20)


def main():
    args = sys.argv[1:]
    report_path = None
    if args[:1] == ["--report"]:
        report_path, args = args[1], args[2:]
    command = args
    report = {"steps": []}
    window = None
    started = time.monotonic()
    try:
        report["a11y_bus"] = enable_accessibility()
        import pyatspi

        listen_for_announcements(pyatspi)
        window = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        deadline = time.monotonic() + TIMEOUT
        app = None
        while app is None and time.monotonic() < deadline:
            if window.poll() is not None:
                raise RuntimeError(f"the window exited: {window.stderr.read().decode()}")
            app = find_app(pyatspi, window.pid)
            if app is None:
                time.sleep(0.2)
        if app is None:
            raise TimeoutError("the application never showed on the AT-SPI bus")
        report["app"] = {"name": name_of(app), "toolkit": getattr(app, "toolkitName", "")}

        first = wait_for(
            app,
            lambda s: s["slider"] is not None and s["view"] is not None,
            "no θ slider and 3D view in the tree",
        )
        report["steps"].append({"step": "opened", **public(first)})
        before_description = first["view"]["description"]

        first["slider"]["node"].queryValue().currentValue = SET_TO
        second = wait_for(
            app,
            lambda s: s["slider"] is not None
            and abs(s["slider"]["value"] - SET_TO) < 1e-6
            and s["view"] is not None
            and s["view"]["description"] != before_description,
            f"the slider set to {SET_TO} through AT-SPI did not change the slider and the view",
        )
        report["steps"].append({"step": f"Value.SetCurrentValue({SET_TO})", **public(second)})

        press_right(window.pid)
        third = wait_for(
            app,
            lambda s: s["slider"] is not None
            and abs(s["slider"]["value"] - (SET_TO + 1)) < 1e-6
            and s["view"] is not None
            and s["view"]["description"] != second["view"]["description"]
            and s["live"] is not None
            and s["live"]["text"].startswith(f"θ = {SET_TO + 1:g}°")
            and any(a.startswith(f"θ = {SET_TO + 1:g}°") for a in s["announcements"]),
            "the Right key did not nudge θ by 1° in the slider, the view and the live region",
        )
        report["steps"].append({"step": "key Right", **public(third)})
        report["ok"] = True
    except Exception as e:
        report["ok"] = False
        report["error"] = f"{type(e).__name__}: {e}"
    finally:
        if window is not None:
            window.kill()
            window.wait()
        report["seconds"] = round(time.monotonic() - started, 2)
    text = json.dumps(report, ensure_ascii=False, indent=1)
    if report_path is None:
        print(text)
    else:
        # A file, not stdout: the AT-SPI registry daemon, started by D-Bus, shares stdout.
        with open(report_path, "w", encoding="utf-8") as f:
            f.write(text)
    return 0 if report["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
