"""The paper's load case: 1.5 N m of flexion on the head for 400 ms; writes a rerun recording.

Run: python examples/neck_flexion.py [out_folder]
"""

import sys
from pathlib import Path

import spine_mj as sm
from spine_mj.results import write_summary
from spine_mj.viz.recording import write_recording

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/neck-flexion")
out.mkdir(parents=True, exist_ok=True)
spine = sm.load("cervical")
run = sm.simulate(spine, sm.PureMoment("flexion", 1.5, ramp_s=0.1), duration_s=0.4, progress=True)
for level, deg in zip(run.levels, run.rotation_deg(1)[-1]):
    print(f"{level:<6} {deg:7.2f} deg")
write_summary(run, out / "summary.json")
write_recording(run, out / "run.rrd")
print(f"wrote {out}/summary.json and {out}/run.rrd")
