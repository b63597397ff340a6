"""The ``spine-mj disc`` subcommand: one FE disc solve, printed as text or JSON."""

import argparse
import json
import time

import numpy as np

from spine_mj.errors import InputError
from spine_mj.fe import export, levels, linsolve, overrides, stress
from spine_mj.units import DEG, KPA, MM, MPA

MODES = {
    # name: (component of q / wrench, sign); x anterior, y left, z up
    "compression": (2, -1.0),
    "anterior-shear": (0, 1.0),
    "posterior-shear": (0, -1.0),
    "lateral-shear": (1, 1.0),
    "flexion": (4, 1.0),
    "extension": (4, -1.0),
    "lateral-bending": (3, 1.0),
    "axial-rotation": (5, 1.0),
}
"""Load modes. lateral-bending: about +x (the upper body tilts to the right, -y);
axial-rotation: about +z (counter-clockwise seen from above)."""


def register(subparsers) -> argparse.ArgumentParser:
    """Add the ``disc`` subcommand to an argparse subparsers object."""
    p = subparsers.add_parser(
        "disc",
        help="solve one FE intervertebral disc (no MuJoCo)",
        description="Modes: " + ", ".join(MODES) + ". Output frame: x anterior, y left, z up; "
        "force and moment are what the disc exerts on the upper body (moment about its centre).",
    )
    p.add_argument("--level", default="L4-L5", help="C5-C6, C6-C7, L3-L4 or L4-L5")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--rotate", metavar="MODE=DEG", help="prescribed rotation, e.g. flexion=6.5")
    g.add_argument("--translate", metavar="MODE=MM", help="prescribed translation [mm]")
    g.add_argument("--load", metavar="MODE=VALUE", help="applied load [N or N m]")
    p.add_argument("--preload", type=float, default=0.0, help="compressive preload [N]")
    p.add_argument("--prepressure", type=float, default=0.0, help="nucleus pre-pressure [kPa]")
    p.add_argument("--refinement", type=int, default=1, help="in-plane mesh refinement 1, 2, ...")
    p.add_argument("--layers", type=int, default=8, help="element layers in height")
    p.add_argument("--endplate", action="store_true", help="add the 0.5 mm endplate layers")
    linsolve.add_backend_argument(p)
    overrides.add_set_argument(p)
    p.add_argument("--vtu", metavar="PATH", help="write the solution as a .vtu file")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run, func=run)
    return p


def _mode(text: str, option: str, rotational: bool | None) -> tuple[int, float, float]:
    name, sep, value = (text or "").partition("=")
    if not sep or name not in MODES:
        raise InputError(f"--{option} {text!r}: expected MODE=VALUE with MODE in {list(MODES)}")
    index, sign = MODES[name]
    if rotational is not None and (index >= 3) != rotational:
        kind = "rotational" if rotational else "translational"
        raise InputError(f"--{option} {name}: expected a {kind} mode")
    return index, sign, overrides.finite_number(value, f"--{option} {text!r}")


def _solve(args, d):
    if args.load is not None:
        i, sign, v = _mode(args.load, "load", None)
        w = np.zeros(6)
        w[i] = sign * v
        w[2] -= args.preload
        return d.solve_load(w)
    if args.preload:
        d.commit(d.solve_load(np.array([0, 0, -args.preload, 0, 0, 0])))
    option = "rotate" if args.rotate is not None else "translate"
    i, sign, v = _mode(getattr(args, option), option, option == "rotate")
    q = d.state.q.copy()
    q[i] += sign * v * (DEG if i >= 3 else MM)
    return d.solve_motion(q)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand; prints the result, returns the exit code."""
    if args.preload < 0:
        raise InputError(f"--preload {args.preload}: expected a compressive force >= 0 N")
    if args.refinement < 1 or args.layers < 1:
        raise InputError("--refinement and --layers: expected integers >= 1")
    table, changed = overrides.tables_for_run(
        args.set, [args.level], viscous=False, endplate=args.endplate
    )
    t0 = time.perf_counter()
    d = levels.build(
        args.level,
        refinement=args.refinement,
        n_layers=args.layers,
        endplate=args.endplate,
        prepressure=args.prepressure * KPA,
        viscous=False,
        backend=args.backend,
        table=table,
    )
    sol = _solve(args, d)
    st = stress.element_stress(sol.fields, d.params)
    out = {
        "level": args.level,
        "force_N": sol.wrench[:3].tolist(),
        "moment_Nm": sol.wrench[3:].tolist(),
        "translation_mm": (sol.q[:3] / MM).tolist(),
        "rotation_deg": (sol.q[3:] / DEG).tolist(),
        "peak_von_mises_MPa": float(st.von_mises.max() / MPA),
        "nucleus_pressure_MPa": stress.nucleus_pressure(st, d.mesh, d.geometry.volume) / MPA,
        "newton_iterations": sol.newton_iterations,
        "wall_time_s": time.perf_counter() - t0,
        "materials_set": changed,
    }
    if args.vtu:
        export.write_vtu(args.vtu, d, sol)
    if args.json:
        print(json.dumps(out))
    else:
        for key, value in out.items():
            print(f"{key:22s} {value}")
    return 0
