"""Scattering point wrenches on bodies into generalised forces."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from spine_mj.kinematics import cross


@dataclasses.dataclass(frozen=True)
class WrenchScatter:
    """Adds wrenches acting on a fixed list of bodies to a generalised-force vector.

    Contributions are first summed per body (force, and torque about the body's centre of mass),
    then each moving body gets one ``mj_applyFT`` call: the Python cost scales with the number of
    bodies, not with the number of force elements.

    Attributes:
        body: (K,) body id of each contribution slot.
        unique: (B,) the distinct moving bodies among ``body``.
        slot: (K,) index into ``unique`` of each slot (-1 for bodies welded to the world).
        sum_matrix: (B, K) 0/1 matrix summing the slots of each moving body.
    """

    body: np.ndarray
    unique: np.ndarray
    slot: np.ndarray
    sum_matrix: np.ndarray

    @classmethod
    def bind(cls, model: mujoco.MjModel, body: np.ndarray) -> WrenchScatter:
        """Prepares scattering onto ``body`` (K,) ids; bodies without dofs are dropped."""
        body = np.asarray(body, dtype=int)
        moving = model.body_weldid[body] != 0  # welded to the world: no effect on qfrc
        unique = np.unique(body[moving])
        slot = np.full(len(body), -1)
        slot[moving] = np.searchsorted(unique, body[moving])
        sum_matrix = (slot[None, :] == np.arange(len(unique))[:, None]).astype(float)
        return cls(body, unique, slot, sum_matrix)

    def add(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        force: np.ndarray,
        torque: np.ndarray,
        point: np.ndarray,
        target: np.ndarray,
    ) -> None:
        """Adds the wrenches to ``target`` (nv,).

        Args:
            model: the model.
            data: its data (positions must be current).
            force: (K, 3) world forces [N] on the slot bodies.
            torque: (K, 3) world torques [N m].
            point: (K, 3) world points where the forces act [m].
            target: (nv,) generalised-force vector to add to (e.g. ``data.qfrc_passive``).
        """
        centres = data.xipos[self.unique]
        lever = point - data.xipos[self.body]
        total_f = self.sum_matrix @ force
        total_t = self.sum_matrix @ (torque + cross(lever, force))
        for i, b in enumerate(self.unique):
            mujoco.mj_applyFT(model, data, total_f[i], total_t[i], centres[i], int(b), target)
