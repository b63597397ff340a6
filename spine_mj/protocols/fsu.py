"""Functional spinal units: two vertebrae with their ligaments, contacts and disc.

``fsu_model("C5-C6")`` builds the level's superior vertebra free on the fixed inferior one, with
the ligaments and contacts that join exactly these two, and a bushing or a co-simulated FE disc;
``range_of_motion`` then gives the rotation the seed paper's Table 5 reports.
"""

from __future__ import annotations

import dataclasses

from spine_mj.anatomy import Anatomy, load_anatomy
from spine_mj.bushings.params import load_bushings
from spine_mj.bushings.passive import Bushings
from spine_mj.contacts.passive import Contacts
from spine_mj.contacts.placement import add_contacts, load_contacts
from spine_mj.coupling.callback import compile_spec
from spine_mj.errors import InputError
from spine_mj.ligaments.materials import load_materials
from spine_mj.ligaments.passive import Ligaments
from spine_mj.ligaments.paths import add_ligaments, ligament_paths
from spine_mj.model import CONTACT_IMPACT_FLOOR, SpineModel
from spine_mj.xml.builder import build_spec

TABLE5 = {
    # level: mode: (the seed's model, experiment) rotation [deg]; Moroney et al. 1988 (C5-C6),
    # Heuer et al. 2007 (L4-L5); seed Table 5
    "C5-C6": {"flexion": (3.26, 5.55), "extension": (5.28, 3.52),
              "lateral-bending": (10.66, 4.71), "axial-rotation": (8.25, 1.85)},
    "L4-L5": {"flexion": (6.86, 7.14), "extension": (3.60, 4.92),
              "lateral-bending": (5.43, 6.12), "axial-rotation": (4.42, 3.45)},
}  # fmt: skip


def fsu_anatomy(level: str) -> Anatomy:
    """The two segments and the disc space of ``level`` (the inferior segment fixed)."""
    region = "cervical" if level.startswith("C") else "lumbar"
    anatomy = load_anatomy(region)
    discs = [d for d in anatomy.discs if d.name == level]
    if not discs:
        names = ", ".join(d.name for a in ("cervical", "lumbar") for d in load_anatomy(a).discs)
        raise InputError(f"level: expected one of {names}, got {level!r}")
    disc = discs[0]
    sup = anatomy.segment(disc.superior)
    inf = dataclasses.replace(anatomy.segment(disc.inferior), inferior=None)
    return Anatomy(region, (sup, inf), (disc,), anatomy.sources)


def fsu_model(
    level: str,
    *,
    fe_disc: bool = False,
    coupling: str = "tangent",
    fe_backend: str = "superlu",
    fe_materials: dict | None = None,
) -> SpineModel:
    """The functional spinal unit of ``level`` ready to simulate.

    ``fe_backend``: the FE disc's solver; ``fe_materials``: its material tables (layout of
    fe_materials.toml, default that file).
    """
    anatomy = fsu_anatomy(level)
    pair = {s.name for s in anatomy.segments}
    spec = build_spec(anatomy, ligaments=False, contacts=False)
    paths = tuple(
        p for p in ligament_paths(load_anatomy(anatomy.region)) if set(p.segments) <= pair
    )
    add_ligaments(spec, anatomy, paths=paths)
    table = load_contacts(anatomy.region)
    names = [
        n for n, a, b in zip(table.names, table.sphere_body, table.plane_body) if {a, b} <= pair
    ]
    table = table.select(names)
    add_contacts(spec, anatomy, table)
    model = compile_spec(spec)
    lig_names = [p.name for p in paths]
    elements = {}
    if fe_disc:
        from spine_mj.coupling.spine_discs import bind_fe_discs

        elements["fe_discs"] = bind_fe_discs(
            model,
            (level,),
            coupling=coupling,
            viscous=False,
            check_every_s=0.05,
            backend=fe_backend,
            table=fe_materials,
        )
    else:
        elements["bushings"] = Bushings.bind(model, load_bushings(anatomy.region).select([level]))
    elements["ligaments"] = Ligaments.bind(model, load_materials(anatomy.region), names=lig_names)
    elements["contacts"] = Contacts.bind(model, table, impact_velocity_floor=CONTACT_IMPACT_FLOOR)
    return SpineModel(anatomy.region, anatomy, spec, model, elements)
