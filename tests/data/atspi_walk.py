#!/usr/bin/python3
"""Walks eulerlab's windows as a screen-reader user does, through AT-SPI and the keyboard
only (tests/screen_reader.rs). Run it as atspi_probe.py is run, inside a D-Bus session on an
X display:

    dbus-run-session -- python3 tests/data/atspi_walk.py --report out.json --plan plan.json

The plan (written by the test, which knows each exercise's answer) lists scenarios, each with
the window's command:

  practice  for each exercise, in the window's order: its heading; a wrong answer, then the
            right one, typed into its fields (focused through AT-SPI, typed with xdotool,
            Return) or, for find the angles, set on the sliders through AT-SPI's Value; what
            was announced at each step; then Next, clicked through AT-SPI's Action.
  lesson    the step's heading, PageDown, the next step's heading and what was announced.
  escape    each kind of control focused through AT-SPI, Esc pressed: the window stays; then
            Ctrl+Q closes it with status 0.
  focus     Tab pressed until each named control has the focus; where it then is on the screen
            against the window. Also the combo boxes' and sections' names, descriptions and
            states, and the sliders' descriptions (their value texts).
  keyboard  practice with xdotool's keys alone (Tab, typing, Return, Space): each exercise
            solved and Next pressed, with screenshots of a control with and without the focus.

It writes one JSON object (to the file after --report): per scenario what it saw, and "ok",
or "error" with the reason; it exits 0 when every scenario ran, else 1.
"""

import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import atspi_probe as probe  # noqa: E402

STEP_TIMEOUT = probe.TIMEOUT


class Window:
    """A window of the application, its accessible and its X window id."""

    def __init__(self, pyatspi, command):
        self.pyatspi = pyatspi
        self.process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        deadline = time.monotonic() + STEP_TIMEOUT
        self.app = None
        while self.app is None and time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"the window exited: {self.process.stderr.read().decode()}")
            self.app = probe.find_app(pyatspi, self.process.pid)
            if self.app is None:
                time.sleep(0.2)
        if self.app is None:
            raise TimeoutError(f"{command[1:3]} never showed on the AT-SPI bus")
        self.xid = probe.focus_window(self.process.pid)

    def close(self):
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()

    def alive(self):
        return self.process.poll() is None

    def nodes(self):
        return list(probe.walk(self.app, limit=20))

    def find(self, role, name=None, prefix=None):
        """The first accessible of `role` named `name` (or starting with `prefix`), waited for."""
        deadline = time.monotonic() + STEP_TIMEOUT
        while time.monotonic() < deadline:
            probe.pump_events()
            try:
                for node in self.nodes():
                    if probe.role_name(node) != role:
                        continue
                    n = probe.name_of(node)
                    if (name is None or n == name) and (prefix is None or n.startswith(prefix)):
                        return node
            except Exception:
                pass  # the tree changed under the walk: read it again
            time.sleep(0.2)
        raise TimeoutError(f"no {role} named {name or prefix!r}")

    def key(self, *keys):
        subprocess.run(["xdotool", "key", "--window", self.xid, *keys], check=True, timeout=20)

    def type(self, text):
        subprocess.run(
            ["xdotool", "type", "--delay", "30", "--window", self.xid, "--", text], check=True, timeout=60
        )


def focused(pyatspi, node):
    try:
        return node.getState().contains(pyatspi.STATE_FOCUSED)
    except Exception:
        return False


def states(pyatspi, node):
    names = {
        "pressed": pyatspi.STATE_PRESSED,
        "checked": pyatspi.STATE_CHECKED,
        "focused": pyatspi.STATE_FOCUSED,
        "showing": pyatspi.STATE_SHOWING,
    }
    state = node.getState()
    return sorted(k for k, v in names.items() if state.contains(v))


def grab_focus(pyatspi, node):
    node.queryComponent().grabFocus()
    wait(lambda: focused(pyatspi, node), f"{probe.name_of(node)} never took the focus")


def wait(ready, what, timeout=STEP_TIMEOUT):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        probe.pump_events()
        try:
            if ready():
                return
        except Exception:
            pass
        time.sleep(0.1)
    raise TimeoutError(what)


def heard_since(mark):
    return probe.ANNOUNCEMENTS[mark:]


def wait_heard(mark, starts, what):
    """Waits until an announcement after `mark` starts with `starts`; the announcements since."""
    wait(lambda: any(a.startswith(starts) for a in heard_since(mark)), f"{what}: {heard_since(mark)}")
    return heard_since(mark)


def extents(pyatspi, node):
    x, y, w, h = node.queryComponent().getExtents(pyatspi.DESKTOP_COORDS)
    return [x, y, w, h]


