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

for backend in gl vulkan; do
  display=":$((90 + RANDOM % 100))"
  Xvfb "$display" -screen 0 1600x1000x24 >/dev/null 2>&1 &
  xvfb=$!
  sleep 1
  DISPLAY=$display WGPU_BACKEND=$backend "$BIN" view --window-size 1280x800 2>/dev/null &
  app=$!
  sleep 5
  echo -n "$backend: "
  DISPLAY=$display "$python" benches/drag_latency.py "$moves" || true
  kill "$app" "$xvfb"
  wait "$app" "$xvfb" 2>/dev/null || true
done
