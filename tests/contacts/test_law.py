"""The contact law (paper eq 20-22) against hand calculations and closed forms."""

import math

import numpy as np
import pytest

from spine_mj.contacts import law
from spine_mj.errors import InputError


def test_hertz_stiffness_hand_values():
    # r = 10 mm, E = 1 GPa, nu = 0.3 on both: sigma = 0.91 / (pi 1e9) = 2.896620e-10 each,
    # K = 0.424 * 0.1 / 5.793240e-10 = 7.318875e7 N/m^1.5.
    k = law.hertz_stiffness(0.01, young_i=1e9, poisson_i=0.3, young_j=1e9, poisson_j=0.3)
    assert k == pytest.approx(7.318875e7, rel=1e-6)
    # r = 4 mm, bone 12 GPa / 0.3 on cartilage 20 MPa / 0.4: 0.424 * 0.0632456 = 0.0268161;
    # sigma_i = 2.413850e-11, sigma_j = 1.336902e-8, K = 0.0268161 / 1.339316e-8 = 2.002226e6.
    k = law.hertz_stiffness(
        np.array([0.004, 0.01]), young_i=12e9, poisson_i=0.3, young_j=20e6, poisson_j=0.4
    )
    assert k[0] == pytest.approx(2.002226e6, rel=1e-5)
    assert k[1] / k[0] == pytest.approx(math.sqrt(0.01 / 0.004), rel=1e-12)


def test_hertz_stiffness_is_the_textbook_hertz_value():
    # 0.424 ~ 4 / (3 pi): K = (4/3) E* sqrt(r), 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j.
    e_star = 1.0 / ((1 - 0.3**2) / 12e9 + (1 - 0.4**2) / 20e6)
    k = law.hertz_stiffness(0.004, young_i=12e9, poisson_i=0.3, young_j=20e6, poisson_j=0.4)
    assert k == pytest.approx(4 / 3 * e_star * math.sqrt(0.004), rel=2e-3)


def test_contact_force_hand_values():
    # delta = 0.1 mm: K delta^1.5 = 5.862e6 * 1e-6 = 5.862 N; chi = 0.75 (1 - 0.476^2) = 0.580068.
    # Loading at 0.05 m/s with v_impact 0.1 m/s: 5.862 (1 + 0.580068 * 0.5) = 7.562179 N.
    # Unloading at 0.05 m/s: 5.862 (1 - 0.290034) = 4.161821 N.
    # Unloading at 0.2 m/s: 5.862 (1 - 1.160136) < 0, clipped to 0.
    force = law.contact_force(
        np.full(3, 1e-4),
        np.array([0.05, -0.05, -0.2]),
        np.full(3, 0.1),
        stiffness=law.PAPER_STIFFNESS,
        exponent=law.PAPER_EXPONENT,
        restitution=law.PAPER_RESTITUTION,
    )
    np.testing.assert_allclose(force, [7.562179, 4.161821, 0.0], rtol=1e-6)


def test_contact_force_without_rate_is_hertz():
    delta = np.array([1e-5, 2e-4, 1e-3])
    force = law.contact_force(
        delta, np.zeros(3), np.ones(3), stiffness=2.0e6, exponent=1.5, restitution=0.3
    )
    np.testing.assert_allclose(force, 2.0e6 * delta**1.5, rtol=1e-14)


def test_no_force_when_separated_or_touching():
    force = law.contact_force(
        np.array([-1e-3, -1e-9, 0.0]),
        np.array([1.0, 1.0, 1.0]),
        np.full(3, 0.1),
        stiffness=law.PAPER_STIFFNESS,
        exponent=1.5,
        restitution=0.476,
    )
    np.testing.assert_array_equal(force, 0.0)


def test_force_never_negative():
    rng = np.random.default_rng(1)
    delta = rng.uniform(-1e-3, 1e-3, 2000)
    rate = rng.uniform(-5.0, 5.0, 2000)
    v_impact = rng.uniform(0.0, 1.0, 2000)
    force = law.contact_force(delta, rate, v_impact, stiffness=5e6, exponent=1.5, restitution=0.2)
    assert np.all(force >= 0.0)
    assert np.any(force > 0.0)


def test_impact_velocity_floor():
    # v_impact = 0 is replaced by the floor: 5.862 (1 + 0.580068 * 0.02 / floor).
    force = law.contact_force(
        1e-4, 0.02, 0.0, stiffness=law.PAPER_STIFFNESS, exponent=1.5, restitution=0.476
    )
    expected = 5.862 * (1 + 0.580068 * 0.02 / law.IMPACT_VELOCITY_FLOOR)
    assert np.isfinite(force)
    assert force == pytest.approx(expected, rel=1e-6)


