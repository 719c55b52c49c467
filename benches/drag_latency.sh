#!/usr/bin/env bash
# From a slider drag to the first changed frame, in the real window under a fresh Xvfb, on
# each backend: benches/drag_latency.py presses on the θ slider through XTest, moves it a
# few pixels at a time and times each move until the X server holds the changed frame.
# Goal: at most 50 ms.
# Needs Xvfb (apt-get install xvfb) and python-xlib in a venv:
#   python3 -m venv /tmp/py && /tmp/py/bin/pip install python-xlib
# Usage: benches/drag_latency.sh [PYTHON] [MOVES]   (BIN=path/to/eulerlab to time another build)
set -euo pipefail
cd "$(dirname "$0")/.."
python=${1:-/tmp/py/bin/python}
moves=${2:-20}
if [ -z "${BIN:-}" ]; then
  cargo build --release --quiet
  BIN=target/release/eulerlab
fi

# shellcheck source=benches/real_window.sh
. benches/real_window.sh

for backend in gl vulkan; do
  open_window "$BIN" "$backend" 1280x800
  echo -n "$backend: "
  DISPLAY=$display "$python" benches/drag_latency.py "$moves" || true
  close_window
done
