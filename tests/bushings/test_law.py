import numpy as np
import pytest

from spine_mj.bushings.law import bushing_energy, bushing_wrench
from spine_mj.kinematics import cardan_rate_matrix

K = np.diag([1e5, 2e5, 3e5, 10.0, 20.0, 5.0])
C = np.diag([10.0, 20.0, 30.0, 1.0, 2.0, 0.5])


def wrench(t, a, td=None, w=None, k=K, c=C):
    td = np.zeros(3) if td is None else td
    w = np.zeros(3) if w is None else w
    f, m = bushing_wrench(t[None], a[None], td[None], w[None], stiffness=k[None], damping=c[None])
    return f[0], m[0]


def test_pure_translation_hand_values():
    f, m = wrench(np.array([1e-3, -2e-3, 0.5e-3]), np.zeros(3))
    np.testing.assert_allclose(f, [-100.0, 400.0, -150.0])
    np.testing.assert_allclose(m, 0.0)


def test_single_axis_rotation_hand_values():
    # about y alone, E = I on that axis: M_y = -k_ry * angle
    f, m = wrench(np.zeros(3), np.array([0.0, 0.1, 0.0]))
    np.testing.assert_allclose(m, [0.0, -2.0, 0.0], atol=1e-12)
    f, m = wrench(np.zeros(3), np.array([0.0, 0.0, 0.2]))
    np.testing.assert_allclose(m, [0.0, 0.0, -1.0], atol=1e-12)


def test_combined_rotation_uses_the_inverse_transpose_map():
    a = np.array([0.2, -0.3, 0.1])
    _, m = wrench(np.zeros(3), a)
    e = cardan_rate_matrix(a[None])[0]
    f_gen = -K[3:, 3:] @ a
    np.testing.assert_allclose(e.T @ m, f_gen, atol=1e-12)  # power: M . omega = f . a_dot


def test_damping_hand_values():
    f, m = wrench(np.zeros(3), np.zeros(3), np.array([0.1, 0, 0]), np.array([0, 0.5, 0]))
    np.testing.assert_allclose(f, [-1.0, 0, 0])
    np.testing.assert_allclose(m, [0, -1.0, 0], atol=1e-12)


def test_elastic_part_is_conservative_and_damping_dissipates():
    rng = np.random.default_rng(0)
    t, a = rng.normal(scale=1e-3, size=3), rng.normal(scale=0.2, size=3)
    td, ad = rng.normal(size=3) * 1e-2, rng.normal(size=3)
    omega = cardan_rate_matrix(a[None])[0] @ ad
    # d(energy)/dt along the motion equals minus the elastic power
    h = 1e-7
    e = lambda tt, aa: bushing_energy(tt[None], aa[None], K[None])[0]  # noqa: E731
    de = (e(t + h * td, a + h * ad) - e(t - h * td, a - h * ad)) / (2 * h)
    f, m = wrench(t, a, td, omega, c=np.zeros((6, 6)))
    assert f @ td + m @ omega == pytest.approx(-de, rel=1e-6)
    fd, md = wrench(np.zeros(3), np.zeros(3), td, omega)
    assert fd @ td + md @ omega < 0


def test_full_6x6_coupling_is_used():
    k = K.copy()
    k[0, 4] = k[4, 0] = 50.0  # shear-flexion coupling
    f, m = wrench(np.zeros(3), np.array([0, 0.1, 0]), k=k)
    assert f[0] == pytest.approx(-5.0)


def test_vectorised_over_levels_equals_one_by_one():
    rng = np.random.default_rng(1)
    n = 7
    t, a, td, w = rng.normal(scale=0.1, size=(4, n, 3))
    k = np.repeat(K[None], n, 0) * rng.uniform(0.5, 2, size=(n, 1, 1))
    c = np.repeat(C[None], n, 0)
    f, m = bushing_wrench(t, a, td, w, stiffness=k, damping=c)
    for i in range(n):
        fi, mi = wrench(t[i], a[i], td[i], w[i], k=k[i], c=c[i])
        np.testing.assert_allclose(f[i], fi)
        np.testing.assert_allclose(m[i], mi)
