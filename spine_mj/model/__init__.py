"""Spine models: a recipe, the one assembly path, and :func:`load` for a whole region."""

from __future__ import annotations

from collections.abc import Mapping

from spine_mj.fe.materials import Materials
from spine_mj.model.assemble import CONTACT_IMPACT_FLOOR, assemble
from spine_mj.model.recipe import FeOptions, FusionOptions, ModelRecipe
from spine_mj.model.spine import SpineModel


def load(
    region: str,
    *,
    preload_N: float = 0.0,
    ligaments: bool = True,
    contacts: bool = True,
    fe_discs: tuple[str, ...] = (),
    coupling: str = "tangent",
    fe_backend: str = "superlu",
    fe_materials: Materials | None = None,
    fe_threads: int | None = None,
    disc_law: str = "exponential",
    fusion: FusionOptions | None = None,
    follower: bool = False,
    parameters: Mapping[str, float] | None = None,
) -> SpineModel:
    """Loads a spine region from the committed MJCF and binds its force elements.

    Args:
        region: ``"cervical"`` or ``"lumbar"``.
        preload_N: axial compressive preload the lumbar bushings are stiffened for
            (Gardner-Morse & Stokes 2004 factors); ignored for the cervical spine.
        ligaments: bind the ligaments (49 cervical, 35 lumbar); without them the tendons of the
            MJCF carry no force.
        contacts: bind the facet, spinous-process and upper-cervical contacts (23 cervical, 15
            lumbar).
        fe_discs: levels whose bushing is replaced by a co-simulated FE disc (``C5-C6``,
            ``C6-C7``, ``L3-L4``, ``L4-L5``).
        coupling: FE-call scheme of the FE discs: ``every-stage``, ``regression``, ``tangent``.
        fe_backend: sparse factorisation of the FE discs (``superlu``; ``pardiso`` with the
            optional pardiso extra, see :mod:`spine_mj.fe.linsolve`).
        fe_materials: the FE discs' materials (default: the packaged fe_materials.toml), e.g.
            ``Materials.packaged().with_assignments(["annulus.cervical_c10_MPa=0.4"])``.
        fe_threads: how many FE discs solve at once (None: one per disc, at most one per CPU
            core); the results do not depend on it.
        disc_law: ``exponential`` (the disc law with a neutral zone) or ``linear`` (the paper's).
        fusion: a fused level and its implant, e.g. ``FusionOptions("C6-C7", "graft",
            "iliac-crest")``: its bushing is replaced by the implant, condensed and glued at
            the level's reference points, and the ALL and PLL of the level are removed.
        follower: add the follower-load cable through guides on every vertebra of the loaded
            span (C2-T1, L1-S1); its tension is a load's ``follower_N``
            (``sm.PureMoment(..., follower_N=100)``).
        parameters: calibrated values to use instead of the packaged ones, e.g.
            ``{"capsule_slack_mm": 0.3}`` (names and bounds: ``spine-mj calibrate --list``).

    Returns:
        The :class:`SpineModel` (:func:`assemble` of the :class:`ModelRecipe`).
    """
    fe = FeOptions(
        coupling=coupling, backend=fe_backend, materials=fe_materials, threads=fe_threads
    )
    recipe = ModelRecipe(
        region,
        preload_N=preload_N,
        ligaments=ligaments,
        contacts=contacts,
        fe_discs=tuple(fe_discs),
        fe=fe,
        disc_law=disc_law,
        fusion=fusion,
        follower=follower,
        parameters=dict(parameters or {}),
    )
    return assemble(recipe)


__all__ = [
    "CONTACT_IMPACT_FLOOR",
    "FeOptions",
    "FusionOptions",
    "ModelRecipe",
    "SpineModel",
    "assemble",
    "load",
]
