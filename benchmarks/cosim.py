"""FE-call reduction of the co-simulation: tangent scheme against the every-stage reference.

Run: python benchmarks/cosim.py [--json] [--quick] [--window S] [--tight] [--wall-only N]
       [--backend superlu|pardiso] [--target-error E] [--record-every S]
       [--fe-set SECTION.ENTRY=VALUE ...] [--threads N]
Cervical flexion, 1.5 N m on the head (ramp 0.1 s), FE discs at C5-C6 and C6-C7, records every
1 ms. The every-stage reference and the tangent scheme are compared over the reference window
(--window, default the whole 0.4 s; --quick: the first 2 ms, and a 20 ms run; every-stage solves
the FE 4-5 times per 50 us step, about 90 000 solves over 0.4 s); the tangent run and the bushing
run are timed over the whole duration. Prints the ratios of the issue (as JSON with --json).
--tight adds a whole-duration reference within reach: the tangent scheme with a 3x tighter
target error (0.05 %, the default is 0.15 %) and checks every 2 ms, against which the default
run is compared too. --wall-only N skips the references and times the tangent and the bushing
run alternately N times (medians and every wall; for a noisy machine). --backend is the FE
discs' sparse solver (pardiso needs the optional pardiso extra); --target-error sets the tangent
scheme's target prediction error (default 1.5e-3) in every tangent run. --record-every sets the
record interval of the two runs compared over the window (default 1 ms; the timed runs keep 1 ms):
the early transient of the thin cervical discs has a period of 4-5 ms, which 1 ms records resolve
only coarsely. Besides the difference of the peak stresses, the JSON gives the largest difference
at any record (max_record_stress_diff_percent, relative to the level's peak) and, besides the
flexion rotation of the issue, the largest difference of the antero-posterior and axial
translations of the FE levels (max_fe_translation_diff_percent, relative to the level's largest);
the rotation difference of every level (rotation_diff_percent_by_level) comes with the level's
largest flexion rotation in the window (max_rotation_deg_by_level). --fe-set changes a constant
of the FE discs (spine_mj/data/fe_materials.toml) in every run, e.g.
--fe-set fibres.inner_angle_deg=45. --threads is how many FE discs solve at once (default: one
per disc, at most one per core; the results do not depend on it, the wall does).
"""

import argparse
import json
import time

import numpy as np

import spine_mj as sm
from spine_mj.cli.common import add_set_argument, materials_for_run
from spine_mj.errors import InputError
from spine_mj.model import FeOptions, ModelRecipe, assemble

FE_LEVELS = ("C5-C6", "C6-C7")
BACKEND = "superlu"
TARGET_ERROR = None
FE_MATERIALS = None
THREADS = None


def run(coupling, duration, fe=True, tight=False, record_every_s=1e-3):
    """One cervical flexion run: result, wall time [s], FE solves and factorisations."""
    options = FeOptions(
        coupling=coupling,
        backend=BACKEND,
        materials=FE_MATERIALS,
        target_error=5e-4 if tight else TARGET_ERROR,
        check_every_s=2e-3 if tight else None,
        threads=THREADS,
    )
    spine = assemble(ModelRecipe("cervical", fe_discs=FE_LEVELS if fe else (), fe=options))
    spine.prepare()  # the compiled passive path is built once per process, not timed
    start = time.perf_counter()
    result = sm.simulate(
        spine,
        sm.PureMoment("flexion", 1.5, ramp_s=0.1),
        duration,
        record_every_s=min(record_every_s, duration / 4),
    )
    wall = time.perf_counter() - start
    stats = result.element_stats.get("fe_discs", {}).values()
    solves = sum(v["fe_solves"] for v in stats)
    factorizations = sum(v["fe_factorizations"] for v in stats)
    return result, wall, solves, factorizations


def level_diffs(a, b):
    """Largest difference of b from a of every level, relative to the level's largest |a| [%]."""
    scale = np.maximum(np.abs(a).max(axis=0), 1e-12)
    return np.abs(b - a).max(axis=0) / scale * 100


def percent_diff(a, b):
    """The largest of :func:`level_diffs` [%]."""
    return float(level_diffs(a, b).max())


