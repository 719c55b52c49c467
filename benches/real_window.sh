# Sourced by the benches that time the real window: opens `eulerlab view` under a fresh
# Xvfb and closes both again.
#   open_window BIN BACKEND WIDTHxHEIGHT   sets $display, $app (the window's pid), $xvfb
#   close_window

open_window() {
  display=":$((90 + RANDOM % 100))"
  Xvfb "$display" -screen 0 1600x1000x24 >/dev/null 2>&1 &
  xvfb=$!
  sleep 1
  DISPLAY=$display WGPU_BACKEND=$2 "$1" view --window-size "$3" 2>/dev/null &
  app=$!
  # Let it open and settle.
  sleep 5
}

close_window() {
  kill "$app" "$xvfb"
  wait "$app" "$xvfb" 2>/dev/null || true
}
