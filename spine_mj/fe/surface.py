"""The boundary surface of a hexahedral mesh, as triangles (for drawing)."""

import numpy as np

from spine_mj.fe.mesh import Mesh

HEX_FACES = np.array(
    [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
)
"""The six faces of a VTK hexahedron, outward for a positively oriented element."""


def boundary_triangles(mesh: Mesh) -> np.ndarray:
    """Triangles (f, 3) of the faces that belong to one element only (the outer surface)."""
    quads = mesh.hexes[:, HEX_FACES].reshape(-1, 4)
    keys = np.sort(quads, axis=1)
    _, index, counts = np.unique(keys, axis=0, return_index=True, return_counts=True)
    outer = quads[np.sort(index[counts == 1])]
    return np.concatenate([outer[:, [0, 1, 2]], outer[:, [0, 2, 3]]])
