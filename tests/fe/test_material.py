import numpy as np
import pytest

from spine_mj.fe import material as m


def _fd_tangent(stress, c, h=1e-7):
    """dS/dE (engineering Voigt) by central differences of a stress function of C."""
    out = np.zeros((len(c), 6, 6))
    for v in range(6):
        d = np.zeros(6)
        d[v] = h
        scale = 2.0 if v < 3 else 1.0  # dC = 2 dE (tensor); shear column: dE_eng = dC_v
        out[:, :, v] = (stress(c + d) - stress(c - d)) / (2 * h) * scale
    return out


@pytest.fixture
def states():
    rng = np.random.default_rng(1)
    f = np.eye(3) + 0.25 * rng.standard_normal((5, 3, 3))
    return f, m.right_cauchy_green(f)


def test_right_cauchy_green_is_f_transpose_f_in_voigt_order(states):
    f, c = states
    full = np.einsum("pki,pkj->pij", f, f)
    assert np.allclose(c, full[:, m.IV, m.JV], rtol=1e-14, atol=1e-15)


def test_mooney_rivlin_stress_is_energy_derivative(states):
    _, c = states
    c10, c01 = np.full(5, 0.18e6), np.full(5, 0.045e6)

    def energy(cc):
        i1, i2, i3, _ = m._invariants(cc)
        return c10 * (i3 ** (-1 / 3) * i1 - 3) + c01 * (i3 ** (-2 / 3) * i2 - 3)

    s, d = m.isochoric_mooney_rivlin(c, c10, c01)
    h = 1e-7
    for v in range(6):
        dc = np.zeros(6)
        dc[v] = h
        ds = (energy(c + dc) - energy(c - dc)) / (2 * h)
        assert np.allclose(s[:, v], 2 * ds * (1.0 if v < 3 else 0.5), rtol=1e-6, atol=1e-3)
    fd = _fd_tangent(lambda cc: m.isochoric_mooney_rivlin(cc, c10, c01)[0], c)
    assert np.abs(d - fd).max() < 1e-6 * np.abs(d).max()


def test_isochoric_stress_vanishes_at_rest_and_under_pure_dilatation():
    c10, c01 = np.array([1e5, 1e5]), np.array([2e4, 2e4])
    c = np.array([[1, 1, 1, 0, 0, 0], [1.44, 1.44, 1.44, 0, 0, 0]], dtype=float)
    s, _ = m.isochoric_mooney_rivlin(c, c10, c01)
    # pure dilatation: S_iso is deviatoric w.r.t. C, i.e. C:S = 0, and zero at rest
    assert np.allclose(s[0], 0.0, atol=1e-9)
    assert np.allclose(s[1], 0.0, atol=1e-6)


def test_fibre_is_tension_only_with_consistent_tangent(states):
    f, c = states
    rng = np.random.default_rng(2)
    a0 = rng.standard_normal((5, 3))
    a0 /= np.linalg.norm(a0, axis=1, keepdims=True)
    k = np.full(5, 2e7)
    s, d, lam = m.fibre_tension(c, a0, k)
    assert np.allclose(lam, np.linalg.norm(np.einsum("pij,pj->pi", f, a0), axis=1))
    slack = lam <= 1
    assert slack.any() and (~slack).any()
    assert np.all(s[slack] == 0) and np.all(d[slack] == 0)
    # uniaxial nominal fibre stress k (lambda - 1): S = k (1 - 1/lambda) a0 a0
    assert np.allclose(s[~slack, 0] / a0[~slack, 0] ** 2, k[~slack] * (1 - 1 / lam[~slack]))
    fd = _fd_tangent(lambda cc: m.fibre_tension(cc, a0, k)[0], c)
    assert np.abs(d - fd).max() < 1e-6 * np.abs(d).max()


def test_volume_derivatives(states):
    f, c = states
    j, dj, d2j = m.volume_derivatives(c)
    assert np.allclose(j, np.linalg.det(f))
    assert np.allclose(m.tensor(dj), j[:, None, None] * np.linalg.inv(m.tensor(c)))
    fd = _fd_tangent(lambda cc: m.volume_derivatives(cc)[1], c)
    assert np.abs(d2j - fd).max() < 1e-6 * np.abs(d2j).max()
