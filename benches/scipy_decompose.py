#!/usr/bin/env python3
"""The peer for `cargo bench --bench decompose`: SciPy's vectorised Rotation.as_euler on
1,000,000 uniformly random rotations (best of 5), in decompositions per second.
Usage: benches/scipy_decompose.py  (needs scipy: /tmp/peer/bin/pip install scipy)"""
import time
from scipy.spatial.transform import Rotation

rotations = Rotation.random(1_000_000, random_state=1)
for seq in ["ZYZ", "ZYX"]:
    best = min(
        (lambda t0: (rotations.as_euler(seq), time.perf_counter() - t0)[1])(time.perf_counter())
        for _ in range(5)
    )
    print(f"SciPy as_euler('{seq}'): {len(rotations) / best / 1e6:.2f} M/s")
best = min(
    (lambda t0: (rotations.as_rotvec(), time.perf_counter() - t0)[1])(time.perf_counter())
    for _ in range(5)
)
print(f"SciPy as_rotvec: {len(rotations) / best / 1e6:.2f} M/s")
