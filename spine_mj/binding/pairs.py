"""Relative kinematics of site pairs: the superior (slave) site seen from the inferior (master) one.

Used by the bushings, by the per-level rotation measurement, and by the FE gluing (paper eq 4:
Delta = A^T (r_P1 - r_P2)). The pair frame is the inferior site's frame times the neutral relative
rotation, so that translation and rotation are zero in the neutral configuration (``qpos0``).
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from spine_mj.binding.sites import SiteSet
from spine_mj.kinematics import rotation_matrix


@dataclasses.dataclass(frozen=True)
class PairPose:
    """Relative pose and velocity of N site pairs, in the pair frames.

    Attributes:
        translation: (N, 3) translation from neutral [m].
        rotation: (N, 3, 3) relative rotation from neutral.
        translation_rate: (N, 3) [m/s].
        angular_velocity: (N, 3) relative angular velocity [rad/s].
        frame: (N, 3, 3) pair frame in the world.
        point: (N, 3) world position of the superior point (the site, or the site moved by the
            pair's ``superior_offset``) [m].
    """

    translation: np.ndarray
    rotation: np.ndarray
    translation_rate: np.ndarray
    angular_velocity: np.ndarray
    frame: np.ndarray
    point: np.ndarray


@dataclasses.dataclass(frozen=True)
class SitePairs:
    """N (superior, inferior) site pairs bound to a model.

    Attributes:
        names: (N,) pair names (level names such as ``C5-C6``).
        sites: the 2N sites, superior ones first.
        neutral_rotation: (N, 3, 3) relative rotation at ``qpos0``.
        neutral_offset: (N, 3) position of the superior point relative to the inferior site at
            ``qpos0``, in the pair frame [m].
        superior_offset: (N, 3) superior point relative to the superior site, in that site's
            frame [m], or None (the site itself).
        superior_rotation: (N, 3, 3) superior frame relative to the superior site's frame, or
            None (the site's frame): set by :meth:`at_rest`.
    """

    names: tuple[str, ...]
    sites: SiteSet
    neutral_rotation: np.ndarray
    neutral_offset: np.ndarray
    superior_offset: np.ndarray | None
    superior_rotation: np.ndarray | None = None

    @classmethod
    def bind(
        cls,
        model: mujoco.MjModel,
        names: tuple[str, ...] | list[str],
        *,
        superior_offset: np.ndarray | None = None,
    ) -> SitePairs:
        """Resolves the ``<stem>_sup`` / ``<stem>_inf`` sites; measures the neutral pose.

        Args:
            model: the compiled model.
            names: pair names (``C5-C6`` -> sites ``C5_C6_sup`` / ``C5_C6_inf``).
            superior_offset: (N, 3) the superior point of every pair relative to its superior
                site, in that site's frame [m] (default: the site itself). The pose is that of
                this point: its translation includes the rotation of the offset.
        """
        stems = [n.replace("-", "_") for n in names]
        sites = SiteSet.bind(model, [f"{s}_sup" for s in stems] + [f"{s}_inf" for s in stems])
        k = len(stems)
        offset = None if superior_offset is None else np.asarray(superior_offset, float)
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        pos, rot = sites.poses(data)
        r0 = rot[k:].transpose(0, 2, 1) @ rot[:k]
        point = pos[:k] if offset is None else pos[:k] + np.einsum("nij,nj->ni", rot[:k], offset)
        neutral = np.einsum("nji,nj->ni", rot[k:] @ r0, point - pos[k:])
        return cls(tuple(names), sites, r0, neutral, offset)

    def at_rest(self, rest: np.ndarray) -> SitePairs:
        """The pairs whose pose at ``qpos0`` is the motion ``rest`` instead of zero.

        The superior point and frame are moved on the superior body by the translation
        ``rest[:, :3]`` [m] and the rotation vector ``rest[:, 3:]`` [rad] (both in the pair
        frame, which is the superior site's frame at ``qpos0``), so that any later pose is the
        exact composition: translation t + R t_rest, rotation R R_rest, with (t, R) the motion
        of the unchanged pairs.

        Args:
            rest: (N, 6) motion at the neutral posture.
        """
        rest = np.asarray(rest, dtype=float).reshape(len(self.names), 6)
        offset = self.superior_offset
        offset = np.zeros((len(self.names), 3)) if offset is None else offset
        turn = rotation_matrix(rest[:, 3:])
        if self.superior_rotation is not None:
            turn = self.superior_rotation @ turn
        return dataclasses.replace(
            self, superior_offset=offset + rest[:, :3], superior_rotation=turn
        )

    def pose(self, data: mujoco.MjData, *, velocities: bool = True) -> PairPose:
        """Relative pose (and, if asked, velocity: needs ``cvel``) of every pair."""
        k = len(self.names)
        pos, rot = self.sites.poses(data)
        ps = pos[:k]
        if self.superior_offset is not None:
            ps = ps + np.einsum("nij,nj->ni", rot[:k], self.superior_offset)
        frame = rot[k:] @ self.neutral_rotation
        ft = frame.transpose(0, 2, 1)
        translation = np.einsum("nij,nj->ni", ft, ps - pos[k:]) - self.neutral_offset
        rotation = ft @ rot[:k]
        if self.superior_rotation is not None:
            rotation = rotation @ self.superior_rotation
        if velocities:
            omega, vel = self.sites.velocities(data, np.concatenate([ps, ps]))
            rate = np.einsum("nij,nj->ni", ft, vel[:k] - vel[k:])
            ang = np.einsum("nij,nj->ni", ft, omega[:k] - omega[k:])
        else:
            rate = ang = np.zeros_like(translation)
        return PairPose(translation, rotation, rate, ang, frame, ps)
