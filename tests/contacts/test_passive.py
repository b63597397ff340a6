"""Contacts bound to MuJoCo models: reference loop, action-reaction, RK4 stages, rebound, ROM."""

import mujoco
import numpy as np
import pytest

from spine_mj.anatomy import load_anatomy
from spine_mj.binding.assembly import Assembly
from spine_mj.binding.callback import compile_spec
from spine_mj.contacts import law
from spine_mj.contacts.geometry import _reference_single
from spine_mj.contacts.passive import Contacts, bind_contacts
from spine_mj.contacts.placement import ContactTable, add_contacts, load_contacts
from spine_mj.errors import InputError
from spine_mj.model import load as load_model
from spine_mj.protocols import stepping
from spine_mj.protocols.loads import PureMoment
from spine_mj.protocols.simulate import simulate
from spine_mj.xml.builder import build_spec


@pytest.fixture(autouse=True)
def no_callback_left():
    yield
    assert mujoco.get_mjcb_passive() is None


def _spine(region):
    anatomy = load_anatomy(region)
    spec = build_spec(anatomy, contacts=False)
    add_contacts(spec, anatomy)
    return anatomy, spec, compile_spec(spec)


@pytest.fixture(scope="module")
def cervical():
    return _spine("cervical")


def _extended(model, angle_deg=6.0, seed=0):
    """Data with every vertebra extended relative to its inferior neighbour, random velocities."""
    data = mujoco.MjData(model)
    rng = np.random.default_rng(seed)
    for j in range(model.njnt):
        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_BALL:
            half = -0.5 * np.radians(angle_deg)
            data.qpos[model.jnt_qposadr[j] : model.jnt_qposadr[j] + 4] = [
                np.cos(half),
                0.0,
                np.sin(half),
                0.0,
            ]
    data.qvel[:] = rng.normal(scale=0.05, size=model.nv)
    mujoco.mj_forward(model, data)
    return data


def _site_velocity(model, data, site, point):
    """World linear velocity of the site's body material point at ``point`` (mj_objectVelocity)."""
    res = np.zeros(6)
    mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_SITE, site, res, 0)
    return res[3:] + np.cross(res[:3], point - data.site_xpos[site])


def test_vectorised_equals_the_scalar_reference_inside_the_model(cervical):
    _, _, model = cervical
    contacts = Contacts.bind(model, load_contacts("cervical"), hysteresis="paper")
    data = _extended(model)
    k = len(contacts.names)
    stored = np.linspace(0.005, 0.5, k)  # some contacts persisting with a stored impact speed
    memory = contacts.memory(data)
    memory.in_contact_prev[:] = np.arange(k) % 2 == 0
    memory.impact_velocity[:] = np.where(memory.in_contact_prev, stored, 0.0)
    f = contacts.evaluate(data)
    assert f.in_contact.sum() >= 4  # the posture puts several contacts in contact
    for i, name in enumerate(contacts.names):
        s, p = model.site(f"{name}_sphere").id, model.site(f"{name}_plane").id
        centre = data.site_xpos[s]
        rate = -(_site_velocity(model, data, s, centre) - _site_velocity(model, data, p, centre))
        normal = data.site_xmat[p].reshape(3, 3)[:, 2]
        persisting = memory.in_contact_prev[i] and f.in_contact[i]
        v_impact = stored[i] if persisting else max(rate @ normal, law.IMPACT_VELOCITY_FLOOR)
        ref = _reference_single(
            centre,
            data.site_xpos[p],
            normal,
            _site_velocity(model, data, s, centre),
            _site_velocity(model, data, p, centre),
            contacts.radius[i],
            contacts.plane_limit[i],
            v_impact,
            stiffness=contacts.stiffness[i],
            exponent=contacts.exponent[i],
            restitution=contacts.restitution[i],
        )
        assert bool(f.in_contact[i]) == ref["in_contact"], name
        assert f.penetration[i] == pytest.approx(ref["penetration"], abs=1e-12)
        assert f.penetration_rate[i] == pytest.approx(ref["penetration_rate"], abs=1e-12)
        assert f.magnitude[i] == pytest.approx(ref["magnitude"], rel=1e-10, abs=1e-10)
        np.testing.assert_allclose(f.point[i], ref["point"], atol=1e-12)
        np.testing.assert_allclose(f.force[i], ref["force"], rtol=1e-10, atol=1e-10)


