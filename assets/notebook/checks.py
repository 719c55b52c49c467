# The notebook's given code: the lecture's elementary rotations, Rodrigues' formula, and the
# checks that run a student's functions on the problem set. Written by eulerlab into every
# notebook it makes (`eulerlab practice --notebook`); a student reads it, and does not edit it.
import numpy as np


def Rx(degrees):
    """The turn about x by `degrees`."""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def Ry(degrees):
    """The turn about y by `degrees`."""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def Rz(degrees):
    """The turn about z by `degrees`."""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rodrigues(k, degrees):
    """The turn by `degrees` about the unit axis k: cos θ I + sin θ [k]x + (1 - cos θ) k kᵀ."""
    k = np.asarray(k, dtype=float)
    t = np.radians(degrees)
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.cos(t) * np.eye(3) + np.sin(t) * cross + (1 - np.cos(t)) * np.outer(k, k)


def angle_between(a, b):
    """The angle, in degrees, of the one turn that takes rotation a to rotation b."""
    d = a.T @ b
    s = np.linalg.norm([d[2, 1] - d[1, 2], d[0, 2] - d[2, 0], d[1, 0] - d[0, 1]]) / 2
    return float(np.degrees(np.arctan2(s, (np.trace(d) - 1) / 2)))


# A problem is solved when the rotation from the answer is this close to the given one.
TOLERANCE_DEG = 1e-6

# Why the usual formulas break in each degenerate case, said where that case fails.
ADVICE = {
    ("lock", "ZYZ", 0): "At θ = 0 the third column and row are (0, 0, ±1), and atan2(0, 0) decides "
    "nothing: only φ + ψ is fixed, φ + ψ = atan2(-R12, R22). Take ψ = 0.",
    ("lock", "ZYZ", 180): "At θ = 180° the third column and row are (0, 0, ±1), and atan2(0, 0) "
    "decides nothing: only φ - ψ is fixed, φ - ψ = atan2(-R12, R22). Take ψ = 0.",
    ("lock", "ZYX", -90): "At θ = -90° R11 = R21 = R32 = R33 = 0, and atan2(0, 0) decides "
    "nothing: only φ + ψ is fixed, φ + ψ = atan2(-R12, R22). Take ψ = 0.",
    ("lock", "ZYX", 90): "At θ = 90° R11 = R21 = R32 = R33 = 0, and atan2(0, 0) decides "
    "nothing: only φ - ψ is fixed, φ - ψ = atan2(-R12, R22). Take ψ = 0.",
    "half-turn": "At θk = 180° sin θk = 0: the off-diagonal differences vanish, and k from them "
    "is 0/0. Take k from the symmetric part, (R + I)/2 = k kᵀ: its column with the largest "
    "diagonal entry, scaled to unit length; k and -k are both right.",
    "no-turn": "At θk = 0, R = I and every axis is right: return θk = 0 and any unit k (the "
    "differences are all 0, so k from them is 0/0).",
    "pole": "At θ = 0 or 180° Q = ±N whatever φ is; Q = (cos φ sin θ, sin φ sin θ, cos θ) "
    "gives it without a special case.",
    ("near", "ZYZ"): "Next to the lock acos(R33) keeps only some digits of a small θ (its slope "
    "1/sin θ magnifies R33's rounding): θ = atan2(√(R13² + R23²), R33) keeps them all.",
    ("near", "ZYX"): "Next to the lock asin(-R31) keeps only some digits of 90° - |θ| (its slope "
    "1/cos θ magnifies R31's rounding): θ = atan2(-R31, √(R11² + R21²)) keeps them all.",
    ("near", None): "Next to the half turn acos((tr R - 1)/2) keeps only some digits of 180° - "
    "θk: θk = atan2(‖(R32 - R23, R13 - R31, R21 - R12)‖/2, (tr R - 1)/2) keeps them all.",
}

# How close the small angle of a "near" problem must come, relative to itself.
NEAR_RELATIVE = 1e-6


def _where(p):
    about = f" ({p['about']})" if p["about"] else ""
    return f"problem {p['number']}{about}"


def _advice(p):
    if p["case"] == "lock":
        key = ("lock", p["convention"], p["lock"])
        return " " + ADVICE[key]
    if p["case"] == "near":
        return " " + ADVICE[("near", p.get("convention"))]
    if p["case"] in ADVICE:
        return " " + ADVICE[p["case"]]
    return ""


def _call(function, p, *args):
    """The function's answer, or the sentence saying why there is none."""
    try:
        return function(*args), None
    except NotImplementedError:
        return None, f"{_where(p)}: {function.__name__} is not written yet"
    except Exception as e:  # the student's code may fail in any way; say how, and go on
        return None, f"{_where(p)}: {function.__name__} raised {type(e).__name__}: {e}.{_advice(p)}"


def _report(name, tried, failures):
    if not tried:
        print(f"{name}: no problem of this kind in the set")
        return
    if failures:
        raise AssertionError(
            f"{name}: {len(failures)} of {tried} problems fail\n" + "\n".join(failures)
        )
    print(f"{name}: all {tried} problems pass")