def practice(pyatspi, scenario):
    window = Window(pyatspi, scenario["command"])
    seen = []
    try:
        for exercise in scenario["exercises"]:
            mark = len(probe.ANNOUNCEMENTS)
            heading = window.find("heading", name=exercise["heading"])
            step = {"heading": probe.name_of(heading)}
            if "sliders" in exercise:
                for values, label in ((exercise["wrong_sliders"], "wrong"), (exercise["sliders"], "right")):
                    mark = len(probe.ANNOUNCEMENTS)
                    for name, value in values.items():
                        window.find("slider", name=name).queryValue().currentValue = value
                        time.sleep(0.3)
                    if label == "right":
                        step["right"] = wait_heard(mark, "Solved", "the solved sliders not announced")
                    else:
                        time.sleep(1.0)
                        probe.pump_events()
                        step["wrong"] = heard_since(mark)
            else:
                for typed, label in ((exercise["wrong"], "wrong"), (exercise["right"], "right")):
                    mark = len(probe.ANNOUNCEMENTS)
                    for field, text in typed:
                        entry = window.find("entry", name=field)
                        grab_focus(pyatspi, entry)
                        window.key("ctrl+a")
                        window.type(text)
                    window.key("Return")
                    if label == "right":
                        step["right"] = wait_heard(mark, "Solved", "the right answer not announced")
                    else:
                        wait(lambda: heard_since(mark), "the wrong answer's feedback not announced")
                        step["wrong"] = heard_since(mark)
                    # The focus stays in the field the student typed in.
                    step[f"{label}_focus_kept"] = focused(pyatspi, entry)
            step["before_solved"] = probe.ANNOUNCEMENTS[:]
            live = [n for n in window.nodes() if probe.role_name(n) == "status bar"]
            step["live"] = [probe.name_of(n) for n in live]
            seen.append(step)
            mark = len(probe.ANNOUNCEMENTS)
            window.find("push button", name="Next").queryAction().doAction(0)
            step["next"] = wait_heard(mark, "Exercise ", "the next exercise not announced")
        return {"exercises": seen, "all_heard": probe.ANNOUNCEMENTS[:]}
    finally:
        window.close()


def lesson(pyatspi, scenario):
    window = Window(pyatspi, scenario["command"])
    try:
        # The heading is one node whose name changes with the step: read it at once.
        first = probe.name_of(window.find("heading", name=scenario["titles"][0]))
        mark = len(probe.ANNOUNCEMENTS)
        window.key("Next")
        second = probe.name_of(window.find("heading", name=scenario["titles"][1]))
        heard = wait_heard(mark, "step 2 of", "the new step not announced")
        return {"headings": [first, second], "heard": heard}
    finally:
        window.close()


def escape(pyatspi, scenario):
    window = Window(pyatspi, scenario["command"])
    kept = []
    try:
        for role, name in scenario["controls"]:
            node = window.find(role, name=name)
            grab_focus(pyatspi, node)
            window.key("Escape")
            time.sleep(0.8)
            kept.append({"role": role, "name": name, "window_stays": window.alive()})
            if not window.alive():
                break
        window.key("ctrl+q")
        deadline = time.monotonic() + 20
        while window.alive() and time.monotonic() < deadline:
            time.sleep(0.1)
        return {"escape": kept, "ctrl_q_status": window.process.poll()}
    finally:
        window.close()


def focus(pyatspi, scenario):
    window = Window(pyatspi, scenario["command"])
    try:
        frame = window.find("frame")
        seen = {"window": extents(pyatspi, frame), "frame": probe.name_of(frame), "controls": []}
        view = window.find("image", prefix="3D view")
        seen["view"] = probe.name_of(view)
        targets = list(scenario["tab_to"])
        presses = 0
        while targets and presses < 150:
            window.key("Tab")
            presses += 1
            time.sleep(0.12)
            probe.pump_events()
            now = None
            for node in window.nodes():
                if focused(pyatspi, node) and probe.role_name(node) != "frame":
                    now = node
                    break
            if now is not None and probe.name_of(now) == targets[0]:
                time.sleep(0.5)  # the scroll to it takes a frame or two
                probe.pump_events()
                seen["controls"].append(
                    {
                        "name": targets.pop(0),
                        "tabs": presses,
                        "extents": extents(pyatspi, now),
                        "states": states(pyatspi, now),
                    }
                )
        seen["not_reached"] = targets
        described = []
        for node in window.nodes():
            role = probe.role_name(node)
            if role in ("combo box", "toggle button", "slider"):
                described.append(
                    {
                        "role": role,
                        "name": probe.name_of(node),
                        "description": node.description,
                        "states": states(pyatspi, node),
                    }
                )
        seen["described"] = described
        return seen
    finally:
        window.close()


def focused_node(pyatspi, window):
    for node in window.nodes():
        if focused(pyatspi, node) and probe.role_name(node) not in ("frame", "application"):
            return node
    return None