def main():
    global BACKEND, TARGET_ERROR, FE_MATERIALS, THREADS
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--window", type=float, default=None, help="reference window [s]")
    parser.add_argument("--tight", action="store_true", help="also a tight whole-run reference")
    parser.add_argument("--wall-only", type=int, default=0, metavar="N", help="N timed pairs only")
    parser.add_argument("--backend", default=BACKEND, help="FE sparse solver")
    parser.add_argument("--target-error", type=float, default=None, help="tangent target error")
    parser.add_argument("--record-every", type=float, default=1e-3, help="window records [s]")
    parser.add_argument("--threads", type=int, default=None, help="FE discs solving at once")
    add_set_argument(parser, "--fe-set")
    args = parser.parse_args()
    BACKEND, TARGET_ERROR, THREADS = args.backend, args.target_error, args.threads
    try:
        FE_MATERIALS = materials_for_run(
            args.fe_set, FE_LEVELS, viscous=True, endplate=False, option="--fe-set"
        )
        changed = dict(FE_MATERIALS.changed)
    except InputError as err:
        parser.error(str(err))
    if args.wall_only > 0:
        out = walls(args.wall_only, 0.02 if args.quick else 0.4)
        report(dict(out, fe_materials_set=changed), args.json)
        return
    window, duration = (2e-3, 0.02) if args.quick else (0.4, 0.4)
    window = min(args.window, duration) if args.window else window
    ref, wall_ref, solves_ref, _ = run("every-stage", window, record_every_s=args.record_every)
    tan, _, solves_tan_window, _ = run("tangent", window, record_every_s=args.record_every)
    full, wall_tan, solves_tan, factorizations = run("tangent", duration)
    _, wall_bush, _, _ = run("tangent", duration, fe=False)
    history = lambda r: r.elements["fe_discs"]["von_mises_peak_Pa"]  # noqa: E731
    fe = [ref.levels.index(name) for name in FE_LEVELS]
    stress = lambda r: history(r).max(axis=0)  # noqa: E731
    rotation = level_diffs(ref.rotation_deg(1), tan.rotation_deg(1))
    out = {
        "backend": args.backend,
        "target_error": args.target_error,
        "fe_materials_set": changed,
        "reference_window_s": window,
        "record_every_s": args.record_every,
        "duration_s": duration,
        "quick": args.quick,
        "fe_solves_every_stage": solves_ref,
        "fe_solves_tangent_in_window": solves_tan_window,
        "fe_solves_tangent": solves_tan,
        "factorizations_tangent": factorizations,
        "solve_ratio_in_window": solves_ref / max(solves_tan_window, 1),
        "max_rotation_diff_percent": float(rotation.max()),
        "rotation_diff_percent_by_level": dict(zip(ref.levels, rotation.round(3).tolist())),
        "max_rotation_deg_by_level": dict(
            zip(ref.levels, np.abs(ref.rotation_deg(1)).max(axis=0).round(5).tolist())
        ),
        "max_fe_translation_diff_percent": max(
            percent_diff(ref.translation_m[:, fe, k], tan.translation_m[:, fe, k]) for k in (0, 2)
        ),
        "peak_stress_diff_percent": float(np.max(np.abs(stress(tan) / stress(ref) - 1)) * 100),
        "max_record_stress_diff_percent": percent_diff(history(ref), history(tan)),
        "wall_s_bushing": round(wall_bush, 2),
        "wall_s_tangent": round(wall_tan, 2),
        "wall_s_every_stage": round(wall_ref, 2),
        "wall_ratio_tangent_to_bushing": round(wall_tan / wall_bush, 1),
    }
    if args.tight:
        tight, wall_tight, solves_tight, _ = run("tangent", duration, tight=True)
        out |= {
            "fe_solves_tight": solves_tight,
            "wall_s_tight": round(wall_tight, 2),
            "max_rotation_diff_percent_vs_tight": percent_diff(
                tight.rotation_deg(1), full.rotation_deg(1)
            ),
            "peak_stress_diff_percent_vs_tight": float(
                np.max(np.abs(stress(full) / stress(tight) - 1)) * 100
            ),
        }
    report(out, args.json)


def walls(n, duration):
    """Tangent and bushing runs timed alternately n times: every wall and the medians [s]."""
    tangent, bushing = [], []
    for _ in range(n):
        _, wall, solves, factorizations = run("tangent", duration)
        tangent.append(round(wall, 2))
        bushing.append(round(run("tangent", duration, fe=False)[1], 2))
    med_t, med_b = float(np.median(tangent)), float(np.median(bushing))
    return {
        "backend": BACKEND,
        "threads": THREADS,
        "duration_s": duration,
        "fe_solves_tangent": solves,
        "factorizations_tangent": factorizations,
        "wall_s_tangent": tangent,
        "wall_s_bushing": bushing,
        "median_wall_s_tangent": med_t,
        "median_wall_s_bushing": med_b,
        "wall_ratio_tangent_to_bushing": round(med_t / med_b, 1),
    }


def report(out, as_json):
    """Print the results as JSON or one line per key."""
    if as_json:
        print(json.dumps(out, indent=2))
    else:
        for key, value in out.items():
            print(f"{key:<32}{value}")


if __name__ == "__main__":
    main()
