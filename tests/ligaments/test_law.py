import math

import numpy as np
import pytest

from spine_mj.errors import InputError
from spine_mj.ligaments import (
    PRETENSION_N,
    check_parameters,
    elastic_force,
    elastic_stiffness,
    ligament_force,
    pretension_rest_length,
    strain,
    strain_rate,
)
from tests.ligaments.spec import reference_force

# K L0 = 1000 N per unit strain
P = dict(stiffness=1e5, rest_length=0.01, toe_strain=0.1, failure_strain=0.3)


@pytest.mark.parametrize(
    ("eps", "rate", "expected"),
    [
        (0.05, 0.0, 12.5),  # toe: 1000 * 0.05^2 / 0.2
        (0.1, 0.0, 50.0),  # transition: 1000 * (0.1 - 0.05)
        (0.2, 0.0, 150.0),  # linear
        (0.3, 0.0, 250.0),  # start of failure plateau
        (0.5, 0.0, 250.0),  # failure plateau
        (-0.1, 0.0, 0.0),  # slack
        (0.0, 5.0, 0.0),  # exactly slack while lengthening
        (-0.1, 5.0, 0.0),  # slack while lengthening
        (0.2, 10.0, 153.0),  # loading: 150 * (1 + 0.002 * 10)
        (0.05, 10.0, 12.75),  # loading in the toe
        (0.5, 10.0, 255.0),  # loading on the plateau
        (0.2, -10.0, 150.0),  # unloading: no damping
    ],
)
def test_hand_values(eps, rate, expected):
    f = ligament_force(eps, rate, damping=0.002, **P)
    assert f == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_c1_continuity_at_toe_strain():
    eps_b, h = P["toe_strain"], 1e-6
    left, at, right = (elastic_force(e, **P) for e in (eps_b - h, eps_b, eps_b + h))
    # value: the toe branch's limit K L0 eps_B / 2 equals the linear branch at eps_B
    assert at == pytest.approx(1000.0 * eps_b / 2.0, rel=1e-14)
    assert left == pytest.approx(at - 1000.0 * h, rel=1e-9)
    # slope: one-sided differences both tend to K L0
    assert (at - left) / h == pytest.approx(1000.0, rel=1e-5)
    assert (right - at) / h == pytest.approx(1000.0, rel=1e-8)
    assert elastic_stiffness(eps_b - 1e-12, **P) == pytest.approx(1000.0, rel=1e-9)
    assert elastic_stiffness(eps_b, **P) == pytest.approx(1000.0, rel=1e-14)


def test_tangent_matches_finite_differences():
    eps = np.array([0.01, 0.04, 0.09, 0.12, 0.25, 0.4, -0.05])
    h = 1e-6
    fd = (elastic_force(eps + h, **P) - elastic_force(eps - h, **P)) / (2 * h)
    np.testing.assert_allclose(elastic_stiffness(eps, **P), fd, rtol=1e-6, atol=1e-6)
    assert elastic_stiffness(0.4, **P) == 0.0 and elastic_stiffness(-0.05, **P) == 0.0


def test_monotone_in_strain():
    eps = np.linspace(-0.2, 0.8, 2001)
    f = elastic_force(eps, **P)
    assert np.all(np.diff(f) >= 0.0)
    taut = (eps[1:] > 0.0) & (eps[1:] <= P["failure_strain"])
    assert np.all(np.diff(f)[taut] > 0.0)
    for rate in (-3.0, 0.0, 3.0):
        assert np.all(np.diff(ligament_force(eps, rate, damping=0.01, **P)) >= 0.0)


def test_broadcasting_against_reference_loop():
    rng = np.random.default_rng(3)
    n = 5
    k = rng.uniform(1e4, 2e5, n)
    l0 = rng.uniform(0.003, 0.03, n)
    eps_b = rng.uniform(0.03, 0.2, n)
    eps_f = eps_b + rng.uniform(0.05, 0.5, n)
    c = rng.uniform(0.0, 0.01, n)
    eps = rng.uniform(-0.2, 0.9, (7, 1))
    rate = rng.uniform(-20.0, 20.0, (7, n))
    f = ligament_force(
        eps, rate, stiffness=k, rest_length=l0, toe_strain=eps_b, failure_strain=eps_f, damping=c
    )
    assert f.shape == (7, n)
    ref = np.array(
        [
            [
                reference_force(eps[i, 0], rate[i, j], k[j], l0[j], eps_b[j], eps_f[j], c[j])
                for j in range(n)
            ]
            for i in range(7)
        ]
    )
    np.testing.assert_allclose(f, ref, rtol=1e-12, atol=1e-12)
    assert ligament_force(0.2, 0.0, damping=0.0, **P).shape == ()


def test_strain_and_rate():
    assert strain(0.012, 0.01) == pytest.approx(0.2)
    assert strain(np.array([0.009, 0.01]), 0.01) == pytest.approx([-0.1, 0.0])
    assert strain_rate(0.05, 0.01) == pytest.approx(5.0)
    assert strain_rate(np.array([[1.0], [2.0]]), np.array([0.5, 0.25])).shape == (2, 2)


