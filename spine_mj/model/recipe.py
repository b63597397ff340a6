"""What a spine model is made of: a frozen recipe that :func:`spine_mj.model.assemble` builds."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping

from spine_mj.anatomy import REGIONS
from spine_mj.anatomy.parameters import parameter_values
from spine_mj.errors import InputError
from spine_mj.fe.materials import Materials


@dataclasses.dataclass(frozen=True)
class FeOptions:
    """How the FE discs are built and co-simulated.

    Attributes:
        coupling: FE-call scheme: ``every-stage``, ``regression`` or ``tangent``.
        backend: sparse factorisation (``superlu``; ``pardiso`` with the optional extra).
        materials: the discs' materials (None: the packaged fe_materials.toml).
        viscous: Prony viscoelasticity on.
        check_every_s: the scheme's longest interval between checks [s] (None: its default).
        target_error: the tangent scheme's target prediction error (None: its default).
        threads: how many FE discs solve at once (None: one per disc, at most one per CPU
            core); the results do not depend on it.
    """

    coupling: str = "tangent"
    backend: str = "superlu"
    materials: Materials | None = None
    viscous: bool = True
    check_every_s: float | None = None
    target_error: float | None = None
    threads: int | None = None

    def __post_init__(self) -> None:
        if self.threads is not None and (
            isinstance(self.threads, bool) or not isinstance(self.threads, int) or self.threads < 1
        ):
            raise InputError(f"FE threads: expected a whole number >= 1, got {self.threads!r}")


DISC_LAWS = ("exponential", "linear")
IMPLANTS = ("graft", "cage", "graft+plate", "cage+plate")
"""Implants of a fused level: ``graft`` (the disc substitute of one material) or ``cage`` (PEEK,
filled with the material), alone or with an anterior titanium plate and four screws
(``implant_plates.csv``)."""
DISCECTOMY_LIGAMENTS = ("ALL", "PLL")
"""Ligaments of the fused level removed by default with the disc: an anterior discectomy opens the
anterior longitudinal ligament and usually resects the posterior one to decompress the canal."""


@dataclasses.dataclass(frozen=True)
class FusionOptions:
    """A fused level: its disc (bushing) replaced by an implant bonded to both endplates.

    Attributes:
        level: the fused level (``C6-C7``).
        implant: one of :data:`IMPLANTS`.
        material: the graft material (``spine_mj/data/implant_materials.csv``).
        removed_ligaments: ligament types of the fused level removed with the disc
            (default :data:`DISCECTOMY_LIGAMENTS`; ``()`` keeps them all).
    """

    level: str
    implant: str = "graft"
    material: str = "bone-graft"
    removed_ligaments: tuple[str, ...] = DISCECTOMY_LIGAMENTS

    def __post_init__(self) -> None:
        from spine_mj.fe.implants import material

        if self.implant not in IMPLANTS:
            raise InputError(
                f"implant: expected one of {', '.join(IMPLANTS)}, got {self.implant!r}"
            )
        material(self.material)  # an unknown material names the table's
        if self.implant.endswith("+plate"):
            from spine_mj.fe.plate import design, layout

            layout(self.level, design(self.level))  # a plate that does not fit
        object.__setattr__(self, "removed_ligaments", tuple(self.removed_ligaments))


@dataclasses.dataclass(frozen=True)
class ModelRecipe:
    """A spine model: region, the part of it, the force elements and the FE discs.

    Attributes:
        region: ``cervical`` or ``lumbar``.
        level: None for the whole region; a level name (``C5-C6``) for its functional spinal
            unit (the superior vertebra free on the fixed inferior one).
        preload_N: axial compressive preload the lumbar bushings are stiffened for
            (Gardner-Morse & Stokes 2004 factors) [N].
        ligaments: bind the ligaments.
        contacts: bind the facet, spinous-process and upper-cervical contacts.
        fe_discs: levels whose bushing is replaced by a co-simulated FE disc.
        fe: how the FE discs are built and coupled.
        disc_law: the bushings' rotational law: ``exponential`` (the disc law with a neutral zone,
            ``<region>_disc_law.csv``, where data support one) or ``linear`` (the paper's K).
        fusion: a fused level and its implant (None: the normal spine).
        follower: add the follower-load cable (:mod:`spine_mj.follower`); its tension is the
            load's ``follower_N``.
        parameters: calibrated values that replace the packaged ones for this model
            (``spine_mj/data/model_calibration.toml``), as sorted (name, value) pairs; a mapping
            is accepted.
    """

    region: str
    level: str | None = None
    preload_N: float = 0.0
    ligaments: bool = True
    contacts: bool = True
    fe_discs: tuple[str, ...] = ()
    fe: FeOptions = FeOptions()
    disc_law: str = "exponential"
    fusion: FusionOptions | None = None
    follower: bool = False
    parameters: tuple[tuple[str, float], ...] | Mapping[str, float] = ()

    def __post_init__(self) -> None:
        if self.region not in REGIONS:
            raise InputError(f"region: expected one of {', '.join(REGIONS)}, got {self.region!r}")
        if not (math.isfinite(self.preload_N) and self.preload_N >= 0):
            raise InputError(f"preload_N: expected a finite number >= 0, got {self.preload_N!r}")
        object.__setattr__(self, "fe_discs", tuple(self.fe_discs))
        if self.disc_law not in DISC_LAWS:
            raise InputError(
                f"disc_law: expected one of {', '.join(DISC_LAWS)}, got {self.disc_law!r}"
            )
        pairs = dict(self.parameters)
        parameter_values(self.region, pairs)  # unknown names and values outside bounds
        object.__setattr__(self, "parameters", tuple(sorted(pairs.items())))

    @classmethod
    def fsu(cls, level: str, **options) -> ModelRecipe:
        """The functional spinal unit of ``level`` (region from its name)."""
        return cls("cervical" if level.startswith("C") else "lumbar", level=level, **options)
