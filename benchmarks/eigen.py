"""Fastest modes of the linearised spine models: why the RK4 step is what it is.

Run: python benchmarks/eigen.py [--region cervical]
Linearises the bushing model about the neutral posture (finite differences through
mjd_transitionFD with the passive forces active, a tiny explicit Euler step) and prints the
eigenvalues of largest magnitude and the largest stable RK4 step 2.78 / |lambda| (real axis).
"""

import argparse

import mujoco
import numpy as np

from spine_mj.model import load

RK4_REAL_AXIS_LIMIT = 2.785


def continuous_eigenvalues(region):
    spine = load(region)
    m = spine.model
    m.opt.gravity[:] = 0
    m.opt.integrator = mujoco.mjtIntegrator.mjINT_EULER
    m.opt.timestep = 1e-7
    d = mujoco.MjData(m)
    a = np.zeros((2 * m.nv, 2 * m.nv))
    with spine.active():
        mujoco.mj_forward(m, d)
        mujoco.mjd_transitionFD(m, d, 1e-8, 1, a, None, None, None)
    return np.linalg.eigvals((a - np.eye(2 * m.nv)) / m.opt.timestep)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--region", choices=("cervical", "lumbar"), default=None)
    parser.add_argument("--top", type=int, default=5)
    args = parser.parse_args()
    for region in [args.region] if args.region else ["cervical", "lumbar"]:
        ev = continuous_eigenvalues(region)
        ev = ev[np.argsort(-np.abs(ev))][: args.top]
        step = load(region).model.opt.timestep
        print(
            f"{region}: model step {step:g} s, largest stable RK4 step "
            f"{RK4_REAL_AXIS_LIMIT / np.abs(ev[0]):.2e} s"
        )
        for e in ev:
            print(f"  lambda = {e.real:12.1f} {e.imag:+12.1f}j  |lambda dt| = {abs(e) * step:.2f}")


if __name__ == "__main__":
    main()
