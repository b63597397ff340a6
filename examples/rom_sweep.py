"""Range of motion of the lumbar spine over moments, all four modes, printed as a table.

Run: python examples/rom_sweep.py
"""

import spine_mj as sm

spine = sm.load("lumbar")
print(f"{'mode':<16}{'M [N m]':>8}  " + "".join(f"{lv:>8}" for lv in spine.levels))
for mode in sm.MODES:
    for moment in (2.0, 4.0, 8.0):
        rom = sm.range_of_motion(spine, mode, moment)
        print(
            f"{mode:<16}{moment:>8.1f}  " + "".join(f"{v:>8.2f}" for v in rom.levels_deg.values())
        )