def _near(p, gap, name):
    """A near problem's small angle (`gap`, the student's) to NEAR_RELATIVE of the truth."""
    error = abs(gap - p["small"]) / p["small"]
    if error <= NEAR_RELATIVE:
        return None
    return (f"{_where(p)}: the small angle comes out {gap:.9g}° for {p['small']:g}°, "
            f"{error:.2g} of itself off.{_advice(p)}")


def _run(name, function, problems, arguments, judge):
    """Calls `function(*arguments(p))` on each problem and `judge(p, answer)` on its answer
    (a sentence where it is wrong, None where it is right); reports them all."""
    failures = []
    for p in problems:
        answer, failure = _call(function, p, *arguments(p))
        failure = failure or judge(p, answer)
        if failure:
            failures.append(failure)
    _report(name, len(problems), failures)


def _of(kind, convention=None):
    return [p for p in PROBLEMS
            if p["kind"] == kind and (convention is None or p["convention"] == convention)]


def check_angles(function, convention):
    """Runs `function(R) -> (φ, θ, ψ)` in degrees on every find-the-angles problem of this
    convention, and says which fail and why."""
    product = {"ZYZ": lambda a, b, c: Rz(a) @ Ry(b) @ Rz(c),
               "ZYX": lambda a, b, c: Rz(a) @ Ry(b) @ Rx(c)}[convention]
    low, high = (0.0, 180.0) if convention == "ZYZ" else (-90.0, 90.0)
    other = "(φ + 180°, -θ, ψ + 180°)" if convention == "ZYZ" else "(φ + 180°, 180° - θ, ψ + 180°)"

    def judge(p, answer):
        phi, theta, psi = (float(v) for v in answer)
        if not np.all(np.isfinite([phi, theta, psi])):
            return f"{_where(p)}: the answer has a NaN.{_advice(p)}"
        if not low - 1e-9 <= theta <= high + 1e-9:
            return (f"{_where(p)}: θ = {theta:.6g}° is outside [{low:g}°, {high:g}°]; "
                    f"{other} is the same R with θ in range.")
        if not all(-1e-9 <= a <= 360 + 1e-9 for a in (phi, psi)):
            return (f"{_where(p)}: φ = {phi:.6g}°, ψ = {psi:.6g}°: both belong in [0°, 360°); "
                    "add 360° to a negative one.")
        off = angle_between(product(phi, theta, psi), p["R"])
        if off > TOLERANCE_DEG:
            return f"{_where(p)}: your angles give a rotation {off:.3g}° from R.{_advice(p)}"
        if p["case"] == "near":
            gap = min(theta, 180 - theta) if convention == "ZYZ" else 90 - abs(theta)
            return _near(p, gap, "θ")
        return None

    _run(f"{function.__name__} ({convention})", function, _of("find-angles", convention),
         lambda p: (p["R"],), judge)


def check_axis_angle(function):
    """Runs `function(R) -> (θk, k)`, θk in degrees, on every read-the-matrix problem."""

    def judge(p, answer):
        theta_k, k = float(answer[0]), np.asarray(answer[1], dtype=float)
        if not np.isfinite(theta_k):
            return f"{_where(p)}: θk is NaN.{_advice(p)}"
        if not -1e-9 <= theta_k <= 180 + 1e-9:
            return (f"{_where(p)}: θk = {theta_k:.6g}° is outside [0°, 180°]; a turn by θ about "
                    "k is the turn by 360° - θ about -k.")
        unit = np.all(np.isfinite(k)) and abs(np.linalg.norm(k) - 1) <= 1e-9
        if p["case"] == "no-turn":
            if abs(theta_k) > TOLERANCE_DEG:
                return f"{_where(p)}: θk = {theta_k:.6g}°, but R = I.{_advice(p)}"
            if not unit:
                return f"{_where(p)}: k = {k}: any unit vector is right here, but not that.{_advice(p)}"
            return None
        if not np.all(np.isfinite(k)) or abs(np.linalg.norm(k) - 1) > 1e-9:
            return f"{_where(p)}: k = {k} is not a unit vector.{_advice(p)}"
        off = angle_between(rodrigues(k, theta_k), p["R"])
        if off > TOLERANCE_DEG:
            return f"{_where(p)}: θk and k give a rotation {off:.3g}° from R.{_advice(p)}"
        if p["case"] == "near":
            return _near(p, 180 - theta_k, "θk")
        return None

    _run(function.__name__, function, _of("read-matrix"), lambda p: (p["R"],), judge)


def check_q(function):
    """Runs `function(φ, θ) -> Q`, angles in degrees, on every predict-Q problem."""

    def judge(p, answer):
        q = np.asarray(answer, dtype=float)
        truth = Rz(p["phi"]) @ Ry(p["theta"]) @ np.array([0.0, 0.0, 1.0])
        if q.shape != (3,) or not np.all(np.isfinite(q)):
            return f"{_where(p)}: Q must be three finite numbers, not {q}.{_advice(p)}"
        if np.linalg.norm(q - truth) > 1e-9:
            return (f"{_where(p)}: Q = {np.round(q, 6)} is {np.linalg.norm(q - truth):.3g} "
                    f"from R N.{_advice(p)}")
        return None

    _run(function.__name__, function, _of("predict-q"), lambda p: (p["phi"], p["theta"]), judge)
