# The lecture's formulas taken as they stand, with no degenerate case handled: what a student
# writes first. tests/notebook.rs expects the checks to fail on degenerate problems only, each
# failure saying why.

# solution-zyz
def zyz_from_matrix(R):
    theta = np.degrees(np.arccos(R[2, 2]))
    phi = np.degrees(np.arctan2(R[1, 2], R[0, 2])) % 360
    psi = np.degrees(np.arctan2(R[2, 1], -R[2, 0])) % 360
    return phi, theta, psi

# solution-zyx
def zyx_from_matrix(R):
    theta = np.degrees(np.arcsin(-R[2, 0]))
    phi = np.degrees(np.arctan2(R[1, 0], R[0, 0])) % 360
    psi = np.degrees(np.arctan2(R[2, 1], R[2, 2])) % 360
    return phi, theta, psi

# solution-axis-angle
def axis_angle_from_matrix(R):
    theta = np.degrees(np.arccos((np.trace(R) - 1) / 2))
    d = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return theta, d / (2 * np.sin(np.radians(theta)))

# solution-q
def q_from_angles(phi, theta):
    p, t = np.radians(phi), np.radians(theta)
    return np.array([np.cos(p) * np.sin(t), np.sin(p) * np.sin(t), np.cos(t)])
