"""A spine region ready to simulate: the compiled MJCF plus its force elements, bound once."""

from __future__ import annotations

import contextlib
import dataclasses
from collections.abc import Iterator
from typing import Protocol

import mujoco

from spine_mj.anatomy import REGIONS, Anatomy, load_anatomy
from spine_mj.bushings.params import load_bushings, preload_factor
from spine_mj.bushings.passive import Bushings
from spine_mj.contacts.passive import bind_contacts
from spine_mj.coupling.callback import compile_spec, passive_forces
from spine_mj.errors import InputError
from spine_mj.ligaments.passive import bind_ligaments
from spine_mj.xml import model_path


class ForceElement(Protocol):
    """What the passive dispatcher needs of a force element (bushings, ligaments, contacts...).

    ``apply`` may run several times per step (RK4 stages) and must not change any state. Elements
    with evolving state (contact impact velocity, FE history) also define
    ``commit(model, data) -> None``, which the stepping loop calls once after every accepted step,
    with positions, ``subtree_com`` and ``cvel`` recomputed at the accepted state. Elements that
    write ``xfrc_applied`` (FE discs) define ``begin_step(data)`` / ``end_step(data)``, called
    around every ``mj_step`` and ``mj_forward`` to keep the user's own loads.
    """

    names: tuple[str, ...]
    """One name per item (level, ligament, contact), in the order of the observed arrays."""

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Adds this element's generalised forces to ``data.qfrc_passive`` (never assigns)."""

    def observe(self, data: mujoco.MjData) -> dict:
        """Arrays worth recording now: first axis = items, unit in the key (``force_N``)."""


@dataclasses.dataclass
class SpineModel:
    """A compiled spine with bound force elements.

    Attributes:
        region: ``"cervical"`` or ``"lumbar"``.
        anatomy: the data the model was built from.
        spec: the MjSpec loaded from the committed MJCF (edit and recompile for variants).
        model: the compiled MjModel.
        elements: force elements by name (``"bushings"``; later ligaments, contacts, FE discs).
    """

    region: str
    anatomy: Anatomy
    spec: mujoco.MjSpec
    model: mujoco.MjModel
    elements: dict[str, ForceElement]

    @property
    def top_body(self) -> str:
        """Name of the top body, where loads are applied (``head`` or ``L1``)."""
        return self.anatomy.segments[0].name

    @property
    def levels(self) -> tuple[str, ...]:
        """Level names top to bottom (``C0-C1`` ... ``C7-T1``)."""
        return tuple(d.name for d in self.anatomy.discs)

    def passive(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """The passive-force function: every element adds its forces."""
        for element in self.elements.values():
            element.apply(model, data)

    @contextlib.contextmanager
    def active(self) -> Iterator[None]:
        """Inside the block, stepping ``self.model`` includes the force elements."""
        with passive_forces(self.model, self.passive):
            yield


CONTACT_IMPACT_FLOOR = 0.03
"""Impact-velocity floor of the spine's contacts [m/s]. With eq 22's damping D ~ 1 / v_impact,
contacts that close at 10 mm/s bring the fastest mode within 5-7 % of RK4's stability limit at
the model steps; 30 mm/s keeps a margin (``benchmarks/contacts.py --stability``). Slower impacts
are damped as if they had hit at 30 mm/s."""


def load(
    region: str,
    *,
    preload_N: float = 0.0,
    ligaments: bool = True,
    contacts: bool = True,
    fe_discs: tuple[str, ...] = (),
    coupling: str = "tangent",
    fe_backend: str = "superlu",
    fe_materials: dict | None = None,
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
        fe_materials: material tables of the FE discs in the layout of fe_materials.toml
            (default: that file); e.g. ``spine_mj.fe.overrides.apply(levels.materials(),
            ["annulus.cervical_c10_MPa=0.4"])[0]``.

    Returns:
        The :class:`SpineModel`.
    """
    if region not in REGIONS:
        raise InputError(f"region: expected one of {', '.join(REGIONS)}, got {region!r}")
    anatomy = load_anatomy(region)
    spec = mujoco.MjSpec.from_file(str(model_path(region)))
    model = compile_spec(spec)
    unknown = [lv for lv in fe_discs if lv not in [d.name for d in anatomy.discs]]
    if unknown:
        raise InputError(f"fe-disc: {', '.join(unknown)} is not a level of the {region} model")
    bushed = [d.name for d in anatomy.discs if d.name not in fe_discs]
    table = load_bushings(region).select(bushed)
    if region == "lumbar":
        table = table.scaled(preload_factor(preload_N))
    elements: dict[str, ForceElement] = {"bushings": Bushings.bind(model, table)}
    if ligaments:
        elements["ligaments"] = bind_ligaments(model, region)
    if contacts:
        elements["contacts"] = bind_contacts(
            model, region, impact_velocity_floor=CONTACT_IMPACT_FLOOR
        )
    if fe_discs:
        from spine_mj.coupling.spine_discs import bind_fe_discs

        elements["fe_discs"] = bind_fe_discs(
            model, tuple(fe_discs), coupling=coupling, backend=fe_backend, table=fe_materials
        )
    return SpineModel(region, anatomy, spec, model, elements)
