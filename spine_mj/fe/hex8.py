"""Trilinear hexahedron (hex8): shape functions, Gauss points and reference gradients.

Node order follows VTK/meshio ``hexahedron``: the bottom face (0, 1, 2, 3) counter-clockwise seen
from above, then the top face (4, 5, 6, 7) above it.
"""

import numpy as np

from spine_mj.errors import NumericalError

CORNERS = np.array(
    [
        [-1, -1, -1],
        [1, -1, -1],
        [1, 1, -1],
        [-1, 1, -1],
        [-1, -1, 1],
        [1, -1, 1],
        [1, 1, 1],
        [-1, 1, 1],
    ],
    dtype=float,
)
"""Reference coordinates of the 8 nodes, shape (8, 3)."""

GAUSS = CORNERS / np.sqrt(3.0)
"""2x2x2 Gauss points, shape (8, 3); every weight is 1."""


def shape(xi: np.ndarray) -> np.ndarray:
    """Shape functions at reference points.

    Args:
        xi: reference coordinates, shape (p, 3).

    Returns:
        N, shape (p, 8).
    """
    return np.prod(1.0 + xi[:, None, :] * CORNERS[None], axis=2) / 8.0


def shape_derivatives(xi: np.ndarray) -> np.ndarray:
    """Derivatives of the shape functions with respect to the reference coordinates.

    Args:
        xi: reference coordinates, shape (p, 3).

    Returns:
        dN/dxi, shape (p, 8, 3).
    """
    f = 1.0 + xi[:, None, :] * CORNERS[None]  # (p, 8, 3)
    d = np.empty_like(f)
    for k in range(3):
        others = [j for j in range(3) if j != k]
        d[..., k] = CORNERS[None, :, k] * f[..., others[0]] * f[..., others[1]] / 8.0
    return d


DN_GAUSS = shape_derivatives(GAUSS)
"""dN/dxi at the 8 Gauss points, shape (8, 8, 3)."""


def reference_gradients(nodes: np.ndarray, hexes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Shape-function gradients in the reference configuration at every Gauss point.

    Args:
        nodes: node coordinates [m], shape (n, 3).
        hexes: element connectivity, shape (e, 8).

    Returns:
        (dN/dX [1/m] of shape (e, 8 gauss, 8 nodes, 3), Gauss weight x det J [m^3] of shape (e, 8)).

    Raises:
        NumericalError: if an element has a non-positive Jacobian (inverted or degenerate).
    """
    xe = nodes[hexes]  # (e, 8, 3)
    jac = np.einsum("gai,eaj->egij", DN_GAUSS, xe)  # dX_j/dxi_i, (e, g, 3, 3)
    det = np.linalg.det(jac)
    if not np.all(det > 0.0):
        bad = int(np.argmin(det.min(axis=1)))
        raise NumericalError(f"hex8 mesh: element {bad} has det J = {det[bad].min():.3e} <= 0")
    grad = np.linalg.solve(jac[:, :, None], DN_GAUSS[None, :, :, :, None])[..., 0]
    return grad, det


def element_volumes(nodes: np.ndarray, hexes: np.ndarray) -> np.ndarray:
    """Volume of every element [m^3], shape (e,)."""
    return reference_gradients(nodes, hexes)[1].sum(axis=1)
