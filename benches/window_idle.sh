#!/usr/bin/env bash
# The window doing nothing: opens `eulerlab view` under a fresh Xvfb on each backend, lets it
# settle, then reads the process's CPU time over a quiet interval. Goal: about 0 % (it draws
# on input, on animation ticks and on resize only).
# Needs Xvfb (apt-get install xvfb). Usage: benches/window_idle.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-10}
cargo build --release --quiet
bin=target/release/eulerlab
ticks=$(getconf CLK_TCK)

cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }

# shellcheck source=benches/real_window.sh
. benches/real_window.sh

for backend in gl vulkan; do
  open_window "$bin" "$backend" 1280x720
  before=$(cpu_ticks "$app")
  sleep "$seconds"
  after=$(cpu_ticks "$app")
  close_window
  echo "$backend: idle window used $(awk -v t=$((after - before)) -v s="$seconds" -v k="$ticks" 'BEGIN { printf "%.1f", 100 * t / k / s }') % of one core over ${seconds} s"
done
