import functools
import types

import mujoco
import numpy as np
import pytest

from spine_mj.binding.assembly import Assembly
from spine_mj.binding.callback import compile_spec, passive_forces
from spine_mj.binding.pairs import SitePairs
from spine_mj.bushings.params import BushingTable
from spine_mj.bushings.passive import Bushings
from spine_mj.coupling.fe_discs import FeDiscs
from spine_mj.coupling.glue import add_glue_bodies
from spine_mj.coupling.gluing import relative_motion
from spine_mj.coupling.schemes import EveryStage, MotionScale, Regression, Tangent
from spine_mj.errors import NumericalError
from spine_mj.kinematics import rotation_matrix
from spine_mj.protocols import stepping

K = np.diag([2e4, 3e4, 5e4, 4.0, 6.0, 3.0])

XML = """<mujoco><option timestep="1e-4" integrator="RK4" gravity="0 0 0"/><worldbody>
<body name="master" pos="0 0 0.1"><geom type="box" size=".02 .02 .01" mass="1"/>
  <site name="D_inf" pos="0.003 0.001 -0.012" quat="0.9 0.1 0.3 0.2"/></body>
<body name="slave" pos="0 0 0.07"><freejoint/><geom type="box" size=".02 .02 .01" mass="0.5"/>
  <site name="D_sup" pos="0.003 0.001 0.018" quat="0.9 0.1 0.3 0.2"/></body>
</worldbody></mujoco>"""


class LinearDisc:
    """Test double of an FE disc: W = -K q, tangent -K; records commits (every run shares it)."""

    def __init__(self, k):
        self.k, self.commits, self.solves = k, [], 0

    def fresh(self):
        return self

    def solve_motion(self, q, dt=None, *, tangent=True):
        self.solves += 1
        return types.SimpleNamespace(q=np.array(q), wrench=-self.k @ q, tangent=-self.k)

    def commit(self, sol):
        self.commits.append(sol.q.copy())


def model():
    spec = mujoco.MjSpec.from_string(XML)
    add_glue_bodies(spec, ["master", "slave"])
    return compile_spec(spec)


def fe_discs(m, scheme, disc, **options):
    return FeDiscs(m, ["D"], [disc], scheme, **options)


def displaced(m, seed=0):
    d = mujoco.MjData(m)
    rng = np.random.default_rng(seed)
    d.qpos[:3] += rng.normal(scale=1e-4, size=3)
    q = np.zeros(4)
    mujoco.mju_axisAngle2Quat(q, rng.normal(size=3) / 3, 0.01)
    mujoco.mju_mulQuat(d.qpos[3:7], d.qpos[3:7].copy(), q)
    return d


def test_relative_motion_is_eq_4_to_9():
    m = model()
    pairs = SitePairs.bind(m, ["D"])
    rng = np.random.default_rng(1)
    for _ in range(5):
        d = mujoco.MjData(m)
        shift, rotvec = rng.normal(scale=1e-3, size=3), rng.normal(scale=0.4, size=3)
        d.qpos[:3] += shift
        mujoco.mju_mat2Quat(d.qpos[3:7], rotation_matrix(rotvec[None])[0].ravel())
        mujoco.mj_kinematics(m, d)
        q = relative_motion(pairs.pose(d, velocities=False))[0]
        a = d.site("D_inf").xmat.reshape(3, 3)  # master frame A_A
        delta = a.T @ (d.site("D_sup").xpos - d.site("D_inf").xpos) - pairs.neutral_offset[0]
        np.testing.assert_allclose(q[:3], delta, atol=1e-14)  # eq 4 (from neutral)
        rel = a.T @ d.site("D_sup").xmat.reshape(3, 3)  # A_BA
        np.testing.assert_allclose(rotation_matrix(q[None, 3:])[0], rel, atol=1e-12)


