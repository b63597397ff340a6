"""Range of motion against the calibration targets of the seed paper (Tables 3 and 4).

Run: python benchmarks/validation.py [--json]
Table 3: lower-cervical rotations at -1.0 / +1.0 N m (Camacho et al. 1997) and the paper's model.
Table 4: lumbar L2-S1 rotation at 4 and 8 N m (Eberlein et al. 2004, moment at the top of L2, S1
fixed) and the paper's model. Our lumbar model loads L1; the L1-L2 level is excluded from the sum.
"""

import argparse
import json

from spine_mj.model import load
from spine_mj.protocols.rom import range_of_motion

TABLE3 = {  # level: (extension model, extension Camacho, flexion model, flexion Camacho) [deg]
    "C2-C3": (-6.53, -5.53, 4.55, 5.03),
    "C3-C4": (-6.78, -4.38, 4.45, 5.13),
    "C4-C5": (-5.77, -3.61, 4.49, 5.82),
    "C5-C6": (-5.94, -4.58, 4.81, 5.09),
    "C6-C7": (-4.02, -3.55, 4.77, 3.73),
}
TABLE4 = {  # mode: {moment: (paper model, Eberlein)} [deg]
    "extension": {4.0: (-11.6, -9.6), 8.0: (-15.0, -13.9)},
    "flexion": {4.0: (22.9, 15.0), 8.0: (26.2, 18.7)},
    "lateral-bending": {4.0: (3.6, 16.1), 8.0: (8.5, 21.1)},
    "axial-rotation": {4.0: (-6.8, -4.7), 8.0: (-10.7, -7.5)},
}


def cervical_rows():
    spine = load("cervical")
    ext = range_of_motion(spine, "extension", 1.0).levels_deg
    flex = range_of_motion(spine, "flexion", 1.0).levels_deg
    return [
        {
            "level": lv,
            "ext_ours": ext[lv],
            "ext_paper": p[0],
            "ext_camacho": p[1],
            "flex_ours": flex[lv],
            "flex_paper": p[2],
            "flex_camacho": p[3],
        }
        for lv, p in TABLE3.items()
    ]


def lumbar_rows():
    spine = load("lumbar")
    rows = []
    for mode, by_moment in TABLE4.items():
        for moment, (paper, eberlein) in by_moment.items():
            levels = range_of_motion(spine, mode, moment).levels_deg
            total = sum(v for lv, v in levels.items() if lv != "L1-L2")
            if mode == "axial-rotation":  # the paper reports torsion with a negative sign
                total = -abs(total)
            rows.append(
                {
                    "mode": mode,
                    "moment_Nm": moment,
                    "ours": total,
                    "paper": paper,
                    "eberlein": eberlein,
                }
            )
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    cerv, lumb = cervical_rows(), lumbar_rows()
    if args.json:
        print(json.dumps({"table3": cerv, "table4": lumb}, indent=2))
        return
    print(
        "Table 3, lower cervical [deg]   -1.0 N m: ours  paper  Camacho"
        " |  +1.0 N m: ours  paper  Camacho"
    )
    for r in cerv:
        print(
            f"  {r['level']:<8}{r['ext_ours']:>28.2f}{r['ext_paper']:>7.2f}{r['ext_camacho']:>9.2f}"
            f"{r['flex_ours']:>17.2f}{r['flex_paper']:>7.2f}{r['flex_camacho']:>9.2f}"
        )
    print("Table 4, lumbar L2-S1 [deg]     ours   paper  Eberlein")
    for r in lumb:
        print(
            f"  {r['mode']:<16}{r['moment_Nm']:>4.0f} N m{r['ours']:>8.1f}{r['paper']:>8.1f}"
            f"{r['eberlein']:>9.1f}"
        )


if __name__ == "__main__":
    main()
