#!/usr/bin/env bash
# The web page against the native window, in one run on one machine:
# - the first frame: from navigation to the first frame that shows the 3D view, in headless
#   Chromium on software WebGL2, drawn by SwiftShader (as in CI) and by ANGLE on llvmpipe
#   (the window's driver), for a first visit in a browser just started (3), a new visit in a
#   running browser (5) and a return visit with V8's code cached (5), against
#   `eulerlab view --exit-after-frames 1` on GL under Xvfb, from the process's start to its
#   exit after its first frame (5 runs, and 3 with Mesa's shader cache off: a first run);
# - a dragged frame: the page's frames while the mouse drags the camera for 200 moves,
#   against the window's frame while θ drags (`cargo bench --bench frame`, on GL).
# Medians; the ratios are what to compare, absolute times drift on shared machines.
# Needs what tests/web.rs needs (chromium, chromium-driver, Selenium, the built page) and Xvfb.
# Usage: benches/web_page.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
[ -f target/web/index.html ] || bash web/build.sh
mkdir -p target/tmp/web-bench
python3 tests/data/web_probe.py target/web target/tmp/web-bench --bench > target/tmp/web-bench/page.json
native=()
for _ in 1 2 3 4 5; do
  start=$(date +%s%N)
  WGPU_BACKEND=gl xvfb-run -a -s "-screen 0 1600x1000x24" target/release/eulerlab view --exit-after-frames 1 >/dev/null
  native+=($(( ($(date +%s%N) - start) / 1000000 )))
done
# The same with Mesa's shader cache off, as on a machine the program never ran on: the
# partner of the page's first visit (a browser with no cache of the page's shaders).
cold=()
for _ in 1 2 3; do
  start=$(date +%s%N)
  MESA_SHADER_CACHE_DISABLE=true WGPU_BACKEND=gl xvfb-run -a -s "-screen 0 1600x1000x24" target/release/eulerlab view --exit-after-frames 1 >/dev/null
  cold+=($(( ($(date +%s%N) - start) / 1000000 )))
done
# xvfb-run's own start (the server, its authority file), measured alone and taken off.
xvfb=()
for _ in 1 2 3; do
  start=$(date +%s%N)
  xvfb-run -a -s "-screen 0 1600x1000x24" true
  xvfb+=($(( ($(date +%s%N) - start) / 1000000 )))
done
frame=$(WGPU_BACKEND=gl cargo bench --quiet --bench frame 2>/dev/null | grep "dragging θ")
python3 - "$frame" "${native[*]}" "${xvfb[*]}" "${cold[*]}" <<'PY'
import json, statistics, sys
page = json.load(open("target/tmp/web-bench/page.json"))
frame_line = sys.argv[1]
native, xvfb, cold = ([int(v) for v in arg.split()] for arg in sys.argv[2:5])
native_first = statistics.median(native) - statistics.median(xvfb)
native_cold = statistics.median(cold) - statistics.median(xvfb)
print(f"window on GL: first frame {native_first:.0f} ms after its start (runs {native} ms, less xvfb-run's {statistics.median(xvfb):.0f} ms)")
print(f"window on GL, Mesa's shader cache off: first frame {native_cold:.0f} ms (runs {cold} ms)")
for route in ("swiftshader", "llvmpipe"):
    r = page[route]
    print(f"page on {route}: drawn by {r['backend']}")
    for visit, what in (("first_visit_ms", "first visit, browser just started"),
                        ("new_visit_ms", "new visit, browser running"),
                        ("return_visit_ms", "return visit, code cached")):
        ms = statistics.median(r[visit])
        cold_ratio = f", {ms / native_cold:.2f}x its cold start" if visit == "first_visit_ms" else ""
        print(f"page on {route}, {what}: first frame {ms:.0f} ms "
              f"(loads {r[visit]}): {ms / native_first:.2f}x the window's{cold_ratio} (goal <= 2x)")
page_drag = page["drag_seconds"] * 1000 / max(page["drag_frames"], 1)
native_drag = float(frame_line.split("ms/frame")[0].split()[-1])
print(f"dragged frame: the page on swiftshader {page_drag:.1f} ms ({page['drag_frames']} frames in {page['drag_seconds']:.2f} s), the window {native_drag:.1f} ms: {page_drag / native_drag:.2f}x")
PY
