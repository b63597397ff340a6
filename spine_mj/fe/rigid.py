"""Finite rotations: rotation vector -> matrix, its tangent map, skew matrices."""

import numpy as np


def skew(v: np.ndarray) -> np.ndarray:
    """Skew matrices [v]x of vectors v, shape (..., 3) -> (..., 3, 3)."""
    z = np.zeros_like(v[..., 0])
    return np.stack(
        [
            np.stack([z, -v[..., 2], v[..., 1]], -1),
            np.stack([v[..., 2], z, -v[..., 0]], -1),
            np.stack([-v[..., 1], v[..., 0], z], -1),
        ],
        -2,
    )


def _coefficients(phi: float) -> tuple[float, float, float]:
    if phi < 1e-4:
        p2 = phi * phi
        return 1.0 - p2 / 6.0, 0.5 - p2 / 24.0, 1.0 / 6.0 - p2 / 120.0
    return np.sin(phi) / phi, (1.0 - np.cos(phi)) / phi**2, (phi - np.sin(phi)) / phi**3


def rotation(theta: np.ndarray) -> np.ndarray:
    """Rotation matrix of a rotation vector [rad] (Rodrigues), shape (3,) -> (3, 3)."""
    a, b, _ = _coefficients(float(np.linalg.norm(theta)))
    k = skew(np.asarray(theta, dtype=float))
    return np.eye(3) + a * k + b * k @ k


def tangent_map(theta: np.ndarray) -> np.ndarray:
    """T(theta) with dR R^T = [T dtheta]x (the spatial angular velocity map), shape (3, 3)."""
    _, b, c = _coefficients(float(np.linalg.norm(theta)))
    k = skew(np.asarray(theta, dtype=float))
    return np.eye(3) + b * k + c * k @ k


def rotation_vector(r: np.ndarray) -> np.ndarray:
    """Rotation vector [rad] of a rotation matrix (angle below pi), shape (3, 3) -> (3,)."""
    cos = np.clip((np.trace(r) - 1.0) / 2.0, -1.0, 1.0)
    phi = np.arccos(cos)
    axial = 0.5 * np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    return axial * (phi / np.sin(phi) if phi > 1e-8 else 1.0)
