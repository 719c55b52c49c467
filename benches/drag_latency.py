"""From a slider drag to the first changed frame, in the real window, as the X server sees it.

Presses the mouse on the θ slider of a running `eulerlab view` window (through XTest, as a
real pointer would), then moves it a few pixels at a time. After each move it reads the
θ value box (a few hundred pixels) back from the X server, as fast as it can, until those
pixels change: the time from the move to that read is the latency to the first frame that
shows the drag (the value box is painted in the same frame as the 3D view). Between moves
it waits, so each move starts from a settled window.

Usage: python drag_latency.py [MOVES]   (DISPLAY set to the window's display)
Needs python-xlib: python3 -m venv /tmp/py && /tmp/py/bin/pip install python-xlib
"""

import statistics
import sys
import time

from Xlib import X, display
from Xlib.ext import xtest

# Where the θ slider's track and its value box are in the window (1280×800, the standard
# panel at its default width), in window pixels.
SLIDER_Y = 129
SLIDER_START_X = 60
VALUE_BOX = (250, 120, 56, 18)  # x, y, width, height
STEP_PX = 3
TIMEOUT_S = 2.0


def find_window(root, name):
    """The top-level window whose name contains `name`, and its origin on the screen."""
    for child in root.query_tree().children:
        try:
            title = child.get_wm_name() or ""
        except Exception:
            continue
        if name in title:
            origin = child.translate_coords(root, 0, 0)
            return child, (-origin.x, -origin.y)
    return None, None


def value_box(root, origin):
    x, y, w, h = VALUE_BOX
    return root.get_image(origin[0] + x, origin[1] + y, w, h, X.ZPixmap, 0xFFFFFFFF).data


def main():
    moves = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    d = display.Display()
    root = d.screen().root
    window, origin = find_window(root, "eulerlab")
    if window is None:
        sys.exit("drag_latency: no eulerlab window on this display")
    x, y = origin[0] + SLIDER_START_X, origin[1] + SLIDER_Y
    xtest.fake_input(d, X.MotionNotify, x=x, y=y)
    d.sync()
    time.sleep(0.5)
    xtest.fake_input(d, X.ButtonPress, 1)
    d.sync()
    time.sleep(0.5)
    latencies = []
    for _ in range(moves):
        before = value_box(root, origin)
        x += STEP_PX
        xtest.fake_input(d, X.MotionNotify, x=x, y=y)
        d.sync()
        start = time.perf_counter()
        while value_box(root, origin) == before:
            if time.perf_counter() - start > TIMEOUT_S:
                break
        latencies.append((time.perf_counter() - start) * 1000)
        time.sleep(0.3)
    xtest.fake_input(d, X.ButtonRelease, 1)
    d.sync()
    missed = sum(1 for t in latencies if t > TIMEOUT_S * 1000)
    print(
        f"drag to first changed frame over {moves} moves: median {statistics.median(latencies):.0f} ms, "
        f"min {min(latencies):.0f}, max {max(latencies):.0f}"
        + (f" ({missed} moves showed no change within {TIMEOUT_S:.0f} s)" if missed else "")
    )


if __name__ == "__main__":
    main()
