# A reference solution for the notebook's functions, written from the lecture with numpy
# (not from eulerlab's code): atan2 throughout, the degenerate cases handled as the lecture's
# errata say. tests/notebook.rs fills the stubs with it and expects every check to pass.

# solution-zyz
def zyz_from_matrix(R):
    sin_theta = np.hypot(R[0, 2], R[1, 2])
    theta = np.degrees(np.arctan2(sin_theta, R[2, 2]))
    if sin_theta < 1e-12:
        # Gimbal lock: only φ ± ψ is fixed; ψ = 0.
        return np.degrees(np.arctan2(-R[0, 1], R[1, 1])) % 360, theta, 0.0
    phi = np.degrees(np.arctan2(R[1, 2], R[0, 2])) % 360
    psi = np.degrees(np.arctan2(R[2, 1], -R[2, 0])) % 360
    return phi, theta, psi

# solution-zyx
def zyx_from_matrix(R):
    cos_theta = np.hypot(R[0, 0], R[1, 0])
    theta = np.degrees(np.arctan2(-R[2, 0], cos_theta))
    if cos_theta < 1e-12:
        return np.degrees(np.arctan2(-R[0, 1], R[1, 1])) % 360, theta, 0.0
    phi = np.degrees(np.arctan2(R[1, 0], R[0, 0])) % 360
    psi = np.degrees(np.arctan2(R[2, 1], R[2, 2])) % 360
    return phi, theta, psi

# solution-axis-angle
def axis_angle_from_matrix(R):
    d = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    c = (np.trace(R) - 1) / 2
    theta = np.degrees(np.arctan2(np.linalg.norm(d) / 2, c))
    if theta < 1e-9:
        return 0.0, np.array([0.0, 0.0, 1.0])
    if theta <= 90:
        return theta, d / np.linalg.norm(d)
    # Near and at 180°: k kᵀ from the symmetric part, its sign from the differences.
    outer = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
    j = int(np.argmax(np.diag(outer)))
    k = outer[:, j] / np.sqrt(outer[j, j])
    if d @ k < 0:
        k = -k
    return theta, k

# solution-q
def q_from_angles(phi, theta):
    p, t = np.radians(phi), np.radians(theta)
    return np.array([np.cos(p) * np.sin(t), np.sin(p) * np.sin(t), np.cos(t)])
