"""``spine-mj disc-tables``: the FE discs against the seed's Tables 1 and 2 and the literature.

Table 1: the L4-L5 disc under prescribed flexion (moments and stiffness against the seed's model,
Shirazi-Adl / Schmidt and Little). Table 2: the C5-C6 disc under Moroney's loads, by default in
parallel with the ALL and PLL as in Moroney's specimens (``--no-ligaments``: the disc alone, as
the seed's model; ``--endplate``: with the 0.5 mm endplate layers, against the seed's model with
endplate). compression: the L4-L5 disc under 500 N with the lumbar nucleus pre-pressure.
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from spine_mj.errors import InputError
from spine_mj.fe import calibration, levels, linsolve, overrides, validation
from spine_mj.protocols.specimen import longitudinal_ligaments

TABLES = ("1", "2", "compression")


def table2_rows(
    ligaments: bool = True,
    level: str = "C5-C6",
    backend: str = "superlu",
    endplate: bool = False,
    table: dict | None = None,
) -> list[dict]:
    """Table 2 rows (:func:`spine_mj.fe.validation.table2`) of the disc of ``level``.

    ``table``: material tables in the layout of fe_materials.toml (default: that file).
    """
    d = levels.build(level, viscous=False, backend=backend, endplate=endplate, table=table)
    spring = longitudinal_ligaments(level, d.mesh.height) if ligaments else None
    return validation.table2(d, spring=spring)


def mean_abs_log(model, reference) -> float:
    """Mean |ln(model / reference)| of paired magnitudes (0: a perfect match)."""
    model, reference = np.abs(np.asarray(model, float)), np.abs(np.asarray(reference, float))
    return calibration.score(np.log(model / reference))


def register(subparsers) -> argparse.ArgumentParser:
    """Add the ``disc-tables`` subcommand to an argparse subparsers object."""
    p = subparsers.add_parser(
        "disc-tables",
        help="FE discs against the seed's Table 1, Table 2 or the lumbar compression",
        description=__doc__.splitlines()[0],
    )
    p.add_argument("--table", default="2", help="1, 2 or compression")
    p.add_argument(
        "--no-ligaments",
        action="store_true",
        help="table 2: the disc alone, without the ALL and PLL of Moroney's specimens",
    )
    p.add_argument(
        "--endplate", action="store_true", help="table 2: with the 0.5 mm endplate layers"
    )
    linsolve.add_backend_argument(p)
    overrides.add_set_argument(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run, func=run)
    return p


def run(args: argparse.Namespace) -> int:
    """Compute one table and print it."""
    if args.table not in TABLES:
        raise InputError(f"--table {args.table!r}: expected one of {', '.join(TABLES)}")
    if args.no_ligaments and args.table != "2":
        raise InputError(f"--no-ligaments: applies to --table 2, not {args.table}")
    if args.endplate and args.table != "2":
        raise InputError(f"--endplate: applies to --table 2, not {args.table}")
    table, changed = overrides.tables_for_run(
        args.set,
        ["C5-C6" if args.table == "2" else "L4-L5"],
        viscous=False,
        endplate=args.endplate,
        prepressure=args.table == "compression",
    )
    if args.table == "1":
        d = levels.build("L4-L5", viscous=False, backend=args.backend, table=table)
        out = {"table": "1", "rows": validation.table1(d)}
    elif args.table == "compression":
        d = levels.build(
            "L4-L5",
            viscous=False,
            prepressure=levels.lumbar_prepressure(table),
            backend=args.backend,
            table=table,
        )
        out = {"table": "compression", "rows": [validation.compression(d)]}
    else:
        rows = table2_rows(
            ligaments=not args.no_ligaments,
            backend=args.backend,
            endplate=args.endplate,
            table=table,
        )
        seed = "seed_with_endplate" if args.endplate else "seed_without_endplate"
        out = {
            "table": "2",
            "ligaments": not args.no_ligaments,
            "endplate": args.endplate,
            "rows": rows,
            "score": mean_abs_log([r["model"] for r in rows], [r["moroney"] for r in rows]),
            "score_seed": mean_abs_log([r[seed] for r in rows], [r["moroney"] for r in rows]),
        }
    out["materials_set"] = changed
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    if changed:
        print(overrides.describe(changed))
    rows = out["rows"]
    keys = list(rows[0])
    print(" ".join(f"{k:>16}" for k in keys))
    for r in rows:
        print(" ".join(f"{v:16.4g}" if isinstance(v, float) else f"{v!s:>16}" for v in r.values()))
    if "score" in out:
        print(
            f"mean |ln(model / Moroney)|: {out['score']:.3f} "
            f"(the seed's model {'with' if out['endplate'] else 'without'} endplate: "
            f"{out['score_seed']:.3f})"
        )
    return 0
