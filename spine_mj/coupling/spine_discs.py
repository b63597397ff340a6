"""FE discs in the spine: replace the bushings of chosen levels by co-simulated FE discs."""

from __future__ import annotations

import mujoco
import numpy as np

from spine_mj.coupling.fe_discs import FeDiscs
from spine_mj.coupling.pairs import SitePairs
from spine_mj.coupling.schemes import SCHEMES
from spine_mj.errors import InputError
from spine_mj.fe import levels as fe_levels
from spine_mj.fe import stress as fe_stress
from spine_mj.fe.disc import Tolerances

COUPLED_TOLERANCES = Tolerances(force_rtol=1e-5, disp_rtol=1e-5)
"""Newton tolerances of co-simulated discs: residual 1e-5 of the reaction, last displacement
update 1e-5 of the disc height. Ten and a hundred times looser than the validation defaults,
still far below the 1.5e-3 prediction error the tangent scheme accepts; one Newton iteration
fewer in most coupled solves."""


def disc_stress(disc, sol) -> dict[str, float]:
    """Peak von Mises stress and nucleus pressure [Pa] of an FE disc solution."""
    st = disc.element_stress(sol)
    return {
        "von_mises_peak_Pa": float(st.von_mises.max()),
        "nucleus_pressure_Pa": fe_stress.nucleus_pressure(st, disc.mesh, disc.geometry.volume),
    }


def bind_fe_discs(
    model: mujoco.MjModel,
    levels: tuple[str, ...],
    *,
    coupling: str = "tangent",
    refinement: int = 1,
    viscous: bool = True,
    check_every_s: float | None = None,
    backend: str = "superlu",
    table: dict | None = None,
) -> FeDiscs:
    """FE discs (``spine_mj.fe.levels.build``) glued between the reference sites of ``levels``.

    The FE disc keeps its validated geometry (``fe_disc_levels.csv``); where its height differs
    from the distance of the MJCF reference sites, its slave point P1 is placed along the disc
    axis from the master site (``slave_offset``), so the wrench acts where the FE says.
    ``backend`` is the discs' sparse factorisation (:mod:`spine_mj.fe.linsolve`); ``table``
    their material tables in the layout of fe_materials.toml (default: that file).
    """
    known = fe_levels.levels()
    unknown = [lv for lv in levels if lv not in known]
    if unknown:
        raise InputError(
            f"fe-disc: no FE disc for level(s) {', '.join(unknown)}; expected {', '.join(known)}"
        )
    if coupling not in SCHEMES:
        raise InputError(f"coupling: expected one of {', '.join(SCHEMES)}, got {coupling!r}")
    discs = [
        fe_levels.build(
            lv,
            refinement=refinement,
            viscous=viscous,
            tol=COUPLED_TOLERANCES,
            backend=backend,
            table=table,
        )
        for lv in levels
    ]
    pairs = SitePairs.bind(model, levels)
    p1 = np.array([[0.0, 0.0, d.mesh.height] for d in discs])
    offset = p1 - pairs.neutral_offset
    options = (
        {}
        if check_every_s is None or coupling == "every-stage"
        else {"check_every_s": check_every_s}
    )
    schemes = [SCHEMES[coupling](d, **options) for d in discs]
    return FeDiscs(model, levels, schemes, stress=disc_stress, slave_offset=offset)
