"""Writes scipy_slerp.jsonl: SciPy's Slerp between pairs of rotations, the oracle for
`eulerlab interpolate --method slerp` (tests/interpolate.rs).

Run with SciPy installed:  python3 tests/data/make_slerp_vectors.py > tests/data/scipy_slerp.jsonl

Each line: {"case", "from", "to" (3x3 matrices, rows), "times", "matrices" (SciPy's
Slerp(times=[0, 1]) at each time)}. SciPy's Slerp turns about the axis of A^T B by the
short way (its rotation vector has angle <= pi), as eulerlab's does.
"""
import json

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, Slerp

rng = np.random.default_rng(20261216)
times = np.linspace(0.0, 1.0, 9)


def line(case, a, b):
    slerp = Slerp([0.0, 1.0], Rotation.concatenate([a, b]))
    out = slerp(times).as_matrix()
    return json.dumps(
        {
            "case": case,
            "from": a.as_matrix().tolist(),
            "to": b.as_matrix().tolist(),
            "times": times.tolist(),
            "matrices": out.tolist(),
        }
    )


pairs = []
for i in range(40):
    a, b = Rotation.random(2, random_state=rng)
    pairs.append((f"random {i}", a, b))
lecture = Rotation.from_euler("ZYZ", [30, 45, 60], degrees=True)
pairs.append(("identity to the lecture's example", Rotation.identity(), lecture))
pairs.append(("equal ends", lecture, lecture))
# 350 degrees about z is 10 degrees the other way: the quaternions' signs differ.
pairs.append(("short way round", Rotation.identity(), Rotation.from_euler("z", 350, degrees=True)))
for i in range(5):
    a = Rotation.random(random_state=rng)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    near_half = Rotation.from_rotvec(np.radians(179.9) * axis)
    pairs.append((f"179.9 degrees apart {i}", a, a * near_half))
    pairs.append((f"1e-6 degrees apart {i}", a, a * Rotation.from_rotvec(np.radians(1e-6) * axis)))

print(f"# SciPy {scipy.__version__}, numpy {np.__version__}", file=__import__("sys").stderr)
for case, a, b in pairs:
    print(line(case, a, b))
