"""Global assembly into a fixed CSR pattern (computed once) with np.bincount."""

import dataclasses

import numpy as np
import scipy.sparse as sp


@dataclasses.dataclass(frozen=True)
class Pattern:
    """CSR pattern of the global stiffness and the scatter map of every element entry.

    Attributes:
        indptr: CSR row pointers, shape (n_dof + 1,).
        indices: CSR column indices, shape (nnz,).
        scatter: position in the CSR data of each element matrix entry, shape (e * 576,).
        edof: global DOFs of every element (3 node + i), shape (e, 24).
    """

    indptr: np.ndarray
    indices: np.ndarray
    scatter: np.ndarray
    edof: np.ndarray

    @property
    def n_dof(self) -> int:
        """Number of rows."""
        return len(self.indptr) - 1


def pattern(hexes: np.ndarray, n_nodes: int) -> Pattern:
    """Precompute the CSR pattern of a hex8 mesh with 3 DOFs per node."""
    edof = (3 * hexes[:, :, None] + np.arange(3)).reshape(len(hexes), 24)
    n = 3 * n_nodes
    rows = np.repeat(edof, 24, axis=1).ravel()
    cols = np.tile(edof, (1, 24)).ravel()
    keys, scatter = np.unique(rows.astype(np.int64) * n + cols, return_inverse=True)
    r, c = np.divmod(keys, n)
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.add.at(indptr, r + 1, 1)
    return Pattern(np.cumsum(indptr), c.astype(np.int32), scatter.ravel(), edof)


def matrix(pat: Pattern, ke: np.ndarray) -> sp.csr_matrix:
    """Global stiffness from element matrices (e, 24, 24), summed into the fixed pattern."""
    data = np.bincount(pat.scatter, weights=ke.ravel(), minlength=len(pat.indices))
    return sp.csr_matrix((data, pat.indices, pat.indptr), shape=(pat.n_dof, pat.n_dof))


def vector(pat: Pattern, fe: np.ndarray) -> np.ndarray:
    """Global vector from element vectors (e, 24)."""
    return np.bincount(pat.edof.ravel(), weights=fe.ravel(), minlength=pat.n_dof)


@dataclasses.dataclass(frozen=True)
class Blocks:
    """Index maps that cut K into the free (f) and prescribed (u) blocks without slicing."""

    ff: sp.csr_matrix
    fu: sp.csr_matrix
    uu: sp.csr_matrix


def blocks(pat: Pattern, free: np.ndarray, prescribed: np.ndarray) -> Blocks:
    """Template blocks whose data hold (position in the global CSR data) + 1."""
    tmpl = sp.csr_matrix(
        (np.arange(1, len(pat.indices) + 1, dtype=float), pat.indices, pat.indptr),
        shape=(pat.n_dof, pat.n_dof),
    )
    return Blocks(
        tmpl[free][:, free].tocsc().tocsr(),
        tmpl[free][:, prescribed].tocsr(),
        tmpl[prescribed][:, prescribed].tocsr(),
    )


def extract(template: sp.csr_matrix, data: np.ndarray) -> sp.csr_matrix:
    """The block of a global matrix with CSR data ``data`` cut by a template block."""
    out = template.copy()
    out.data = data[template.data.astype(np.int64) - 1]
    return out
