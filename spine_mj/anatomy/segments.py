"""The anatomy of a spine region as plain data: segment frames, inertia and disc spaces.

Everything here is in SI units and in world coordinates of the neutral posture (x
posterior->anterior, y right->left, z inferior->superior). The MJCF builder turns an
:class:`Anatomy` into bodies and sites.
"""

from __future__ import annotations

import dataclasses

import numpy as np


@dataclasses.dataclass(frozen=True)
class Segment:
    """One rigid body: a vertebra (or the head) with the soft tissue of its slice.

    Attributes:
        name: anatomical name (``"C5"``, ``"head"``, ``"L4"``).
        inferior: name of the inferior neighbour it moves relative to; ``None`` for the fixed base.
        origin: (3,) frame origin in the world [m]: posterior mid-height of the vertebral body.
        rotation: (3, 3) frame axes in the world (columns x, y, z).
        mass: [kg].
        com: (3,) centre of mass in the segment frame [m].
        inertia: (6,) inertia about the COM in the segment frame, (xx, yy, zz, xy, xz, yz) [kg m^2].
        landmarks: name -> (3,) point in the segment frame [m] (mesh and attachment geometry).
            Vertebrae share the names ``posterior-inferior vertebral body`` (and the other three
            body corners), ``spinous process``, ``transverse process``, ``superior posterior facet
            surface`` and ``inferior posterior facet surface`` (one side; mirror in y).
        width: mean lateral width of the vertebral body [m] (NaN for the head).
    """

    name: str
    inferior: str | None
    origin: np.ndarray
    rotation: np.ndarray
    mass: float
    com: np.ndarray
    inertia: np.ndarray
    landmarks: dict[str, np.ndarray]
    width: float = float("nan")

    def to_local(self, point_world: np.ndarray) -> np.ndarray:
        """Expresses a world point (3,) in this segment's frame [m]."""
        return self.rotation.T @ (np.asarray(point_world) - self.origin)

    def to_world(self, point_local: np.ndarray) -> np.ndarray:
        """Expresses a point (3,) of this segment's frame in the world [m]."""
        return self.origin + self.rotation @ np.asarray(point_local)


@dataclasses.dataclass(frozen=True)
class DiscSpace:
    """The space between two segments, where a bushing or an FE disc acts.

    Attributes:
        name: level name, superior-inferior (``"C5-C6"``, ``"C0-C1"``, ``"L5-S1"``).
        superior: name of the superior segment.
        inferior: name of the inferior segment.
        sup_point: (3,) world position of the superior reference point (centre of the superior
            segment's inferior endplate, or the joint centre for C0-C1 and C1-C2) [m].
        inf_point: (3,) world position of the inferior reference point [m].
        rotation: (3, 3) disc frame in the world: x anterior along the mean endplate direction,
            z along the disc axis. Both reference sites carry this orientation at neutral.
        depth: mean antero-posterior endplate depth [m] (NaN where there is no disc).
        width: mean lateral endplate width [m] (NaN where there is no disc).
        height_anterior: anterior disc height [m] (NaN where there is no disc).
        height_posterior: posterior disc height [m] (NaN where there is no disc).
    """

    name: str
    superior: str
    inferior: str
    sup_point: np.ndarray
    inf_point: np.ndarray
    rotation: np.ndarray
    depth: float = float("nan")
    width: float = float("nan")
    height_anterior: float = float("nan")
    height_posterior: float = float("nan")

    @property
    def site_names(self) -> tuple[str, str]:
        """Names of the (superior, inferior) reference sites, e.g. ``C5_C6_sup``, ``C5_C6_inf``."""
        stem = self.name.replace("-", "_")
        return f"{stem}_sup", f"{stem}_inf"


@dataclasses.dataclass(frozen=True)
class Anatomy:
    """A spine region: segments ordered from the top body down to the fixed base, and disc spaces.

    Attributes:
        region: ``"cervical"`` or ``"lumbar"``.
        segments: top to bottom (head ... T1, or L1 ... S1); the last one is fixed to the world.
        discs: disc spaces top to bottom.
        sources: one line per data table used.
    """

    region: str
    segments: tuple[Segment, ...]
    discs: tuple[DiscSpace, ...]
    sources: tuple[str, ...]

    def segment(self, name: str) -> Segment:
        """The segment called ``name``."""
        for s in self.segments:
            if s.name == name:
                return s
        raise KeyError(name)


def sagittal_rotation(angle: float) -> np.ndarray:
    """Rotation about +y by ``angle`` [rad]: positive tips the superior axis anteriorly."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def frame_from_posterior_wall(post_inf: np.ndarray, post_sup: np.ndarray) -> tuple:
    """Frame of the paper (Figure 1) from the two posterior body corners (world, sagittal plane).

    Returns:
        (origin (3,), rotation (3, 3)): origin at the posterior mid-height, z along the posterior
        wall, x perpendicular to it pointing anteriorly, y to the left.
    """
    wall = post_sup - post_inf
    angle = np.arctan2(wall[0], wall[2])
    return 0.5 * (post_inf + post_sup), sagittal_rotation(angle)


def disc_frame(sup_dir: np.ndarray, inf_dir: np.ndarray) -> np.ndarray:
    """Disc frame from the antero-posterior directions (3,) of its two endplates (world)."""
    x = sup_dir / np.linalg.norm(sup_dir) + inf_dir / np.linalg.norm(inf_dir)
    return sagittal_rotation(np.arctan2(-x[2], x[0]))


def inertia_elliptic_cylinder(mass: float, lx: float, ly: float, lz: float) -> np.ndarray:
    """Inertia of a solid elliptical cylinder about its centre (paper eq 1-3).

    Args:
        mass: M [kg].
        lx: semi-axis along x [m].
        ly: semi-axis along y [m].
        lz: height along z [m].

    Returns:
        (6,) (Ixx, Iyy, Izz, 0, 0, 0) [kg m^2].
    """
    return np.array(
        [
            mass / 12.0 * (3.0 * ly**2 + lz**2),
            mass / 12.0 * (3.0 * lx**2 + lz**2),
            mass / 4.0 * (lx**2 + ly**2),
            0.0,
            0.0,
            0.0,
        ]
    )