def test_pairs_at_rest_compose_their_rest_motion_exactly():
    m = model()
    pairs = SitePairs.bind(m, ["D"])
    rest = np.array([[2e-4, -1e-4, -5e-5, 0.01, -0.03, 0.02]])
    moved = pairs.at_rest(rest)
    neutral = mujoco.MjData(m)
    mujoco.mj_kinematics(m, neutral)
    np.testing.assert_allclose(
        relative_motion(moved.pose(neutral, velocities=False)), rest, atol=1e-15
    )
    r_rest = rotation_matrix(rest[:, 3:])[0]
    for seed in range(3):
        d = displaced(m, seed)
        mujoco.mj_kinematics(m, d)
        plain, shifted = (p.pose(d, velocities=False) for p in (pairs, moved))
        t, r = plain.translation[0], plain.rotation[0]
        np.testing.assert_allclose(shifted.translation[0], t + r @ rest[0, :3], atol=1e-15)
        np.testing.assert_allclose(shifted.rotation[0], r @ r_rest, atol=1e-14)
        np.testing.assert_allclose(
            shifted.point[0] - plain.point[0], plain.frame[0] @ r @ rest[0, :3], atol=1e-15
        )


def test_wrench_transfer_conserves_momentum_and_leaves_the_user_loads_alone():
    m = model()
    d = displaced(m)
    fe = fe_discs(m, EveryStage, LinearDisc(K))
    slave = m.body("slave").id
    d.xfrc_applied[slave] = [1.0, 2.0, 3.0, 0.1, 0.2, 0.3]
    with passive_forces(m, fe.apply):
        mujoco.mj_forward(m, d)
    np.testing.assert_array_equal(d.xfrc_applied[slave], [1.0, 2.0, 3.0, 0.1, 0.2, 0.3])
    added = d.xfrc_applied.copy()
    added[slave] = 0.0
    glue = {m.body("slave_glue").id, m.body("master_glue").id}
    assert set(np.flatnonzero(np.abs(added).sum(axis=1))) == glue
    f = added[:, :3]
    torque_about_origin = added[:, 3:] + np.cross(d.xipos, f)
    np.testing.assert_allclose(f.sum(0), 0.0, atol=1e-12)
    np.testing.assert_allclose(torque_about_origin.sum(0), 0.0, atol=1e-12)
    assert np.abs(f[m.body("slave_glue").id]).max() > 1.0  # the slave is pushed back


def test_user_loads_survive_a_plain_stepping_loop():
    # A user's own mj_step loop, a moment assigned on the slave from step 20 on: the FE wrenches
    # never overwrite it, and the slave responds as with a bushing of the same stiffness.
    m = model()
    slave = m.body("slave").id
    load = np.array([0.0, 0.0, 0.0, 0.0, 0.05, 0.0])
    bushing = Bushings.bind(m, BushingTable(("D",), K[None], np.zeros((1, 6, 6)), "t"))
    runs = {}
    for name, element in (("fe", fe_discs(m, EveryStage, LinearDisc(K))), ("b", bushing)):
        d = mujoco.MjData(m)
        rate = []
        with Assembly(m, {name: element}).active():
            for step in range(200):
                if step >= 20:
                    d.xfrc_applied[slave] = load
                mujoco.mj_step(m, d)
                element.commit(m, d)
                np.testing.assert_array_equal(d.xfrc_applied[slave], load if step >= 20 else 0)
                rate.append(d.qvel[4])
        runs[name] = np.array(rate)
    assert np.abs(runs["fe"]).max() > 1e-3  # the slave responds to the user's moment
    np.testing.assert_allclose(runs["fe"], runs["b"], atol=0.02 * np.abs(runs["fe"]).max())


def run(element, m, d, steps):
    out = []
    assembly = Assembly(m, {"element": element})

    with assembly.active():
        assembly.start(d)
        stepping.advance(assembly, d, steps, after_step=lambda m, d: out.append(d.qpos.copy()))
    return np.array(out)


def test_linear_fe_disc_matches_a_bushing_with_its_6x6_stiffness():
    m = model()
    fe = fe_discs(m, EveryStage, LinearDisc(K))
    bushing = Bushings.bind(m, BushingTable(("D",), K[None], np.zeros((1, 6, 6)), "test"))
    a = run(fe, m, displaced(m), 300)
    b = run(bushing, m, displaced(m), 300)
    scale = np.abs(b - b[0]).max()
    assert scale > 1e-5
    assert np.abs(a - b).max() < 2e-3 * scale