def test_default_damping_rebounds_at_e():
    table = load_contacts("lumbar")
    _, _, model = _spine("lumbar")
    rebound = Contacts.bind(model, table)
    paper = Contacts.bind(model, table, hysteresis="paper")
    np.testing.assert_allclose(rebound.hysteresis, law.hysteresis_for_rebound(0.476))
    np.testing.assert_allclose(paper.hysteresis, 0.75 * (1 - 0.476**2))
    np.testing.assert_allclose(law.rebound_restitution(rebound.hysteresis), 0.476, rtol=1e-9)


def test_generalised_forces_are_equal_and_opposite_point_forces(cervical):
    # qfrc = J_sphere(point)^T F - J_plane(point)^T F, Jacobians from mj_jac, and apply adds.
    _, _, model = cervical
    contacts = bind_contacts(model, "cervical")
    data = _extended(model)
    f = contacts.evaluate(data)
    expected = np.zeros(model.nv)
    for i in np.flatnonzero(f.magnitude > 0):
        for body, sign in (
            (contacts.sites.body[i], 1.0),
            (contacts.sites.body[i + len(f.point)], -1.0),
        ):
            jacp = np.zeros((3, model.nv))
            mujoco.mj_jac(model, data, jacp, None, f.point[i], int(body))
            expected += sign * jacp.T @ f.force[i]
    assert np.abs(expected).max() > 1.0
    data.qfrc_passive[:] = 1.0
    contacts.apply(model, data)
    np.testing.assert_allclose(data.qfrc_passive - 1.0, expected, rtol=1e-9, atol=1e-9)


def test_rk4_stages_do_not_commit(cervical):
    _, _, model = cervical
    contacts = bind_contacts(model, "cervical")
    data = _extended(model)
    memory = contacts.memory(data)
    before = (memory.impact_velocity.copy(), memory.in_contact_prev.copy())
    for _ in range(4):
        contacts.apply(model, data)
        contacts.observe(data)
    np.testing.assert_array_equal(memory.impact_velocity, before[0])
    np.testing.assert_array_equal(memory.in_contact_prev, before[1])
    contacts.commit(model, data)
    assert memory.in_contact_prev.sum() >= 4
    other = mujoco.MjData(model)  # another run of the same contacts: its own memory
    assert not contacts.memory(other).in_contact_prev.any()
    contacts.start(model, data)
    assert not contacts.memory(data).in_contact_prev.any()


def _two_bodies(v_ball, *, free_plane=False, offset=(0.0, 0.0), dt=1e-5):
    """A ball (sphere site, r = 3 mm) approaching a slab (plane site, normal +z) at ``v_ball``."""
    spec = mujoco.MjSpec()
    spec.option.timestep = dt
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_RK4
    spec.option.gravity = [0.0, 0.0, 0.0]
    slab = spec.worldbody.add_body(name="slab", pos=[0, 0, 0])
    if free_plane:
        slab.add_freejoint()
    slab.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.01, 0.01, 0.002], pos=[0, 0, -0.002],
                  mass=0.2, contype=0, conaffinity=0)  # fmt: skip
    slab.add_site(name="hit_plane", pos=[0, 0, 0])
    ball = spec.worldbody.add_body(name="ball", pos=[offset[0], offset[1], 0.0035])
    ball.add_freejoint()
    ball.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.003, 0, 0], mass=0.05,
                  contype=0, conaffinity=0)  # fmt: skip
    ball.add_site(name="hit_sphere", pos=[0, 0, 0])
    model = compile_spec(spec)
    data = mujoco.MjData(model)
    data.qvel[-6:-3] = v_ball
    table = ContactTable(
        names=("hit",),
        sphere_body=("ball",),
        plane_body=("slab",),
        radius=np.array([3e-3]),
        plane_limit=np.array([1e-2]),
        neutral_gap=np.array([0.0]),
        facet_angles=np.full((1, 2), np.nan),
        stiffness=np.array([law.PAPER_STIFFNESS]),
        exponent=np.array([law.PAPER_EXPONENT]),
        restitution=np.array([law.PAPER_RESTITUTION]),
        friction=np.array([0.0]),
        sources=("test",),
    )
    return model, data, Contacts.bind(model, table)


