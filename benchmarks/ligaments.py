"""Cost of the ligaments: passive-callback time per call and RK4 steps per second, per region.

Run ``python benchmarks/ligaments.py [--steps N] [--repeats R]``. For each region it compares the
bushing-only model (``spine_mj.model.load``) with bushings + ligaments (the builder's spec plus
``add_ligaments``). The callback is timed by calling the passive function directly at a perturbed
state; steps/s by stepping from that state with the callback installed (RK4 calls it 4x a step).
Numbers are the best of the repeats (the least disturbed one: this machine is shared and noisy).
"""

import argparse
import time

import mujoco
import numpy as np

from spine_mj.model import SpineModel, load


def perturbed_state(model: mujoco.MjModel, seed: int = 0) -> mujoco.MjData:
    rng = np.random.default_rng(seed)
    slide = model.jnt_type[model.dof_jntid] == mujoco.mjtJoint.mjJNT_SLIDE
    scale = np.where(slide, 1e-4, 0.01)
    data = mujoco.MjData(model)
    mujoco.mj_integratePos(model, data.qpos, rng.uniform(-1, 1, model.nv) * scale, 1.0)
    data.qvel[:] = rng.uniform(-1, 1, model.nv) * scale
    mujoco.mj_forward(model, data)
    return data


def per_call_us(fn, model, data, calls: int, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn(model, data)
        times.append((time.perf_counter() - start) / calls)
    return float(np.min(times)) * 1e6


def steps_per_s(spine: SpineModel, steps: int, repeats: int) -> float:
    rates = []
    with spine.active():
        for _ in range(repeats):
            data = perturbed_state(spine.model)
            start = time.perf_counter()
            for _ in range(steps):
                mujoco.mj_step(spine.model, data)
            rates.append(steps / (time.perf_counter() - start))
            if not np.all(np.isfinite(data.qpos)):
                raise RuntimeError(f"{spine.region}: unstable while benchmarking")
    return float(np.max(rates))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000, help="steps per repeat")
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    calls = 2000
    header = (
        f"{'region':9s} {'elements':22s} {'ntendon':>7s} {'callback us':>11s} "
        f"{'bushings us':>11s} {'ligaments us':>12s} {'steps/s':>8s}"
    )
    print(header)
    print("-" * len(header))
    for region in ("cervical", "lumbar"):
        for label, ligaments in (("bushings", False), ("bushings + ligaments", True)):
            spine = load(region, ligaments=ligaments)
            data = perturbed_state(spine.model)
            total = per_call_us(spine.passive, spine.model, data, calls, args.repeats)
            parts = {
                k: per_call_us(e.apply, spine.model, data, calls, args.repeats)
                for k, e in spine.elements.items()
            }
            rate = steps_per_s(spine, args.steps, args.repeats)
            lig = f"{parts['ligaments']:12.1f}" if "ligaments" in parts else f"{'-':>12s}"
            print(
                f"{region:9s} {label:22s} {spine.model.ntendon:7d} {total:11.1f} "
                f"{parts['bushings']:11.1f} {lig} {rate:8.0f}"
            )


if __name__ == "__main__":
    main()
