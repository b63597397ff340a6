import numpy as np
import pytest

from spine_mj.kinematics import (
    cardan_rate_matrix,
    cardan_rate_matrix_inverse,
    cardan_xyz,
    cross,
    euler_parameters,
    rotation_matrix,
    rotation_vector,
)


def rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def random_rotvecs(n, seed=0, max_angle=np.pi):
    rng = np.random.default_rng(seed)
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    return axis * rng.uniform(0, max_angle, size=(n, 1))


def test_rotation_vector_round_trips_random_rotations():
    v = random_rotvecs(2000)
    np.testing.assert_allclose(rotation_vector(rotation_matrix(v)), v, atol=1e-9)


@pytest.mark.parametrize("axis", np.eye(3))
def test_rotation_vector_at_identity_and_180_degrees(axis):
    np.testing.assert_allclose(rotation_vector(np.eye(3)[None]), 0.0, atol=1e-15)
    half_turn = rotation_matrix(np.pi * axis[None])
    np.testing.assert_allclose(np.abs(rotation_vector(half_turn)[0]), np.pi * axis, atol=1e-12)


def test_euler_parameters_match_the_half_angle_definition():
    # eq 9: e0 = cos(phi/2), e = h sin(phi/2)
    v = random_rotvecs(500, seed=1)
    e = euler_parameters(rotation_matrix(v))
    phi = np.linalg.norm(v, axis=1)
    np.testing.assert_allclose(e[:, 0], np.cos(phi / 2), atol=1e-12)
    np.testing.assert_allclose(e[:, 1:], v / phi[:, None] * np.sin(phi / 2)[:, None], atol=1e-12)
    # every branch of eq 5-6 is exercised: e0, e1, e2 and e3 each the largest somewhere
    assert set(np.argmax(e**2, axis=1)) == {0, 1, 2, 3}


def test_cardan_angles_round_trip():
    rng = np.random.default_rng(2)
    angles = rng.uniform([-np.pi, -1.4, -np.pi], [np.pi, 1.4, np.pi], size=(300, 3))
    rot = np.array([rx(a) @ ry(b) @ rz(c) for a, b, c in angles])
    np.testing.assert_allclose(cardan_xyz(rot), angles, atol=1e-12)


def test_cardan_rate_matrix_against_finite_differences():
    rng = np.random.default_rng(3)
    q = rng.uniform(-0.8, 0.8, size=3)
    qd = rng.normal(size=3)
    h = 1e-6
    r = lambda a: rx(a[0]) @ ry(a[1]) @ rz(a[2])  # noqa: E731
    rdot = (r(q + h * qd) - r(q - h * qd)) / (2 * h)
    skew = rdot @ r(q).T  # omega in the fixed frame
    omega = np.array([skew[2, 1], skew[0, 2], skew[1, 0]])
    e = cardan_rate_matrix(q[None])[0]
    np.testing.assert_allclose(e @ qd, omega, atol=1e-8)
    np.testing.assert_allclose(cardan_rate_matrix_inverse(q[None])[0] @ e, np.eye(3), atol=1e-12)


def test_cross_equals_numpy():
    rng = np.random.default_rng(4)
    a, b = rng.normal(size=(2, 50, 3))
    np.testing.assert_allclose(cross(a, b), np.cross(a, b), atol=1e-15)
