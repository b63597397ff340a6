"""Sparse factorisation of the free-free stiffness block.

The default is SuperLU with the minimum-degree ordering of A^T + A in symmetric mode (no
pivoting off the diagonal), the fastest reliable scipy option measured for these meshes.
CHOLMOD (scikit-sparse) and PARDISO (pypardiso) are used only when asked for and importable.
"""

from collections.abc import Callable

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from spine_mj.errors import InputError, NumericalError

Solve = Callable[[np.ndarray], np.ndarray]


def _superlu(k: sp.csr_matrix) -> Solve:
    lu = spla.splu(
        k.tocsc(),
        permc_spec="MMD_AT_PLUS_A",
        diag_pivot_thresh=0.0,
        options={"SymmetricMode": True},
    )
    return lu.solve


def _superlu_colamd(k: sp.csr_matrix) -> Solve:
    return spla.splu(k.tocsc(), permc_spec="COLAMD").solve


def _cholmod(k: sp.csr_matrix) -> Solve:
    from sksparse.cholmod import cholesky

    factor = cholesky(k.tocsc())
    return factor


def _pardiso(k: sp.csr_matrix) -> Solve:
    import pypardiso

    solver = pypardiso.PyPardisoSolver(mtype=11)
    a = k.tocsr()
    solver.factorize(a)
    return lambda b: solver.solve(a, b)


BACKENDS = {
    "superlu": _superlu,
    "superlu-colamd": _superlu_colamd,
    "cholmod": _cholmod,
    "pardiso": _pardiso,
}


def available() -> list[str]:
    """Backends usable in this environment."""
    names = ["superlu", "superlu-colamd"]
    for name, module in (("cholmod", "sksparse.cholmod"), ("pardiso", "pypardiso")):
        try:
            __import__(module)
        except ImportError:
            continue
        names.append(name)
    return names


def factorize(k: sp.csr_matrix, backend: str = "superlu") -> Solve:
    """Factorise K and return a solve function b -> K^-1 b (b of shape (n,) or (n, m)).

    Raises:
        InputError: unknown or unavailable backend.
        NumericalError: the matrix is singular.
    """
    if backend not in BACKENDS:
        raise InputError(f"linear solver backend = {backend!r}: expected one of {list(BACKENDS)}")
    try:
        return BACKENDS[backend](k)
    except ImportError as exc:
        raise InputError(f"linear solver backend {backend!r} is not installed") from exc
    except RuntimeError as exc:  # SuperLU: "Factor is exactly singular"
        raise NumericalError(f"stiffness factorisation failed ({backend}): {exc}") from exc
