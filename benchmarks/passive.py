"""Steps per second of the bare spine models and with bushing discs (RK4, 4 callbacks per step).

Run: python benchmarks/passive.py [--steps 2000] [--repeats 5]
Prints one table row per region and variant: median wall time per step and per passive callback.
"""

import argparse
import statistics
import time

import mujoco

from spine_mj.model import load


def time_steps(model, data, steps):
    start = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return (time.perf_counter() - start) / steps


def time_callback(fn, model, data, calls):
    mujoco.mj_forward(model, data)
    start = time.perf_counter()
    for _ in range(calls):
        fn(model, data)
    return (time.perf_counter() - start) / calls


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    print(f"{'region':<10}{'variant':<10}{'us/step':>10}{'steps/s':>10}{'us/callback':>13}")
    for region in ("cervical", "lumbar"):
        spine = load(region)
        m = spine.model
        bare = [time_steps(m, mujoco.MjData(m), args.steps) for _ in range(args.repeats)]
        with spine.active():
            full = [time_steps(m, mujoco.MjData(m), args.steps) for _ in range(args.repeats)]
        cb = [
            time_callback(spine.passive, m, mujoco.MjData(m), args.steps)
            for _ in range(args.repeats)
        ]
        for name, samples, per_cb in (("bare", bare, None), ("bushings", full, cb)):
            t = statistics.median(samples)
            extra = f"{statistics.median(per_cb) * 1e6:>13.1f}" if per_cb else f"{'-':>13}"
            print(f"{region:<10}{name:<10}{t * 1e6:>10.1f}{1 / t:>10.0f}{extra}")


if __name__ == "__main__":
    main()