def _run(model, data, contacts, steps):
    """RK4 steps with the contact element, committed once per accepted step."""
    assembly = Assembly(model, {"contacts": contacts})
    with assembly.active():
        stepping.begin(assembly, data)
        stepping.advance(assembly, data, steps)


@pytest.mark.parametrize("speed", [0.05, 0.3, 1.5])
def test_dropped_sphere_rebounds_at_e(speed):
    model, data, contacts = _two_bodies([0.0, 0.0, -speed])
    # 0.5 mm to fall, the Hertz contact lasts ~3 ms: run until well after separation.
    duration = 0.5e-3 / speed + 8e-3
    _run(model, data, contacts, int(duration / model.opt.timestep))
    assert not contacts.memory(data).in_contact_prev[0]
    rebound = data.qvel[-4] / speed
    assert rebound == pytest.approx(law.PAPER_RESTITUTION, rel=0.05)


def test_free_impact_conserves_momentum():
    # Oblique, off-centre impact on a free slab: the contact force pair is internal.
    model, data, contacts = _two_bodies([0.2, -0.1, -0.6], free_plane=True, offset=(4e-3, 2e-3))
    mujoco.mj_forward(model, data)
    mujoco.mj_subtreeVel(model, data)
    p0, l0 = data.subtree_linvel[0].copy(), data.subtree_angmom[0].copy()
    _run(model, data, contacts, 1200)
    mujoco.mj_subtreeVel(model, data)
    assert data.qvel[-4] > 0.0  # bounced
    np.testing.assert_allclose(data.subtree_linvel[0], p0, atol=1e-9)
    np.testing.assert_allclose(data.subtree_angmom[0], l0, atol=1e-11)


def test_bind_errors_name_the_contact(cervical):
    _, _, model = cervical
    table = load_contacts("cervical")
    lumbar_model = _spine("lumbar")[2]
    with pytest.raises(InputError, match="FJ_C2_C3_l_sphere"):
        Contacts.bind(lumbar_model, table)
    wrong = table.select(["SP_C5_C6"])
    wrong = ContactTable(**{**wrong.__dict__, "plane_body": ("C7",)})
    with pytest.raises(InputError, match=r"SP_C5_C6.*plane_body.*C7.*C6"):
        Contacts.bind(model, wrong)
    with pytest.raises(InputError, match="hysteresis"):
        Contacts.bind(model, table, hysteresis="eq22")
    with pytest.raises(InputError, match="impact_velocity_floor"):
        Contacts.bind(model, table, impact_velocity_floor=0.0)


@pytest.mark.parametrize("region, moment", [("cervical", 2.0), ("lumbar", 15.0)])
def test_facets_resist_extension_and_spinous_processes_stay_apart(region, moment):
    """Without ligaments, extension loads the facets; the spinous processes, about 3-12 mm
    apart at neutral (sourced gaps), stay apart at these rotations (a few degrees per level).

    Cervical: 2 N m turns the subaxial levels 2.4-4.9 deg within 0.2 s; at 3 N m C3-C4 (the
    shortest proxy gap, its 3.2 mm interspinous-ligament path) reaches 4.1 deg and touches.
    """
    load = PureMoment("extension", moment, ramp_s=0.1)
    rom = {}
    for label in ("without", "with"):
        spine = load_model(region, ligaments=False, contacts=label == "with")
        run = simulate(spine, load, 0.2)
        rom[label] = (-run.rotation_deg(1)).sum(axis=1).max()
        if label == "with":
            force = run.elements["contacts"]["force_N"]
            names = run.element_names["contacts"]
            facets = [n.startswith("FJ") for n in names]
            spinous = [n.startswith("SP") for n in names]
            assert force[:, facets].max() > 1.0
            assert force[:, spinous].max() == 0.0
            assert np.all(np.isfinite(force))
    assert rom["without"] > 1.0
    assert rom["with"] < rom["without"]
