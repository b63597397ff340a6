"""The one assembly path: a :class:`ModelRecipe` -> a compiled, bound :class:`SpineModel`.

A whole region starts from its committed MJCF (``spine_mj/xml``); a functional spinal unit from
the builder's MjSpec of its two segments, with the ligaments and contacts that join exactly
them. FE parts get their glue bodies before compiling; then every force element is bound to the
compiled model once.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from spine_mj.anatomy import Anatomy, load_anatomy
from spine_mj.binding.balance import balancing_wrench
from spine_mj.binding.callback import compile_spec
from spine_mj.binding.pairs import SitePairs
from spine_mj.bushings.params import load_bushings, preload_factor
from spine_mj.bushings.passive import Bushings
from spine_mj.bushings.segment import ligament_share
from spine_mj.contacts.passive import Contacts
from spine_mj.contacts.placement import ContactTable, add_contacts, load_contacts
from spine_mj.coupling.glue import IMPLANT_SUFFIX, SUFFIX, add_glue_bodies
from spine_mj.errors import InputError
from spine_mj.ligaments.materials import SIDE, load_materials
from spine_mj.ligaments.passive import Ligaments
from spine_mj.ligaments.paths import add_ligaments, ligament_paths
from spine_mj.model.recipe import ModelRecipe
from spine_mj.model.spine import SpineModel
from spine_mj.xml import model_path
from spine_mj.xml.builder import build_spec

CONTACT_IMPACT_FLOOR = 0.03
"""Impact-velocity floor of the spine's contacts [m/s]. With eq 22's damping D ~ 1 / v_impact,
contacts that close at 10 mm/s bring the fastest mode within 5-7 % of RK4's stability limit at
the model steps; 30 mm/s keeps a margin (``benchmarks/contacts.py --stability``). Slower impacts
are damped as if they had hit at 30 mm/s."""


def assemble(recipe: ModelRecipe) -> SpineModel:
    """Builds, compiles and binds the model of ``recipe``.

    Raises:
        InputError: an unknown level, an FE disc at a level without one, bad FE options, a
            fused level the model lacks or that has an FE disc.
    """
    anatomy = recipe_anatomy(recipe)
    levels = [d.name for d in anatomy.discs]
    unknown = [lv for lv in recipe.fe_discs if lv not in levels]
    if unknown:
        where = f"the {recipe.region} model" if recipe.level is None else f"the {recipe.level} FSU"
        raise InputError(f"fe-disc: {', '.join(unknown)} is not a level of {where}")
    fused = _check_fusion(recipe, levels)
    spec, ligament_names, contacts = _spec(recipe, anatomy)
    if ligament_names is None:  # every tendon of the MJCF is a ligament (before the cable)
        ligament_names = tuple(t.name for t in spec.tendons)
    guides = _follower(recipe, spec, anatomy)
    if recipe.fe_discs:
        from spine_mj.coupling.spine_discs import check_levels

        check_levels(recipe.fe_discs, recipe.fe.coupling)
    for names, suffix in ((recipe.fe_discs, SUFFIX), (fused, IMPLANT_SUFFIX)):
        glued = [d for d in anatomy.discs if d.name in names]
        add_glue_bodies(spec, [s for d in glued for s in (d.superior, d.inferior)], suffix)
    model = compile_spec(spec)
    replaced = set(recipe.fe_discs) | set(fused)
    materials = load_materials(recipe.region, parameters=dict(recipe.parameters))
    bushing_levels = [lv for lv in levels if lv not in replaced]
    elements = _bushings(model, recipe, bushing_levels, materials, ligament_names)
    if recipe.ligaments:
        names = _without_removed(model, ligament_names, recipe.fusion)
        elements["ligaments"] = Ligaments.bind(model, materials, names=names)
    if recipe.contacts:
        elements["contacts"] = Contacts.bind(
            model, contacts, impact_velocity_floor=CONTACT_IMPACT_FLOOR
        )
    if guides is not None:
        from spine_mj.follower.cable import FollowerCable

        elements["follower"] = FollowerCable.bind(model, guides)
    if recipe.fe_discs:
        elements["fe_discs"] = _fe_discs(model, recipe)
    if fused:
        elements["implants"] = _implants(model, recipe.fusion)
    load = neutral_load(model, elements)
    elements["bushings"] = balanced_at_neutral(model, elements, load)
    if "fe_discs" in elements:
        elements["fe_discs"] = elements["fe_discs"].balanced(model, load)
    return SpineModel(model, elements, recipe=recipe, anatomy=anatomy, spec=spec)


def balanced_at_neutral(
    model: mujoco.MjModel, elements: dict, load: np.ndarray | None = None
) -> Bushings:
    """The bushings with the preload that puts the model in equilibrium at its neutral posture.

    At ``qpos0`` the other elements (ligament pretension) load every level; each bushing gets
    rest coordinates (:class:`~spine_mj.bushings.passive.Bushings` ``offset``) at which, at the
    neutral posture, it exerts the opposite wrench: the disc's share of the pretension. A level's
    force elements act between its two vertebrae, so at rest only that level's joint feels them,
    and one 6x6 solve per level balances it. Levels with an FE disc have no bushing: their disc
    is prestressed instead (:meth:`spine_mj.coupling.fe_discs.FeDiscs.balanced`).

    Args:
        model: the compiled model.
        elements: its force elements, the bushings among them.
        load: :func:`neutral_load` of the elements, if already computed.
    """
    bushings = elements["bushings"]
    if not bushings.names:
        return bushings
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)  # positions, com and cdof at qpos0, at rest
    load = neutral_load(model, elements) if load is None else load
    wrench = balancing_wrench(model, data, bushings.pairs, load)
    return dataclasses.replace(bushings, offset=bushings.rest_for(wrench))


def neutral_load(model: mujoco.MjModel, elements: dict) -> np.ndarray:
    """(nv,) generalised forces at ``qpos0``, at rest, of every element but the discs.

    The discs (bushings, FE discs) are what balances it: see :func:`balanced_at_neutral` and
    :meth:`spine_mj.coupling.fe_discs.FeDiscs.balanced`.
    """
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    data.qfrc_passive[:] = 0.0
    data.xfrc_applied[:] = 0.0
    for name, element in elements.items():
        if name not in ("bushings", "fe_discs"):
            element.apply(model, data)
    return data.qfrc_passive.copy()


def recipe_anatomy(recipe: ModelRecipe) -> Anatomy:
    """The anatomy of the recipe: the region's, or the two segments of its FSU."""
    anatomy = load_anatomy(recipe.region)
    if recipe.level is None:
        return anatomy
    discs = [d for d in anatomy.discs if d.name == recipe.level]
    if not discs:
        names = ", ".join(d.name for a in ("cervical", "lumbar") for d in load_anatomy(a).discs)
        raise InputError(f"level: expected one of {names}, got {recipe.level!r}")
    disc = discs[0]
    sup = anatomy.segment(disc.superior)
    inf = dataclasses.replace(anatomy.segment(disc.inferior), inferior=None)
    return Anatomy(recipe.region, (sup, inf), (disc,), anatomy.sources)


