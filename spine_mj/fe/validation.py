"""Validation cases of the seed paper: Table 1, Table 2 and the lumbar compression.

Table 1 is the L4-L5 prescribed flexion, Table 2 the C5-C6 disc under Moroney's loads. Reference
numbers come from the data tables (spine_mj/data/fe_validation_*).

Quasi-static (dt = None). Moroney's load cases other than compression are applied on top of the
49 N preload and reported relative to the preloaded state; compression is from the unloaded disc.
"""

import csv
from importlib import resources

import numpy as np

from spine_mj.fe import disc
from spine_mj.fe.command import MODES
from spine_mj.units import DEG, MM

PRELOAD_N = 49.0
"""Compressive preload of the Moroney cases (head weight, seed paper section 2.4) [N]."""


def _rows(name: str) -> list[dict]:
    with resources.files("spine_mj.data").joinpath(name).open() as fh:
        return list(csv.DictReader(fh))


def table1_stiffness_reference() -> list[dict]:
    """The flexion-stiffness row(s) of Table 1 (fe_validation_table1_stiffness.csv)."""
    return _rows("fe_validation_table1_stiffness.csv")


def table2_reference() -> list[dict]:
    """Moroney's load cases and the seed's results (rows of fe_validation_table2.csv)."""
    return _rows("fe_validation_table2.csv")


def table1(d: disc.Disc, max_angle_deg: float = np.inf) -> list[dict]:
    """Prescribed flexion of an L4-L5 disc: moment [N m] and secant stiffness [N m/deg].

    The rotations are applied in increasing order, each solve starting from the previous one
    (the disc state is committed); rotation about the slave point, translation held at zero.
    Rows above ``max_angle_deg`` are left out (they come last, so the others are unchanged).
    """
    rows = [dict(r, kind="moment") for r in _rows("fe_validation_table1.csv")]
    rows += [dict(r, kind="stiffness") for r in table1_stiffness_reference()]
    rows.sort(key=lambda r: float(r["prescribed_flexion_deg"]))
    rows = [r for r in rows if float(r["prescribed_flexion_deg"]) <= max_angle_deg]
    out = []
    for r in rows:
        angle = float(r["prescribed_flexion_deg"])
        sol = d.solve_motion(np.array([0, 0, 0, 0, angle * DEG, 0]), tangent=False)
        d.commit(sol)
        moment = -sol.wrench[4]  # the moment that holds the slave rotated (= applied moment)
        if r["kind"] == "moment":
            ref = ("seed_model_Nm", "shirazi_adl_Nm", "little_Nm")
            out.append(
                dict(
                    angle_deg=angle,
                    quantity="moment_Nm",
                    model=moment,
                    **{k: float(r[k]) for k in ref},
                )
            )
        else:
            ref = ("seed_model_Nm_per_deg", "schmidt_Nm_per_deg", "little_Nm_per_deg")
            out.append(
                dict(
                    angle_deg=angle,
                    quantity="stiffness_Nm_per_deg",
                    model=moment / angle,
                    **{k: float(r[k]) for k in ref},
                )
            )
    return out


def table2(
    d: disc.Disc, preload: float = PRELOAD_N, spring: disc.Spring | None = None
) -> list[dict]:
    """Moroney load cases on a cervical disc: motion along the load [mm or deg].

    Args:
        d: the disc (its state is reset to the initial one after every case).
        preload: compressive preload of every case but compression [N].
        spring: structures in parallel with the disc (see :meth:`Disc.solve_load`), e.g. the
            longitudinal ligaments of Moroney's specimens. With a spring the compression is
            measured from the unloaded equilibrium (spring pretension against the disc).
    """
    base = d.solve_load(np.array([0, 0, -preload, 0, 0, 0]), spring=spring)
    rest = np.zeros(6) if spring is None else d.solve_load(np.zeros(6), spring=spring).q
    out = []
    for r in table2_reference():
        index, sign = MODES[r["mode"]]
        w = np.zeros(6)
        w[index] = sign * float(r["load_N_or_Nm"])
        if r["mode"] == "compression":
            sol, ref_q = d.solve_load(w, spring=spring), rest
        else:
            d.commit(base)
            w[2] -= preload
            sol, ref_q = d.solve_load(w, spring=spring), base.q
        d.state = d.initial_state()
        unit = DEG if index >= 3 else MM
        out.append(
            dict(
                mode=r["mode"],
                load=float(r["load_N_or_Nm"]),
                model=sign * (sol.q[index] - ref_q[index]) / unit,
                moroney=float(r["moroney_mm_or_deg"]),
                seed_with_endplate=float(r["seed_with_endplate_mm_or_deg"]),
                seed_without_endplate=float(r["seed_without_endplate_mm_or_deg"]),
                newton_iterations=sol.newton_iterations,
            )
        )
    return out


def compression(d: disc.Disc, load: float = 500.0) -> dict:
    """Axial compression [N] of a (lumbar) disc: displacement, secant and tangent stiffness."""
    sol = d.solve_load(np.array([0, 0, -load, 0, 0, 0]))
    return {
        "load_N": load,
        "displacement_mm": -sol.q[2] / MM,
        "secant_stiffness_N_per_mm": load / (-sol.q[2] / MM),
        "tangent_stiffness_N_per_mm": -sol.tangent[2, 2] * MM,
        "newton_iterations": sol.newton_iterations,
    }