def tab_to(pyatspi, window, role, name, limit=150):
    """Presses Tab until the control of `role` named `name` has the focus; it and the presses."""
    for presses in range(1, limit + 1):
        window.key("Tab")
        time.sleep(0.12)
        probe.pump_events()
        node = focused_node(pyatspi, window)
        if node is not None and probe.role_name(node) == role and probe.name_of(node) == name:
            time.sleep(0.4)  # scrolled to and drawn with its focus ring
            return node, presses
    raise TimeoutError(f"Tab never reached the {role} {name}")


def screenshot(scenario, name):
    """The whole X screen as a PNG (through Pillow, in the Python the plan names)."""
    path = os.path.join(scenario["out"], f"{name}.png")
    grab = "import os, sys; from PIL import ImageGrab; ImageGrab.grab(xdisplay=os.environ['DISPLAY']).save(sys.argv[1])"
    subprocess.run([scenario["screenshot_python"], "-c", grab, path], check=True, timeout=30)
    return path


def keyboard(pyatspi, scenario):
    """Practice with the keyboard alone: Tab to each field, type, Return; Tab to Next, Space.
    AT-SPI only watches (the focus, what is heard). Screenshots of a control with the focus
    and of the same control once Tab has moved on, for the focus ring."""
    window = Window(pyatspi, scenario["command"])
    seen, rings = [], []
    try:
        # A section's header, which egui marks only by darker text.
        for role, name in scenario.get("rings", []):
            node, _ = tab_to(pyatspi, window, role, name)
            ring = {"name": f"{role} {name}", "extents": extents(pyatspi, node)}
            ring["focused"] = screenshot(scenario, f"{role}-focused")
            window.key("Tab")
            time.sleep(0.4)
            ring["unfocused"] = screenshot(scenario, f"{role}-unfocused")
            rings.append(ring)
        for number, exercise in enumerate(scenario["exercises"]):
            mark = len(probe.ANNOUNCEMENTS)
            heading = probe.name_of(window.find("heading", name=exercise["heading"]))
            fields = (
                [("spin button", n, f"{v:.4f}") for n, v in exercise["sliders"].items()]
                if "sliders" in exercise
                else [("entry", field, text) for field, text in exercise["right"]]
            )
            presses = 0
            step_kept = []
            for i, (role, name, text) in enumerate(fields):
                node, n = tab_to(pyatspi, window, role, name)
                presses += n
                if i == 0:
                    ring = {"name": f"{role} {name}", "extents": extents(pyatspi, node)}
                    ring["focused"] = screenshot(scenario, f"{number}-focused")
                window.key("ctrl+a")
                window.type(text)
                if role == "spin button":
                    window.key("Return")
                    time.sleep(0.3)
                    probe.pump_events()
                    kept = focused_node(pyatspi, window)
                    step_kept.append(kept is not None and probe.name_of(kept) == name)
                if i == 0:
                    # The next control takes the focus; this one is drawn without it.
                    window.key("Tab")
                    time.sleep(0.4)
                    ring["unfocused"] = screenshot(scenario, f"{number}-unfocused")
                    rings.append(ring)
            if fields[-1][0] == "entry":
                window.key("Return")
            solved = wait_heard(mark, "Solved", f"{heading}: not solved from the keyboard")
            mark = len(probe.ANNOUNCEMENTS)
            node, n = tab_to(pyatspi, window, "push button", "Next")
            presses += n
            window.key("space")
            nxt = wait_heard(mark, "Exercise ", "Next from the keyboard")
            seen.append({"heading": heading, "tabs": presses, "solved": solved, "next": nxt,
                         "focus_kept_after_return": step_kept})
        return {"exercises": seen, "rings": rings}
    finally:
        window.close()


SCENARIOS = {
    "practice": practice,
    "lesson": lesson,
    "escape": escape,
    "focus": focus,
    "keyboard": keyboard,
}


def main():
    args = sys.argv[1:]
    report_path = args[args.index("--report") + 1]
    with open(args[args.index("--plan") + 1], encoding="utf-8") as f:
        plan = json.load(f)
    report = {"scenarios": {}}
    started = time.monotonic()
    try:
        report["a11y_bus"] = probe.enable_accessibility()
        import pyatspi

        probe.listen_for_announcements(pyatspi)
        for scenario in plan["scenarios"]:
            at = time.monotonic()
            try:
                result = SCENARIOS[scenario["name"]](pyatspi, scenario)
                result["ok"] = True
            except Exception as e:
                result = {"ok": False, "error": f"{type(e).__name__}: {e}"}
            result["seconds"] = round(time.monotonic() - at, 2)
            report["scenarios"][scenario["name"]] = result
        report["ok"] = all(s["ok"] for s in report["scenarios"].values())
    except Exception as e:
        report["ok"] = False
        report["error"] = f"{type(e).__name__}: {e}"
    report["seconds"] = round(time.monotonic() - started, 2)
    with open(report_path, "w", encoding="utf-8") as f:
        f.write(json.dumps(report, ensure_ascii=False, indent=1))
    return 0 if report["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