def test_rk4_stages_do_not_advance_the_fe_history():
    m = model()
    disc = LinearDisc(K)
    fe = fe_discs(m, EveryStage, disc)
    d = displaced(m)
    with passive_forces(m, fe.apply):
        for _ in range(3):
            mujoco.mj_forward(m, d)  # repeated evaluations of the same state
        mujoco.mj_step(m, d)  # 4 stages
    assert len(disc.commits) == 1  # only the initial state; no stage was committed
    mujoco.mj_kinematics(m, d)
    fe.commit(m, d)
    assert len(disc.commits) == 2
    np.testing.assert_allclose(disc.commits[-1], fe.motion(d)[0])


def test_every_stage_solves_four_times_per_step_plus_the_commit():
    m = model()
    disc = LinearDisc(K)
    run(fe_discs(m, EveryStage, disc), m, displaced(m), 10)
    # initial solve; the first step starts away from it (5 solves); then stage 1 reuses the
    # committed solve of the previous step (4 solves a step)
    assert disc.solves == 1 + 5 + 9 * 4


def test_every_stage_solves_once_at_a_recorded_step():
    m = model()
    disc = LinearDisc(K)
    assembly = Assembly(m, {"element": fe_discs(m, EveryStage, disc)})
    d = displaced(m)
    with assembly.active():
        assembly.start(d)
        stepping.advance(assembly, d, 10, record_every=1)
    assert disc.solves == 1 + 5 + 9 * 4  # as without records


@pytest.mark.parametrize(("scheme", "tolerance"), [(Tangent, 0.01), (Regression, 0.03)])
def test_predictors_follow_the_reference_with_far_fewer_solves(scheme, tolerance):
    m = model()
    ref_disc, disc = LinearDisc(K), LinearDisc(K)
    a = run(fe_discs(m, EveryStage, ref_disc), m, displaced(m), 400)
    scaled = functools.partial(scheme, scale=MotionScale(5e-5, 5e-3))
    b = run(fe_discs(m, scaled, disc), m, displaced(m), 400)
    scale = np.abs(a - a[0]).max()
    assert np.abs(a - b).max() < tolerance * scale
    assert disc.solves * 20 <= ref_disc.solves


def test_the_tangent_scheme_is_exact_for_a_linear_disc():
    disc = LinearDisc(K)
    s = Tangent(disc)
    q = np.array([1e-4, 0, 2e-5, 0.01, 0, 0])
    np.testing.assert_allclose(s.predict(q, 0.01), -K @ q)
    s.accept(q, 0.01)  # beyond the motion scale: a check solve
    assert s.errors[-1] < 1e-12 and disc.solves == 2


class QuadraticDisc:
    """Test double: W = -K q - (q . A q) v, tangent -K - 2 v (A q)^T."""

    def __init__(self, k, a, v):
        self.k, self.a, self.v, self.solves = k, a, v, 0

    def wrench(self, q):
        return -self.k @ q - (q @ self.a @ q) * self.v

    def solve_motion(self, q, dt=None, *, tangent=True):
        self.solves += 1
        q = np.array(q)
        tan = -self.k - 2 * np.outer(self.v, self.a @ q)
        return types.SimpleNamespace(q=q, wrench=self.wrench(q), tangent=tan)

    def commit(self, sol):
        pass


def test_the_tangent_scheme_adds_the_curvature_between_its_last_two_solves():
    rng = np.random.default_rng(3)
    a = rng.normal(size=(6, 6))
    disc = QuadraticDisc(K, 1e6 * (a + a.T), rng.normal(size=6))
    s = Tangent(disc)
    d = np.array([2e-5, -1e-5, 1e-5, 2e-3, 1e-3, -1e-3])  # one motion scale
    s.accept(d, 1e-3)
    s.accept(2 * d, 2e-3)
    assert disc.solves == 3
    for c in (1.0, -1.0, 0.5):  # along the last solve-to-solve motion: exact
        q = 2 * d + c * d
        np.testing.assert_allclose(s.predict(q, 2e-3), disc.wrench(q), rtol=1e-10, atol=1e-12)
    q = 3 * d
    first_order = s.solution.wrench + s.solution.tangent @ d
    assert np.linalg.norm(first_order - disc.wrench(q)) > 1e-3 * np.linalg.norm(disc.wrench(q))


def test_coupled_runs_are_reproducible_bit_for_bit():
    m = model()
    a = run(fe_discs(m, Tangent, LinearDisc(K)), m, displaced(m), 100)
    b = run(fe_discs(m, Tangent, LinearDisc(K)), m, displaced(m), 100)
    np.testing.assert_array_equal(a, b)


