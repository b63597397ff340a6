"""Sphere-plane geometry (paper eq 23-34) against hand cases and a scalar reference loop."""

import numpy as np
import pytest

from spine_mj.contacts import geometry, law

K, N_EXP, E = law.PAPER_STIFFNESS, law.PAPER_EXPONENT, law.PAPER_RESTITUTION
R, PL = 2e-3, 3e-3  # sphere radius and plane limit [m]


def _evaluate(centre, *, normal=(0, 0, 1), v_sphere=(0, 0, 0), v_plane=(0, 0, 0), mu=0.0, v0=0.1):
    """One or more contacts on the plane z = 0 through the origin (plane limit PL, radius R)."""
    centre = np.atleast_2d(np.asarray(centre, dtype=float))
    n = len(centre)
    kin = geometry.sphere_plane_kinematics(
        centre,
        np.zeros((n, 3)),
        np.broadcast_to(np.asarray(normal, dtype=float), (n, 3)),
        np.broadcast_to(np.asarray(v_sphere, dtype=float), (n, 3)),
        np.broadcast_to(np.asarray(v_plane, dtype=float), (n, 3)),
        np.full(n, R),
        np.full(n, PL),
    )
    forces = geometry.sphere_plane_forces(
        kin, np.full(n, v0), stiffness=K, exponent=N_EXP, restitution=E, friction=mu
    )
    return kin, forces


def test_penetration_and_force_along_the_normal():
    # Centre 1.9 mm above the plane, 1 mm off the reference point: delta = 0.1 mm.
    kin, f = _evaluate([1e-3, 0.0, 1.9e-3])
    assert kin.in_contact[0]
    assert kin.penetration[0] == pytest.approx(1e-4, rel=1e-9)
    assert f.magnitude[0] == pytest.approx(5.862, rel=1e-9)  # K (1e-4)^1.5
    np.testing.assert_allclose(f.normal_force[0], [0, 0, 5.862], rtol=1e-9)
    np.testing.assert_allclose(f.force[0], f.normal_force[0], rtol=0, atol=0)
    np.testing.assert_allclose(f.point[0], [1e-3, 0, 0], atol=1e-15)  # eq 32


def test_no_force_when_separated_or_outside_the_plane_limit():
    # Separated (2.1 mm > r); just touching; beyond P_L + r tangentially though penetrating.
    kin, f = _evaluate([[0, 0, 2.1e-3], [0, 0, R], [0, PL + R + 1e-6, 1.5e-3]])
    np.testing.assert_array_equal(kin.in_contact, [False, True, False])
    np.testing.assert_array_equal(f.magnitude, 0.0)
    np.testing.assert_array_equal(f.force, 0.0)


def test_application_point_beyond_the_plane_limit():
    # |d_t| = 4 mm lies within P_L + r = 5 mm but beyond P_L = 3 mm: eq 33 puts the point on
    # the rim, r_p + P_L d_t / |d_t| = (0, 1.8, 2.4) mm for d_t = (0, 2.4, 3.2) mm.
    kin, f = _evaluate([1.9e-3, 2.4e-3, 3.2e-3], normal=(1, 0, 0))
    assert kin.in_contact[0]
    np.testing.assert_allclose(kin.point[0], [0, 1.8e-3, 2.4e-3], rtol=1e-12)
    np.testing.assert_allclose(f.force[0], [5.862, 0, 0], rtol=1e-9)


def test_non_unit_normal_gives_the_same_result():
    centre = [[4e-4, -2e-4, 1.8e-3]]
    _, unit = _evaluate(centre, normal=(0, 0, 1), v_sphere=(0.01, 0, -0.03), mu=0.3)
    _, long = _evaluate(centre, normal=(0, 0, 7.5), v_sphere=(0.01, 0, -0.03), mu=0.3)
    for a, b in zip(dataclass_values(unit), dataclass_values(long), strict=True):
        np.testing.assert_allclose(a, b, rtol=1e-14, atol=0)


def dataclass_values(obj):
    return [getattr(obj, f) for f in obj.__dataclass_fields__]


def test_sphere_behind_the_plane_is_pushed_back_out():
    # Signed normal distance: a centre 0.5 mm behind the plane penetrates by r + 0.5 mm and is
    # pushed along +n (the absolute value would give 1.5 mm and hide which side it is on).
    kin, f = _evaluate([0, 0, -0.5e-3])
    assert kin.in_contact[0]
    assert kin.penetration[0] == pytest.approx(2.5e-3, rel=1e-12)
    assert f.force[0, 2] == pytest.approx(K * 2.5e-3**1.5, rel=1e-9)


