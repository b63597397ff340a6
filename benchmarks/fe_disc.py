"""Benchmark of the FE disc solver: assembly, factorisation and Newton cost for three meshes.

Run: python benchmarks/fe_disc.py [--level L4-L5] [--refinements 1 2 3] [--repeats 3]

Prints, per mesh: DOFs, element kernel + CSR scatter (assembly) ms, factorisation ms per backend,
Newton iterations and wall time of one prescribed-motion solve (5 deg flexion from rest, and a
0.1 deg increment from the committed state), time per Newton iteration vs one assembly +
factorisation, the flexion moment and peak von Mises stress (mesh convergence), and
when scikit-fem is installed, its assembly time on the same mesh (linear elasticity with the
matrix's small-strain constants: a lower bound of scikit-fem's cost for the nonlinear material).
"""

import argparse
import time

import numpy as np

from spine_mj.fe import assemble, element, levels, linsolve
from spine_mj.units import DEG


def _best(fn, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return float(np.median(times)) * 1e3, out


def _skfem_ms(d, repeats):
    try:
        import skfem
        from skfem.models.elasticity import lame_parameters, linear_elasticity
    except ImportError:
        return None
    m = skfem.MeshHex(d.mesh.nodes.T.copy(), d.mesh.hexes[:, [0, 1, 3, 2, 4, 5, 7, 6]].T.copy())
    c = d.params
    mu = 2 * float(np.mean(c.c10 + c.c01))
    young = 9 * float(np.mean(c.kappa)) * mu / (3 * float(np.mean(c.kappa)) + mu)
    lam, mu = lame_parameters(young, young / (2 * mu) - 1)

    def run():
        # intorder 3 = the same 2x2x2 Gauss rule as ours (skfem's default uses 4x4x4)
        basis = skfem.Basis(m, skfem.ElementVector(skfem.ElementHex1()), intorder=3)
        assert basis.X.shape[1] == 8
        return linear_elasticity(lam, mu).assemble(basis)

    return _best(run, repeats)[0]


def bench(level: str, refinement: int, repeats: int, backends: list[str]) -> dict:
    d = levels.build(level, refinement=refinement, viscous=False)
    q = np.array([0, 0, 0, 0, 5.0 * DEG, 0])
    ue = np.zeros((len(d.mesh.hexes), 8, 3))

    def asm():
        res = element.evaluate(ue, d.geometry, d.params)
        return assemble.matrix(d.pattern, res.tangent)

    asm_ms, k = _best(asm, repeats)
    kff = k[d.free][:, d.free]
    factor = {b: _best(lambda b=b: linsolve.factorize(kff, b), repeats)[0] for b in backends}
    row = {"dofs": d.mesh.n_dof, "free": len(d.free), "assembly_ms": asm_ms, "factor_ms": factor}
    for b in backends:
        d.backend = b
        t = time.perf_counter()
        sol = d.solve_motion(q, tangent=False)
        wall = time.perf_counter() - t
        d.commit(sol)
        t = time.perf_counter()
        inc = d.solve_motion(q + np.array([0, 0, 0, 0, 0.1 * DEG, 0]), tangent=False)
        wall_inc = time.perf_counter() - t
        d.state = levels.build(level, refinement=refinement, viscous=False).state
        row[b] = {
            "iterations": sol.newton_iterations,
            "wall_s": wall,
            "increment_iterations": inc.newton_iterations,
            "increment_wall_s": wall_inc,
            "per_iteration_ms": 1e3 * wall / max(sol.newton_iterations, 1),
            "moment_Nm": -sol.wrench[4],
            "peak_von_mises_MPa": d.element_stress(sol).von_mises.max() / 1e6,
        }
    row["skfem_ms"] = _skfem_ms(d, repeats)
    return row


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--level", default="L4-L5")
    p.add_argument("--refinements", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args()
    backends = [b for b in linsolve.available() if b != "superlu-colamd"]
    print(f"level {args.level}; backends {backends}; median of {args.repeats} repeats")
    head = "| refinement | DOFs (free) | assembly ms | skfem ms (ratio) |"
    for b in backends:
        head += f" {b} factor ms | Newton it (0->5 deg / +0.1 deg) | solve s |"
        head += " ms per it (/ asm+factor) | M_y N m | peak VM MPa |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for r in args.refinements:
        row = bench(args.level, r, args.repeats, backends)
        sk = row["skfem_ms"]
        sk_txt = "n/a" if sk is None else f"{sk:.0f} ({sk / row['assembly_ms']:.1f}x)"
        line = f"| {r} | {row['dofs']} ({row['free']}) | {row['assembly_ms']:.1f} | {sk_txt} |"
        for b in backends:
            s = row[b]
            ratio = s["per_iteration_ms"] / (row["assembly_ms"] + row["factor_ms"][b])
            line += (
                f" {row['factor_ms'][b]:.0f} | {s['iterations']} / {s['increment_iterations']} |"
                f" {s['wall_s']:.2f} | {s['per_iteration_ms']:.0f} / ({ratio:.2f}x) |"
                f" {s['moment_Nm']:.3f} | {s['peak_von_mises_MPa']:.3f} |"
            )
        print(line, flush=True)


if __name__ == "__main__":
    main()
