#!/usr/bin/env bash
# Soak: memory over a long run, not a test.
#   window: `eulerlab view --play all --repeat` under Xvfb for SECONDS (default 600), its
#           resident memory sampled every 10 s;
#   batch:  a scene file of FIGURES figures (default 10000, 320x240 each) rendered in one
#           process, its resident memory sampled every 10 s, every figure written.
# Goal: memory flat after warm-up (the last minute's peak at most 5 % above the peak of
# 60-110 s), no error. Needs Xvfb (apt-get install xvfb).
# Usage: benches/soak.sh [window|batch|all] [SECONDS] [FIGURES]
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}
seconds=${2:-600}
figures=${3:-10000}
cargo build --release --quiet
bin=$PWD/target/release/eulerlab
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

rss_kib() { awk '/^VmRSS/ {print $2}' "/proc/$1/status" 2>/dev/null || echo 0; }

# Samples the resident memory of process $1 every 10 s while it runs (at most $2 s);
# prints "seconds KiB" lines.
sample() {
  local pid=$1 limit=$2 t=0
  while kill -0 "$pid" 2>/dev/null && [ "$t" -le "$limit" ]; do
    echo "$t $(rss_kib "$pid")"
    sleep 10
    t=$((t + 10))
  done
}

# The verdict on samples in file $1: the peak of the last minute against the peak of the
# minute after warm-up (60 to 110 s). Peaks, because memory steps up and down as frames
# are encoded; a leak moves the peak.
verdict() {
  awk '{t[NR] = $1; v[NR] = $2; n = NR} END {
    for (i = 1; i <= n; i++) {
      if (t[i] >= 60 && t[i] <= 110 && v[i] > warm) warm = v[i]
      if (t[i] >= t[n] - 50 && v[i] > last) last = v[i]
    }
    if (warm == 0 || t[n] < 170) { print "too short to judge (under 170 s)"; exit }
    growth = 100 * (last - warm) / warm
    printf "%d samples; peak 60-110 s %.1f MiB, peak of the last minute %.1f MiB: %+.1f %% %s\n", n, warm / 1024, last / 1024, growth,
      (growth <= 5 ? "(flat: goal met)" : "(GROWS: goal missed)")
  }' "$1"
}

if [ "$which" = all ] || [ "$which" = window ]; then
  display=":$((150 + RANDOM % 100))"
  Xvfb "$display" -screen 0 1600x1000x24 >/dev/null 2>&1 &
  xvfb=$!
  sleep 1
  DISPLAY=$display "$bin" view --play all --repeat --window-size 1280x720 2>"$work/window.err" &
  app=$!
  sample "$app" "$seconds" > "$work/window.rss"
  if kill -0 "$app" 2>/dev/null; then
    kill "$app"
    status="ran for ${seconds} s without error"
  else
    wait "$app" && status="exited early" || status="FAILED: $(tail -n 1 "$work/window.err")"
  fi
  kill "$xvfb"
  wait 2>/dev/null || true
  echo "window, playing every animation in turn for ${seconds} s: $status"
  verdict "$work/window.rss"
  column -c 100 "$work/window.rss" 2>/dev/null || cat "$work/window.rss"
fi

if [ "$which" = all ] || [ "$which" = batch ]; then
  {
    echo 'size = "320x240"'
    for i in $(seq 0 $((figures - 1))); do
      printf '\n[[figure]]\nname = "f%05d"\nzyz = "%d,%d,%d"\n' "$i" $((i % 360)) $(((7 * i) % 181)) $(((13 * i) % 360))
    done
  } > "$work/soak.toml"
  start=$(date +%s)
  "$bin" render --scene "$work/soak.toml" --out-dir "$work/out" 2>"$work/batch.err" &
  app=$!
  sample "$app" 100000 > "$work/batch.rss"
  wait "$app" && status="exit 0" || status="FAILED: $(tail -n 1 "$work/batch.err")"
  written=$(find "$work/out" -name '*.png' | wc -l)
  echo "batch of $figures figures at 320x240: $status, $written files written in $(( $(date +%s) - start )) s"
  verdict "$work/batch.rss"
  column -c 100 "$work/batch.rss" 2>/dev/null || cat "$work/batch.rss"
fi
