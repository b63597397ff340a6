"""The 6-DOF linear viscoelastic bushing (paper section 2.4): pure, vectorised numpy.

The bushing acts between a reference site on the inferior body and one on the superior body. Its
generalised coordinates are the relative translation (in the inferior site's frame) and the Bryant
(Cardan x-y-z) angles of the relative rotation, both measured from the neutral configuration. The
generalised force f = -K q - C q_dot is mapped to a physical moment with the inverse transpose of
the angular-velocity map E (omega = E q_dot), which makes the elastic part exactly conservative with
potential q^T K q / 2 and the damping part strictly dissipative for a positive semi-definite C.
"""

from __future__ import annotations

import numpy as np

from spine_mj.kinematics import cardan_rate_matrix_inverse


def bushing_wrench(
    translation: np.ndarray,
    angles: np.ndarray,
    translation_rate: np.ndarray,
    angular_velocity: np.ndarray,
    *,
    stiffness: np.ndarray,
    damping: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Force and moment of N bushings on their superior bodies.

    Args:
        translation: (N, 3) relative translation from neutral, in the bushing frame [m].
        angles: (N, 3) Cardan x-y-z angles of the relative rotation from neutral [rad].
        translation_rate: (N, 3) time derivative of ``translation`` [m/s].
        angular_velocity: (N, 3) relative angular velocity, in the bushing frame [rad/s].
        stiffness: (N, 6, 6) K, rows/columns (x, y, z, rx, ry, rz) [N/m, N/rad, N m/m, N m/rad].
        damping: (N, 6, 6) C in the same layout [N s/m ... N m s/rad].

    Returns:
        (force (N, 3) [N], moment (N, 3) [N m]) acting on the superior body, in the bushing frame.
        The inferior body receives the opposite force (at the same point) and moment.
    """
    e_inv = cardan_rate_matrix_inverse(angles)
    angle_rate = np.einsum("nij,nj->ni", e_inv, angular_velocity)
    q = np.concatenate([translation, angles], axis=1)
    q_dot = np.concatenate([translation_rate, angle_rate], axis=1)
    f = -np.einsum("nij,nj->ni", stiffness, q) - np.einsum("nij,nj->ni", damping, q_dot)
    moment = np.einsum("nji,nj->ni", e_inv, f[:, 3:])
    return f[:, :3], moment


def bushing_energy(
    translation: np.ndarray, angles: np.ndarray, stiffness: np.ndarray
) -> np.ndarray:
    """Elastic energy q^T K q / 2 of N bushings [J]; shapes as in :func:`bushing_wrench`."""
    q = np.concatenate([translation, angles], axis=1)
    return 0.5 * np.einsum("ni,nij,nj->n", q, stiffness, q)