def test_hysteresis_override_replaces_eq22():
    force = law.contact_force(
        1e-4, 0.05, 0.1, stiffness=law.PAPER_STIFFNESS, exponent=1.5, restitution=0.9,
        hysteresis=1.5,
    )  # fmt: skip
    assert force == pytest.approx(5.862 * (1 + 1.5 * 0.5), rel=1e-12)


def test_damping_dissipates_on_a_closed_cycle():
    # Prescribed loading-unloading delta(t) = A sin(pi t / T): the elastic work closes, the work
    # of the damping term is int(K chi delta^n rate^2 / v0) dt > 0, in closed form with
    # int_0^pi sin^1.5 cos^2 = B(5/4, 3/2), and the unloading force is below the elastic one.
    amplitude, period, v0 = 2e-4, 2e-3, 0.5
    t = np.linspace(0.0, period, 200001)
    delta = amplitude * np.sin(np.pi * t / period)
    rate = amplitude * np.pi / period * np.cos(np.pi * t / period)
    force = law.contact_force(
        delta, rate, v0, stiffness=law.PAPER_STIFFNESS, exponent=1.5, restitution=0.476
    )
    work = np.trapezoid(force * rate, t)
    chi = 0.75 * (1 - 0.476**2)
    shape = math.gamma(1.25) * math.gamma(1.5) / math.gamma(2.75)
    expected = (
        (law.PAPER_STIFFNESS * chi / v0 * amplitude**1.5 * (amplitude * np.pi / period) ** 2)
        * (period / np.pi)
        * shape
    )
    assert work > 0.0
    assert work == pytest.approx(expected, rel=1e-4)
    unloading = rate < 0.0
    elastic = law.PAPER_STIFFNESS * delta**1.5
    assert np.all(force[unloading] <= elastic[unloading])


def test_rebound_restitution_closed_form_properties():
    e = np.array([0.1, 0.3, 0.476, 0.7, 0.9, 0.99, 1.0])
    chi = law.hysteresis_for_rebound(e)
    np.testing.assert_allclose(law.rebound_restitution(chi), e, rtol=1e-10)
    assert np.all(chi * e < 1.0)  # the exact factor never makes the force pull
    # Near e = 1 the exact factor tends to eq 22's 3 (1 - e^2) / 4 ...
    assert law.hysteresis_for_rebound(0.9999) == pytest.approx(
        law.hysteresis_factor(0.9999), rel=1e-3
    )
    # ... but eq 22 rebounds above e for smaller e, and never below ~0.66 (chi <= 3/4).
    paper = law.rebound_restitution(law.hysteresis_factor(e[:-1]))
    assert np.all(paper > e[:-1])
    assert law.rebound_restitution(0.75) > 0.66


@pytest.mark.parametrize(
    ("field", "overrides"),
    [
        ("radius", {"radius": [1e-3, 0.0, 1e-3]}),
        ("radius", {"radius": [1e-3, -2e-3, 1e-3]}),
        ("normal", {"normal": [[0, 0, 1], [0, 0, 0], [1, 0, 0]]}),
        ("normal", {"normal": [[0, 0, 1], [0, np.nan, 1], [1, 0, 0]]}),
        ("restitution", {"restitution": [0.5, 0.0, 0.5]}),
        ("restitution", {"restitution": [0.5, 1.2, 0.5]}),
        ("plane_limit", {"plane_limit": [1e-3, -1e-4, 0.0]}),
        ("stiffness", {"stiffness": [1e6, 0.0, 1e6]}),
        ("exponent", {"exponent": [1.5, -1.0, 1.5]}),
        ("friction", {"friction": [0.0, -0.1, 0.0]}),
    ],
)
def test_bad_parameters_name_the_contact_and_field(field, overrides):
    names = ["C2C3_facet_left", "C3C4_facet_right", "C4C5_spinous"]
    good = {
        "radius": [1e-3, 2e-3, 1e-3],
        "normal": [[0, 0, 1], [0, 1, 1], [1, 0, 0]],
        "restitution": [0.476, 1.0, 0.476],
        "plane_limit": [1e-3, 0.0, 5e-3],
        "stiffness": [1e6, 1e6, 1e6],
        "exponent": [1.5, 1.5, 1.5],
        "friction": [0.0, 0.1, 0.0],
    }
    law.check_parameters(names, **good)
    with pytest.raises(InputError, match=rf"'C3C4_facet_right'.*{field}"):
        law.check_parameters(names, **(good | overrides))


def test_bad_normal_shape():
    with pytest.raises(InputError, match="normal"):
        law.check_parameters(["a"], [1e-3], [0, 0, 1], [0.5], [0.0])