def _spec(
    recipe: ModelRecipe, anatomy: Anatomy
) -> tuple[mujoco.MjSpec, tuple[str, ...] | None, ContactTable]:
    """The MjSpec, the ligament names to bind (None: all) and the contact table."""
    contacts = load_contacts(recipe.region, parameters=dict(recipe.parameters))
    if recipe.level is None:
        return mujoco.MjSpec.from_file(str(model_path(recipe.region))), None, contacts
    pair = {s.name for s in anatomy.segments}
    spec = build_spec(anatomy, ligaments=False, contacts=False)
    paths = tuple(p for p in ligament_paths(load_anatomy(recipe.region)) if set(p.segments) <= pair)
    add_ligaments(spec, anatomy, paths=paths)
    names = [
        n
        for n, a, b in zip(contacts.names, contacts.sphere_body, contacts.plane_body)
        if {a, b} <= pair
    ]
    contacts = contacts.select(names)
    add_contacts(spec, anatomy, contacts)
    return spec, tuple(p.name for p in paths), contacts


def _follower(recipe: ModelRecipe, spec: mujoco.MjSpec, anatomy: Anatomy):
    """Adds the follower cable to ``spec`` if the recipe asks for it; returns its guides.

    An FSU's guide and the guides above FE discs are taken at the recipe's ``preload_N``: every
    protocol builds a follower-load model for its tension (``preload_N`` = the follower force).
    """
    if not recipe.follower:
        return None
    from spine_mj.follower.guides import add_follower, load_guides

    guides = load_guides(anatomy, force_N=recipe.preload_N)
    add_follower(spec, anatomy, guides, tuple(recipe.fe_discs), recipe.preload_N)
    return guides