def test_penetration_rate_is_the_time_derivative_with_a_rotating_plane():
    # Plane body rotating (omega) and translating; sphere body translating. The plane velocity at
    # the sphere centre is v_p0 + omega x (r_s - r_p0); compare with a central difference.
    rng = np.random.default_rng(3)
    omega, v_p0, v_s = rng.normal(size=3) * 5.0, rng.normal(size=3) * 0.1, rng.normal(size=3) * 0.1
    r_p0, n0, r_s0 = np.zeros(3), np.array([0.2, -0.1, 1.0]), np.array([5e-4, 2e-4, 1.9e-3])

    def rotation(angle_vector):
        theta = np.linalg.norm(angle_vector)
        k = angle_vector / theta
        kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        return np.eye(3) + np.sin(theta) * kx + (1 - np.cos(theta)) * kx @ kx

    def state(t):
        r_p = r_p0 + v_p0 * t
        n = rotation(omega * t) @ n0 if t else n0
        r_s = r_s0 + v_s * t
        v_p = v_p0 + np.cross(omega, r_s - r_p)
        return geometry.sphere_plane_kinematics(
            r_s[None], r_p[None], n[None], v_s[None], v_p[None], np.array([R]), np.array([PL])
        )

    h = 1e-7
    numeric = (state(h).penetration[0] - state(-h).penetration[0]) / (2 * h)
    assert state(0.0).penetration_rate[0] == pytest.approx(numeric, rel=1e-6)


def test_friction_opposes_sliding():
    mu = 0.3
    slide = np.array([[0.02, -0.01, -0.05], [-1e-4, 3e-4, 0.0], [0.0, 0.0, -0.05]])
    centre = np.tile([0.0, 0.0, 1.9e-3], (3, 1))
    kin = geometry.sphere_plane_kinematics(
        centre, np.zeros((3, 3)), np.tile([0, 0, 1.0], (3, 1)), slide, np.zeros((3, 3)),
        np.full(3, R), np.full(3, PL),
    )  # fmt: skip
    f = geometry.sphere_plane_forces(
        kin, np.full(3, 0.1), stiffness=K, exponent=N_EXP, restitution=E, friction=mu
    )
    sliding = slide * [1, 1, 0]
    speed = np.linalg.norm(sliding, axis=1)
    # Opposite to the sliding velocity, tangential, of size mu F_C tanh(|v_t| / v_s).
    assert np.all(np.einsum("ij,ij->i", f.friction_force[:2], sliding[:2]) < 0.0)
    np.testing.assert_allclose(f.friction_force[:, 2], 0.0, atol=1e-15)
    size = mu * f.magnitude * np.tanh(speed / geometry.SLIDING_SPEED_SCALE)
    np.testing.assert_allclose(np.linalg.norm(f.friction_force, axis=1), size, rtol=1e-12)
    # Fast sliding: full Coulomb force; no sliding: no friction.
    assert np.linalg.norm(f.friction_force[0]) == pytest.approx(mu * f.magnitude[0], rel=1e-9)
    np.testing.assert_array_equal(f.friction_force[2], 0.0)
    np.testing.assert_allclose(f.force, f.normal_force + f.friction_force, rtol=0, atol=0)


def test_frictionless_by_default():
    _, f = _evaluate([0, 0, 1.9e-3], v_sphere=(0.3, 0.1, 0.0))
    np.testing.assert_array_equal(f.friction_force, 0.0)


def _random_contacts(n, rng):
    centre = rng.uniform(-6e-3, 6e-3, (n, 3))
    centre[:, 2] = rng.uniform(-1e-3, 3e-3, n)
    plane_point = rng.normal(size=(n, 3)) * 1e-3
    normal = rng.normal(size=(n, 3)) * 0.1
    normal[:, 2] += rng.uniform(0.3, 2.0, n)
    centre += plane_point
    return {
        "sphere_centre": centre,
        "plane_point": plane_point,
        "plane_normal": normal,
        "sphere_velocity": rng.normal(size=(n, 3)) * 0.05,
        "plane_velocity": rng.normal(size=(n, 3)) * 0.05,
        "radius": rng.uniform(1e-3, 3e-3, n),
        "plane_limit": rng.uniform(0.0, 4e-3, n),
    }


def test_vectorised_equals_the_scalar_reference_loop():
    rng = np.random.default_rng(7)
    n = 400
    args = _random_contacts(n, rng)
    v0 = rng.uniform(0.0, 0.2, n)
    params = {
        "stiffness": rng.uniform(1e6, 1e7, n),
        "exponent": rng.uniform(1.0, 2.0, n),
        "restitution": rng.uniform(0.1, 1.0, n),
        "friction": rng.uniform(0.0, 0.5, n),
    }
    kin = geometry.sphere_plane_kinematics(**args)
    fast = geometry.sphere_plane_forces(kin, v0, **params)
    assert 0.2 * n < fast.in_contact.sum() < 0.8 * n
    unit = args["plane_normal"] / np.linalg.norm(args["plane_normal"], axis=1, keepdims=True)
    d = args["sphere_centre"] - args["plane_point"]
    d_t = d - np.einsum("ij,ij->i", d, unit)[:, None] * unit
    beyond = fast.in_contact & (np.linalg.norm(d_t, axis=1) > args["plane_limit"])
    assert 0 < beyond.sum() < fast.in_contact.sum()  # both eq 32 and eq 33 are exercised
    assert (fast.in_contact & (kin.penetration > args["radius"])).any()  # some behind the plane
    for i in range(n):
        slow = geometry._reference_single(
            *(args[k][i] for k in args), v0[i], **{k: p[i] for k, p in params.items()}
        )
        for field, value in slow.items():
            np.testing.assert_allclose(
                getattr(fast, field)[i], value, rtol=1e-10, atol=1e-18, err_msg=f"{field} [{i}]"
            )
