"""VTU export of a disc solution (meshio) for ParaView."""

import meshio
import numpy as np

from spine_mj.fe import stress
from spine_mj.fe.disc import Disc, Solution


def to_meshio(d: Disc, sol: Solution) -> meshio.Mesh:
    """Deformed-state fields on the reference mesh: displacement (m) and element stresses (Pa)."""
    st = stress.element_stress(sol.fields, d.params)
    region = np.zeros(len(d.mesh.hexes), dtype=np.int32)
    for name in d.mesh.element_sets:
        if name.startswith("lamella_"):
            region[d.mesh.element_sets[name]] = 1 + int(name[8:])
    cell = {
        "von_mises_Pa": st.von_mises,
        "pressure_Pa": st.pressure,
        "principal_Pa": st.principal,
        "fibre_stress_Pa": st.fibre_stress,
        "fibre_stretch": st.fibre_stretch,
        "cauchy_Pa": st.cauchy.reshape(-1, 9),
        "lamella": region,
    }
    return meshio.Mesh(
        d.mesh.nodes,
        [("hexahedron", d.mesh.hexes)],
        point_data={"displacement_m": sol.u},
        cell_data={k: [np.ascontiguousarray(v)] for k, v in cell.items()},
    )


def write_vtu(path: str, d: Disc, sol: Solution) -> None:
    """Write the solution as a .vtu file."""
    to_meshio(d, sol).write(path)
