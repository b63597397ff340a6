"""``spine-mj calibrate``: fit the spine model's parameters to the seed's Tables 3-5."""

from __future__ import annotations

import argparse
import json

from spine_mj.errors import InputError


def register(sub) -> None:
    """Adds the subcommand."""
    p = sub.add_parser(
        "calibrate",
        help="fit the model parameters (model_calibration.toml) to the seed's Tables 3-5",
        description="Bounded least squares of the named parameters of a region, within their "
        "sourced bounds, against the seed's Tables 3-5 (static pure-moment equilibria).",
    )
    p.add_argument("--region", required=True, help="cervical or lumbar")
    p.add_argument(
        "--parameters", help="comma-separated names to fit (default: all of the region's)"
    )
    p.add_argument("--tables", default="table3,table4,table5", help="comma-separated tables to fit")
    p.add_argument(
        "--weight",
        action="append",
        default=[],
        metavar="TABLE=W",
        help="weight of a table's residuals, e.g. table5=3 (repeat; default 1 each)",
    )
    p.add_argument("--max-evaluations", type=int, default=200, help="model evaluations allowed")
    p.add_argument("--list", action="store_true", help="list the parameters and stop")
    p.add_argument(
        "--write", action="store_true", help="write the fitted values to model_parameters.csv"
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Fits, prints residuals and parameters against their ranges, optionally writes them."""
    from spine_mj.anatomy.parameters import load_parameters
    from spine_mj.calibration.fit import calibrate, parameters_table, values_path
    from spine_mj.results import write_atomic

    params = load_parameters(args.region)
    if args.list:
        for p in params.values():
            print(f"{p.name:<28}{p.value:<12g}[{p.lower:g}, {p.upper:g}]  {p.provenance}")
        return 0
    if args.max_evaluations < 1:
        raise InputError(f"--max-evaluations {args.max_evaluations}: expected an integer >= 1")
    names = args.parameters.split(",") if args.parameters else None
    tables = tuple(t for t in args.tables.split(",") if t)
    weights = _weights(args.weight)
    result = calibrate(
        args.region, names, tables=tables, max_evaluations=args.max_evaluations, weights=weights
    )
    out = result.summary()
    if args.write:
        fitted = ",".join(result.summary()["tables"])  # the tables with targets in the region
        command = f"spine-mj calibrate --region {args.region} --tables {fitted}" + "".join(
            f" --weight {table}={w:g}" for table, w in weights.items()
        )
        write_atomic(values_path(), parameters_table([result], command))
        out["written"] = str(values_path())
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    _print(out)
    return 0


def _weights(items: list[str]) -> dict[str, float]:
    """``TABLE=W`` options as a dict; InputError for one that is not of that form."""
    out = {}
    for item in items:
        table, sep, value = item.partition("=")
        try:
            out[table.strip()] = float(value)
        except ValueError:
            sep = ""
        if not sep or not table.strip():
            raise InputError(f"--weight {item!r}: expected TABLE=W, e.g. table5=3")
    return out


def _print(out: dict) -> None:
    print(f"{out['region']}: {out['evaluations']} evaluations; {out['message']}")
    for table, s in out["tables"].items():
        weight = f", weight {s['weight']:g}" if s["weight"] != 1.0 else ""
        print(
            f"  {table}: MAE {s['mae_deg']:.2f} deg (start {s['start_mae_deg']:.2f}, "
            f"seed's model {s['seed_mae_deg']:.2f}{weight})"
        )
    print(f"  {'target':<38}{'model':>8}{'start':>8}{'exp.':>8}{'seed':>8}")
    for key, t in out["targets"].items():
        print(
            f"  {key:<38}{t['model_deg']:>8.2f}{t['start_deg']:>8.2f}"
            f"{t['experiment_deg']:>8.2f}{t['seed_model_deg']:>8.2f}"
        )
    for name, p in out["parameters"].items():
        bound = f"  at the {p['at_bound']} bound" if p["at_bound"] else ""
        print(f"  {name:<28}{p['value']:<12.6g}[{p['lower']:g}, {p['upper']:g}]{bound}")
    if "written" in out:
        print(f"  written: {out['written']}")
