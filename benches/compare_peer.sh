#!/usr/bin/env bash
# Whole processes side by side with the peer baseline (matplotlib, ../shared/bench):
#   1. one 1600×1200 figure from a cold process;
#   2. 100 figures at 1600×1200 from one scene file, against peer_matplotlib_batch.py.
# Needs hyperfine (apt-get install hyperfine) and matplotlib in a venv:
#   python3 -m venv /tmp/peer && /tmp/peer/bin/pip install matplotlib numpy
# Usage: benches/compare_peer.sh [PEER_PYTHON] [PEER_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
python=${1:-/tmp/peer/bin/python}
peer=${2:-../shared/bench}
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

hyperfine --warmup 2 --runs 10 --export-json "$work/one.json" \
  -n matplotlib "$python $peer/peer_matplotlib.py $work/b.png 1600 1200" \
  -n "eulerlab --msaa 4" "$bin render -o $work/a.png --size 1600x1200 --msaa 4" \
  -n "eulerlab --msaa 1" "$bin render -o $work/a.png --size 1600x1200 --msaa 1"

hyperfine --warmup 1 --runs 3 --export-json "$work/batch.json" \
  -n "matplotlib, 100 figures" "$python $peer/peer_matplotlib_batch.py $work/theirs 100 1600 1200" \
  -n "eulerlab --msaa 4, 100 figures" "$bin render --scene $work/batch.toml --out-dir $work/ours --msaa 4" \
  -n "eulerlab --msaa 1, 100 figures" "$bin render --scene $work/batch.toml --out-dir $work/ours --msaa 1"

python3 - "$work/one.json" "$work/batch.json" <<'PY'
import json, sys
for path in sys.argv[1:]:
    (peer, base), *ours = [(x["command"], x["mean"]) for x in json.load(open(path))["results"]]
    print(f"{peer}: {base * 1000:.0f} ms")
    for name, mean in ours:
        print(f"  {name}: {mean * 1000:.0f} ms -> {base / mean:.1f}x faster than matplotlib")
PY