def test_pretension_constants():
    assert PRETENSION_N == {"ALL": 1.8, "PLL": 3.0, "LF": 18.0}


@pytest.mark.parametrize("force", [1e-3, 1.8, 3.0, 18.0, 40.0])
def test_pretension_round_trip_toe(force):
    length, k, eps_b = 0.012, 1e5, 0.1
    l0 = pretension_rest_length(length, stiffness=k, toe_strain=eps_b, pretension=force)
    eps = strain(length, l0)
    assert 0.0 < eps < eps_b  # toe region (F_B = 1e5 * 0.012 * 0.1 / 2.2 = 54.5 N)
    f = ligament_force(
        eps, 0.0, stiffness=k, rest_length=l0, toe_strain=eps_b, failure_strain=1.0, damping=0.0
    )
    assert f == pytest.approx(force, rel=1e-10)
    b = eps_b * force / k  # printed eq 19 with K L0 -> K and L0 -> L
    assert l0 == pytest.approx(length + b - math.sqrt(b * (2 * length + b)), rel=1e-14)


@pytest.mark.parametrize("force", [60.0, 200.0, 600.0])
def test_pretension_round_trip_linear(force):
    length, k, eps_b = 0.012, 1e5, 0.1
    l0 = pretension_rest_length(length, stiffness=k, toe_strain=eps_b, pretension=force)
    eps = strain(length, l0)
    assert eps > eps_b
    f = elastic_force(eps, stiffness=k, rest_length=l0, toe_strain=eps_b, failure_strain=10.0)
    assert f == pytest.approx(force, rel=1e-10)


def test_pretension_vectorised_continuous_and_zero():
    length = np.array([0.01, 0.02, 0.015, 0.012])
    k = np.array([5e4, 1e5, 2e4, 1e5])
    eps_b = np.array([0.05, 0.1, 0.2, 0.1])
    force = np.array([0.0, 3.0, 18.0, 1e5 * 0.012 * 0.1 / 2.2])  # last: exactly F_B
    l0 = pretension_rest_length(length, stiffness=k, toe_strain=eps_b, pretension=force)
    assert l0.shape == (4,)
    assert l0[0] == length[0]
    assert l0[3] == pytest.approx(0.012 / 1.1, rel=1e-12)
    f = elastic_force(
        strain(length, l0), stiffness=k, rest_length=l0, toe_strain=eps_b, failure_strain=np.inf
    )
    np.testing.assert_allclose(f, force, rtol=1e-10, atol=1e-12)
    f_b = 1e5 * 0.012 * 0.1 / 2.2
    sides = pretension_rest_length(
        0.012,
        stiffness=1e5,
        toe_strain=0.1,
        pretension=np.array([f_b * (1 - 1e-9), f_b * (1 + 1e-9)]),
    )
    assert sides[0] == pytest.approx(sides[1], rel=1e-8)


def test_pretension_errors():
    with pytest.raises(InputError, match="pretension.*indices \\[1\\]"):
        pretension_rest_length([0.01, 0.01], stiffness=1e5, toe_strain=0.1, pretension=[1.0, -1.0])
    with pytest.raises(InputError, match="failure strain at indices \\[0\\]"):
        pretension_rest_length(
            0.01, stiffness=1e5, toe_strain=0.1, pretension=500.0, failure_strain=0.3
        )
    with pytest.raises(InputError, match="failure strain"):
        pretension_rest_length(0.01, stiffness=1e5, toe_strain=0.1, pretension=1001.0)


GOOD = dict(
    stiffness=[1e5, 2e5],
    rest_length=[0.01, 0.02],
    toe_strain=[0.1, 0.1],
    failure_strain=[0.3, np.inf],
    damping=[0.0, 0.001],
)


def test_check_parameters_accepts_good():
    check_parameters(["ALL_C5_C6", "PLL_C5_C6"], **GOOD)


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("stiffness", -1.0),
        ("stiffness", 0.0),
        ("stiffness", np.nan),
        ("rest_length", -0.01),
        ("rest_length", 0.0),
        ("toe_strain", 0.0),
        ("toe_strain", -0.1),
        ("failure_strain", 0.1),  # == toe strain
        ("failure_strain", 0.05),
        ("damping", -0.001),
    ],
)
def test_check_parameters_names_ligament_and_field(field, value):
    params = {k: list(v) for k, v in GOOD.items()}
    params[field][1] = value
    with pytest.raises(InputError) as err:
        check_parameters(["ALL_C5_C6", "PLL_C5_C6"], **params)
    msg = str(err.value)
    assert f"PLL_C5_C6.{field}" in msg and "ALL_C5_C6" not in msg


def test_check_parameters_rejects_wrong_shape():
    params = dict(GOOD, damping=[0.0, 0.0, 0.0])
    with pytest.raises(InputError, match=r"damping: expected a scalar or shape \(2,\)"):
        check_parameters(["ALL_C5_C6", "PLL_C5_C6"], **params)
    check_parameters(["ALL_C5_C6", "PLL_C5_C6"], **dict(GOOD, damping=0.001))