def _bushings(model: mujoco.MjModel, recipe: ModelRecipe, levels: list[str], materials, names):
    """The bushings of ``levels``: the disc alone where the disc law's reference includes ligaments.

    A reference that includes ligaments (Moroney's cervical disc segments keep the ALL and PLL)
    leaves the bushing the reference moment less those ligaments' share at that rotation
    (:func:`spine_mj.bushings.segment.ligament_share`), whether or not the model binds them:
    the bushing is the disc.
    """
    table = load_bushings(
        recipe.region,
        parameters=dict(recipe.parameters),
        rotation_law=recipe.disc_law == "exponential",
    ).select(levels)
    if table.segment is not None:
        table = table.less(_segment_share(model, table, materials, names))
    if recipe.region == "lumbar":
        table = table.scaled(preload_factor(recipe.preload_N))
    return {"bushings": Bushings.bind(model, table)}


def _segment_share(model: mujoco.MjModel, table, materials, names) -> np.ndarray:
    """(N, 3, 2) the moment the segment references' ligaments carry (see :func:`_bushings`)."""
    tags = {
        f"{kind}_{lv.replace('-', '_')}" for kind in table.segment.ligaments for lv in table.levels
    }
    included = [n for n in names if SIDE.sub("", n) in tags]
    if not included:
        return np.zeros_like(table.segment.angle)
    pairs = SitePairs.bind(model, table.levels)
    ligaments = Ligaments.bind(model, materials, names=included)
    seg = table.segment
    return ligament_share(
        model, pairs, ligaments, seg.angle, table.stiffness[:, :3, :3], seg.preload
    )


def _check_fusion(recipe: ModelRecipe, levels: list[str]) -> tuple[str, ...]:
    """The fused level (or none); InputError for a level the model lacks or that has an FE disc."""
    fusion = recipe.fusion
    if fusion is None:
        return ()
    if fusion.level not in levels:
        raise InputError(
            f"fusion level {fusion.level!r}: expected a level of the {recipe.region} model "
            f"({', '.join(levels)})"
        )
    if fusion.level in recipe.fe_discs:
        raise InputError(f"fusion level {fusion.level}: it cannot also have an FE disc")
    return (fusion.level,)


def _without_removed(model: mujoco.MjModel, names, fusion) -> tuple[str, ...] | None:
    """The ligament tendons to bind: ``names`` (None: all) less those the discectomy removed."""
    if fusion is None or not fusion.removed_ligaments:
        return names
    if names is None:
        names = tuple(model.tendon(i).name for i in range(model.ntendon))
    suffix = fusion.level.replace("-", "_")
    removed = {f"{kind}_{suffix}" for kind in fusion.removed_ligaments}
    return tuple(n for n in names if SIDE.sub("", n) not in removed)


def _implants(model: mujoco.MjModel, fusion):
    from spine_mj.coupling.implants import GluedImplants, fusion_parts

    return GluedImplants(model, fusion_parts(fusion.level, fusion.implant, fusion.material))


def _fe_discs(model: mujoco.MjModel, recipe: ModelRecipe):
    from spine_mj.coupling.spine_discs import bind_fe_discs

    fe = recipe.fe
    return bind_fe_discs(
        model,
        recipe.fe_discs,
        coupling=fe.coupling,
        viscous=fe.viscous,
        check_every_s=fe.check_every_s,
        target_error=fe.target_error,
        backend=fe.backend,
        materials=fe.materials,
        threads=fe.threads,
    )