def test_the_tangent_scheme_predicts_the_relaxation_of_a_held_fe_disc():
    from spine_mj.fe import levels

    disc = levels.build("C5-C6", n_layers=4)
    s = Tangent(disc)
    q = np.array([0, 0, -1e-5, 0, 0.01, 0])
    s.accept(q, 2e-3)  # beyond the motion scale: a (viscoelastic) solve at t = 2 ms
    assert s.t_ref == 2e-3 and np.any(s.rates != 0)
    held = disc.solve_motion(q, 3e-3).wrench  # the FE, slave held 3 ms longer
    without = s.solution.wrench
    error = np.linalg.norm(s.predict(q, 5e-3) - held)
    assert error < 0.05 * np.linalg.norm(without - held)


def test_the_tangent_scheme_extrapolates_the_fe_state_at_records():
    from spine_mj.fe import levels

    disc = levels.build("C5-C6", n_layers=4)
    s = Tangent(disc)
    q = np.array([0, 0, -1e-5, 0, 0.01, 0])
    s.accept(q, 2e-3)
    solves = s.counters.solves
    assert s.current(q, 2e-3) is s.solution  # a record at the solve itself
    near = s.current(q + 1e-7, 2.02e-3)  # 0.1 um later: extrapolated, not the stale solve
    assert near is not s.solution and s.counters.solves == solves
    np.testing.assert_array_equal(near.q, q + 1e-7)
    assert near.newton_iterations == 0 and near.dt == pytest.approx(2e-5)
    far = q + np.array([0, 0, 0, 0, 0.3 * s.initial_scale.rotation_rad, 0])
    assert s.scale.norm(far - q) < 1.0  # no re-solve
    state = s.current(far, 2.04e-3)  # inside the check interval
    assert s.counters.solves == solves and state.newton_iterations == 0
    np.testing.assert_allclose(state.wrench, s.predict(far, 2.04e-3))


def test_a_record_a_few_microns_after_a_solve_is_closer_to_a_solve_than_that_solve_is():
    from spine_mj.fe import levels, stress

    disc = levels.build("C5-C6", n_layers=4)
    s = Tangent(disc)
    q = np.array([0, 0, -1e-5, 0, 0.01, 0])
    s.accept(q, 2e-3)
    later = q + np.array([4e-6, 0, -2e-6, 0, 2e-4, 0])  # 4 um, 0.01 deg: within the check scale
    assert s.scale.norm(later - q) < 1.0
    peak = lambda sol: stress.element_stress(sol.fields, disc.params).von_mises.max()  # noqa: E731
    record = peak(s.current(later, 2.05e-3))
    exact = peak(disc.solve_motion(later, 5e-5))
    stale = peak(s.solution)
    assert abs(stale - exact) > 0.01 * exact
    assert abs(record - exact) < 0.1 * abs(stale - exact)


OFFSET = np.array([[0.001, 0.002, 0.0036]])
"""The FE's slave point P1 relative to the slave site, slave frame [m] (C5-C6: 3.6 mm)."""


def _generalized_force(m, fe, qpos):
    """The FE's generalised force at rest at ``qpos`` (no gravity: qfrc_smooth = J^T xfrc)."""
    d = mujoco.MjData(m)
    d.qpos[:] = qpos
    with passive_forces(m, fe.apply):
        mujoco.mj_forward(m, d)
    return d.qfrc_smooth.copy()


def _moved(m, qpos, v, h=1.0):
    out = qpos.copy()
    mujoco.mj_integratePos(m, out, v, h)
    return out


def test_gluing_at_an_offset_point_has_a_symmetric_stiffness():
    m = model()
    k = K + 1e3 * np.eye(6)[[2]].T @ np.eye(6)[[4]]  # a coupled, still symmetric disc
    k = 0.5 * (k + k.T)
    fe = fe_discs(m, EveryStage, LinearDisc(k), slave_offset=OFFSET)
    q0, h = m.qpos0.copy(), 1e-6
    stiffness = np.array(
        [
            -(
                _generalized_force(m, fe, _moved(m, q0, e, h))
                - _generalized_force(m, fe, _moved(m, q0, e, -h))
            )
            / (2 * h)
            for e in np.eye(6)
        ]
    ).T
    assert np.abs(stiffness).max() > 1e3
    np.testing.assert_allclose(stiffness, stiffness.T, atol=1e-6 * np.abs(stiffness).max())


