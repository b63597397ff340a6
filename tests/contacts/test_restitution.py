"""Sphere dropped on a plane: rebound restitution and the impact-velocity memory.

The impact is integrated with RK4 (four force evaluations per step, ``ImpactMemory.trial``) and
the memory committed once per accepted step, as the MuJoCo coupling will do. No gravity: the
restitution of a free impact is the ratio of the separation to the approach speed.
"""

import numpy as np

from spine_mj.contacts import ImpactMemory, geometry, law

SPEEDS = np.array([0.05, 0.2, 0.5, 1.0, 2.0])  # impact speeds [m/s]
RESTITUTIONS = np.array([0.476, 0.7, 0.85, 0.9, 0.95])
MASS, RADIUS = 0.05, 3e-3  # [kg], [m]


def _drop(v0, restitution, hysteresis=None, *, steps_per_time_scale=200):
    """Rebound speed / impact speed of N independent sphere-on-plane impacts (vectorised)."""
    n = len(v0)
    k, exponent = law.PAPER_STIFFNESS, law.PAPER_EXPONENT
    depth_scale = (MASS * v0**2 / k) ** (1.0 / (exponent + 1.0))  # Hertz penetration scale
    dt = depth_scale / v0 / steps_per_time_scale
    zeros, up = np.zeros((n, 3)), np.tile([0.0, 0.0, 1.0], (n, 1))
    memory = ImpactMemory.for_contacts(n)

    def kinematics(z, v):
        centre, velocity = zeros.copy(), zeros.copy()
        centre[:, 2], velocity[:, 2] = z, v
        return geometry.sphere_plane_kinematics(
            centre, zeros, up, velocity, zeros, np.full(n, RADIUS), np.full(n, 1e-2)
        )

    def acceleration(z, v):
        kin = kinematics(z, v)
        v_impact = memory.trial(kin.in_contact, kin.penetration_rate)
        f = geometry.sphere_plane_forces(
            kin, v_impact, stiffness=k, exponent=exponent, restitution=restitution,
            hysteresis=hysteresis,
        )  # fmt: skip
        return f.force[:, 2] / MASS

    z, v = RADIUS + 0.01 * depth_scale, -v0.copy()
    touched = np.zeros(n, dtype=bool)
    for _ in range(100 * steps_per_time_scale):
        a1 = acceleration(z, v)
        a2 = acceleration(z + 0.5 * dt * v, v + 0.5 * dt * a1)
        a3 = acceleration(z + 0.5 * dt * (v + 0.5 * dt * a1), v + 0.5 * dt * a2)
        a4 = acceleration(z + dt * (v + 0.5 * dt * a2), v + dt * a3)
        z, v = (
            z + dt * v + dt**2 / 6.0 * (a1 + a2 + a3),
            v + dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4),
        )
        kin = kinematics(z, v)
        memory.commit(kin.in_contact, kin.penetration_rate)
        touched |= kin.in_contact
        if np.all(touched & ~kin.in_contact & (v > 0.0)):
            return v / v0
    raise AssertionError("the spheres did not all separate")


def _grid():
    speed, e = np.meshgrid(SPEEDS, RESTITUTIONS)
    return speed.ravel(), e.ravel()


def test_paper_law_rebounds_as_its_closed_form():
    # Eq 22 as written: the rebound follows the exact first integral of the impact, for every
    # impact speed, and is close to e only for e near 1.
    speed, e = _grid()
    rebound = _drop(speed, e)
    expected = law.rebound_restitution(law.hysteresis_factor(e))
    np.testing.assert_allclose(rebound, expected, rtol=1e-4)
    high = e >= 0.85
    np.testing.assert_allclose(rebound[high], e[high], rtol=0.05)
    assert np.all(rebound[e == 0.476] > 0.7)  # paper's e = 0.476 rebounds at ~0.72


def test_exact_hysteresis_rebounds_at_e():
    speed, e = _grid()
    rebound = _drop(speed, e, law.hysteresis_for_rebound(e))
    np.testing.assert_allclose(rebound, e, rtol=1e-4)


def test_rebound_is_elastic_without_damping():
    speed = SPEEDS
    rebound = _drop(speed, np.ones(len(speed)))
    np.testing.assert_allclose(rebound, 1.0, rtol=1e-4)


def test_impacts_slower_than_the_floor_are_damped_less():
    # Below the floor eq 22 uses v_floor instead of v0: chi_effective = chi v0 / v_floor.
    floor = law.IMPACT_VELOCITY_FLOOR
    speed, e = np.array([0.1, 0.5, 0.9]) * floor, np.full(3, 0.476)
    rebound = _drop(speed, e)
    expected = law.rebound_restitution(law.hysteresis_factor(e) * speed / floor)
    np.testing.assert_allclose(rebound, expected, rtol=1e-4)
    assert np.all(rebound > law.rebound_restitution(law.hysteresis_factor(e)))


def test_trial_does_not_mutate():
    memory = ImpactMemory(np.array([0.3, 0.0, 0.2]), np.array([True, False, True]))
    before = (memory.impact_velocity.copy(), memory.in_contact_prev.copy())
    out = memory.trial(np.array([True, True, False]), np.array([0.9, 0.4, 0.1]))
    np.testing.assert_array_equal(memory.impact_velocity, before[0])
    np.testing.assert_array_equal(memory.in_contact_prev, before[1])
    np.testing.assert_allclose(out[:2], [0.3, 0.4])  # persisting: stored; new: current


def test_memory_new_persisting_and_lost_contacts():
    floor = law.IMPACT_VELOCITY_FLOOR
    memory = ImpactMemory.for_contacts(4)
    # step 1: contacts 0 and 1 start (1 at a rate below the floor), 2 and 3 stay apart
    memory.commit(np.array([True, True, False, False]), np.array([0.5, 1e-5, -0.3, 0.2]))
    np.testing.assert_allclose(memory.impact_velocity, [0.5, floor, 0.0, 0.0])
    # step 2: 0 persists (keeps 0.5 though now separating), 1 is lost, 3 starts
    memory.commit(np.array([True, False, False, True]), np.array([-0.2, -0.1, 0.0, 0.25]))
    np.testing.assert_allclose(memory.impact_velocity, [0.5, 0.0, 0.0, 0.25])
    np.testing.assert_array_equal(memory.in_contact_prev, [True, False, False, True])
    np.testing.assert_allclose(
        memory.trial(np.array([True, True, False, True]), np.array([-0.4, 2e-3, 1.0, 0.1])),
        [0.5, floor, 1.0, 0.25],
    )
