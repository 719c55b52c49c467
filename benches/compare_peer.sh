#!/usr/bin/env bash
# Whole processes side by side with the peer baseline (matplotlib, ../shared/bench):
#   raster:    one 1600×1200 figure from a cold process; 100 figures at 1600×1200 from one
#              scene file, against peer_matplotlib_batch.py;
#   fixed:     the first figure on a fresh machine (Mesa's shader cache off), and a 64×48
#              figure (the fixed cost of a process), each against matplotlib's same figure;
#   vector:    one 640×480 figure as SVG and as PDF;
#   animation: the construction as 60 frames at 800×600, APNG and GIF, against
#              peer_matplotlib_anim.py's GIF.
# Needs hyperfine (apt-get install hyperfine) and matplotlib in a venv:
#   python3 -m venv /tmp/peer && /tmp/peer/bin/pip install matplotlib numpy pillow
# Usage: benches/compare_peer.sh [PEER_PYTHON] [PEER_DIR] [all|raster|fixed|vector|animation]
set -euo pipefail
cd "$(dirname "$0")/.."
python=${1:-/tmp/peer/bin/python}
peer=${2:-../shared/bench}
rows=${3:-all}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cargo build --release --quiet
bin=target/release/eulerlab

{
  echo 'size = "1600x1200"'
  for i in $(seq 0 99); do
    printf '\n[[figure]]\nname = "fig%03d"\nzyz = "%d,%d,%d"\n' "$i" $((30 + i)) $((45 + i % 90)) $((60 + 2 * i))
  done
} > "$work/batch.toml"

runs=()
if [ "$rows" = all ] || [ "$rows" = raster ]; then
runs+=("$work/one.json" "$work/batch.json")
hyperfine --warmup 2 --runs 10 --export-json "$work/one.json" \
  -n matplotlib "$python $peer/peer_matplotlib.py $work/b.png 1600 1200" \
  -n "eulerlab --msaa 4" "$bin render -o $work/a.png --size 1600x1200 --msaa 4" \
  -n "eulerlab --msaa 1" "$bin render -o $work/a.png --size 1600x1200 --msaa 1"

hyperfine --warmup 1 --runs 3 --export-json "$work/batch.json" \
  -n "matplotlib, 100 figures" "$python $peer/peer_matplotlib_batch.py $work/theirs 100 1600 1200" \
  -n "eulerlab --msaa 4, 100 figures" "$bin render --scene $work/batch.toml --out-dir $work/ours --msaa 4" \
  -n "eulerlab --msaa 1, 100 figures" "$bin render --scene $work/batch.toml --out-dir $work/ours --msaa 1"
fi

if [ "$rows" = all ] || [ "$rows" = fixed ]; then
  runs+=("$work/fresh.json" "$work/tiny.json")
  hyperfine --warmup 1 --runs 5 --export-json "$work/fresh.json" \
    -n matplotlib "$python $peer/peer_matplotlib.py $work/b.png 1600 1200" \
    -n "eulerlab, Mesa's shader cache off" \
    "MESA_SHADER_CACHE_DISABLE=true $bin render -o $work/a.png --size 1600x1200"
  hyperfine --warmup 2 --runs 10 --export-json "$work/tiny.json" \
    -n "matplotlib 64x48" "$python $peer/peer_matplotlib.py $work/b.png 64 48" \
    -n "eulerlab 64x48" "$bin render -o $work/a.png --size 64x48"
fi

if [ "$rows" = all ] || [ "$rows" = vector ]; then
  for format in svg pdf; do
    runs+=("$work/$format.json")
    hyperfine --warmup 2 --runs 10 --export-json "$work/$format.json" \
      -n "matplotlib $format" "$python $peer/peer_matplotlib.py $work/b.$format 640 480" \
      -n "eulerlab $format" "$bin render -o $work/a.$format --size 640x480"
  done
fi

if [ "$rows" = all ] || [ "$rows" = animation ]; then
  runs+=("$work/animation.json")
  hyperfine --warmup 1 --runs 9 --export-json "$work/animation.json" \
    -n "matplotlib GIF, 60 frames" "$python $peer/peer_matplotlib_anim.py $work/b.gif 60 800 600" \
    -n "eulerlab APNG, 60 frames" "$bin render --animate construction --frames 60 --size 800x600 -o $work/a.png" \
    -n "eulerlab GIF, 60 frames" "$bin render --animate construction --frames 60 --size 800x600 -o $work/a.gif"
fi

python3 - "${runs[@]}" <<'PY'
import json, sys
for path in sys.argv[1:]:
    (peer, base), *ours = [(x["command"], x["median"]) for x in json.load(open(path))["results"]]
    print(f"{peer}: {base * 1000:.0f} ms (median)")
    for name, median in ours:
        print(f"  {name}: {median * 1000:.0f} ms = {median / base:.3f}x matplotlib's time ({base / median:.1f}x faster)")
PY