def test_gluing_at_an_offset_point_does_no_work_around_a_closed_loop():
    # A disc that resists the translation of P1 only: its energy is a function of P1's position,
    # so the glued forces do no net work around a closed loop of the slave.
    m = model()
    fe = fe_discs(m, EveryStage, LinearDisc(np.diag([2e4, 3e4, 5e4, 0, 0, 0])), slave_offset=OFFSET)
    q0, n = m.qpos0.copy(), 96
    s = np.linspace(0, 2 * np.pi, n + 1)
    path = [
        _moved(
            m, q0, np.array([2e-3 * (1 - np.cos(t)), 0, 1e-3 * np.sin(t), 0, 0.09 * np.sin(t), 0])
        )
        for t in s
    ]
    work, gross = 0.0, 0.0
    for a, b in zip(path, path[1:]):
        dv = np.zeros(6)
        mujoco.mj_differentiatePos(m, dv, 1.0, a, b)
        step = _generalized_force(m, fe, _moved(m, a, dv, 0.5)) @ dv  # midpoint rule
        work, gross = work + step, gross + abs(step)
    assert gross > 1e-3  # J
    assert abs(work) < 1e-4 * gross


XML2 = """<mujoco><option timestep="1e-4" integrator="RK4" gravity="0 0 0"/><worldbody>
<body name="base" pos="0 0 0.1"><geom type="box" size=".02 .02 .01" mass="1"/>
  <site name="D_inf" pos="0 0 -0.012"/></body>
<body name="mid" pos="0 0 0.07"><freejoint/><geom type="box" size=".02 .02 .01" mass="0.5"/>
  <site name="D_sup" pos="0 0 0.018"/><site name="E_inf" pos="0.002 0 -0.012"/></body>
<body name="top" pos="0 0 0.04"><freejoint/><geom type="box" size=".02 .02 .01" mass="0.3"/>
  <site name="E_sup" pos="0.002 0 0.018"/></body>
</worldbody></mujoco>"""


class FailingDisc(LinearDisc):
    """A linear disc whose solve number ``fail_at`` raises a NumericalError."""

    def __init__(self, k, fail_at):
        super().__init__(k)
        self.fail_at = fail_at

    def solve_motion(self, q, dt=None, *, tangent=True):
        if self.solves + 1 == self.fail_at:
            raise NumericalError("FE disc E did not converge (test)")
        return super().solve_motion(q, dt, tangent=tangent)


def _two_discs(discs, threads):
    """Discs D and E; only E's motion triggers solves (D's scale is 1 m / 1 rad, no timed
    checks), so D solves only when it joins E."""
    spec = mujoco.MjSpec.from_string(XML2)
    add_glue_bodies(spec, ["base", "mid", "top"])
    m = compile_spec(spec)

    def scheme(disc):
        scale = MotionScale(1.0, 1.0) if disc is discs[0] else MotionScale(5e-5, 5e-3)
        return Tangent(disc, scale=scale, check_every_s=1.0, first_check_s=1.0)

    fe = FeDiscs(m, ["D", "E"], discs, scheme, threads=threads)
    d = mujoco.MjData(m)
    d.qpos[7:10] += [2e-4, -1e-4, 1e-4]  # only the top body (disc E) starts displaced
    return fe, m, d


@pytest.mark.parametrize("threads", [1, 2])
def test_two_discs_solve_together_whatever_the_threads(threads):
    discs = [LinearDisc(K), LinearDisc(0.5 * K)]
    fe, m, d = _two_discs(discs, threads)
    out = run(fe, m, d, 200)
    assert discs[0].solves == discs[1].solves > 3  # E is due, D joins it
    assert len(discs[0].commits) == len(discs[1].commits)
    ref_discs = [LinearDisc(K), LinearDisc(0.5 * K)]
    fe1, m1, d1 = _two_discs(ref_discs, 1)
    np.testing.assert_array_equal(out, run(fe1, m1, d1, 200))


def test_a_disc_failing_in_its_thread_stops_the_step_with_its_error():
    fe, m, d = _two_discs([LinearDisc(K), FailingDisc(0.5 * K, fail_at=3)], 2)
    with pytest.raises(NumericalError, match="FE disc E did not converge"):
        run(fe, m, d, 200)
