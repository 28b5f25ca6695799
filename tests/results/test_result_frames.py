"""Pose quaternions: ISO 8855 signs (pitch positive nose down) and body/world round trips."""
import numpy as np

from grouser.results.frames import quat_from_euler, rotate, to_body, to_world


def test_pitch_positive_is_nose_down_and_yaw_turns_left():
    a = 0.3
    q = quat_from_euler(np.array([0.0, 0.0]), np.array([a, 0.0]), np.array([0.0, a]))
    nose = rotate(q, np.array([[1.0, 0.0, 0.0]]))[:, 0, :]
    np.testing.assert_allclose(nose[0], [np.cos(a), 0.0, -np.sin(a)], atol=1e-15)
    np.testing.assert_allclose(nose[1], [np.cos(a), np.sin(a), 0.0], atol=1e-15)


def test_to_body_inverts_to_world():
    rng = np.random.default_rng(1)
    n = 7
    q = quat_from_euler(*rng.uniform(-1, 1, (3, n)))
    pose = np.column_stack([rng.uniform(-5, 5, (n, 3)), q])
    pts = rng.uniform(-2, 2, (4, 3))
    back = to_body(pose, to_world(pose, pts))
    # Rotations are orthogonal to rounding error: a few ulps of the ~5 m coordinates.
    np.testing.assert_allclose(back, np.broadcast_to(pts, back.shape), atol=1e-13)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-15)
