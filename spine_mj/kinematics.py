"""Rotation kinematics shared by the force elements and the FE gluing: pure, vectorised numpy.

All functions take stacks of rotation matrices ``R`` of shape (N, 3, 3) and return arrays with the
same leading dimension. Angles in radians.
"""

from __future__ import annotations

import numpy as np


def cardan_xyz(rot: np.ndarray) -> np.ndarray:
    """Bryant (Cardan x-y-z) angles of ``rot = Rx(a) @ Ry(b) @ Rz(c)``.

    Args:
        rot: (N, 3, 3) rotation matrices.

    Returns:
        (N, 3) angles (a, b, c) [rad]; b in [-pi/2, pi/2].
    """
    a = np.arctan2(-rot[:, 1, 2], rot[:, 2, 2])
    b = np.arctan2(rot[:, 0, 2], np.hypot(rot[:, 1, 2], rot[:, 2, 2]))
    c = np.arctan2(-rot[:, 0, 1], rot[:, 0, 0])
    return np.stack([a, b, c], axis=1)


def cardan_rate_matrix(angles: np.ndarray) -> np.ndarray:
    """Matrix E with omega = E @ d(angles)/dt for Cardan x-y-z angles.

    The angular velocity omega of the moving frame relative to the fixed one is expressed in the
    fixed frame. E is singular only at b = +-pi/2.

    Args:
        angles: (N, 3) Cardan angles (a, b, c) [rad].

    Returns:
        (N, 3, 3) E.
    """
    a, b = angles[:, 0], angles[:, 1]
    ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
    one, zero = np.ones_like(a), np.zeros_like(a)
    cols = [
        np.stack([one, zero, zero], axis=1),
        np.stack([zero, ca, sa], axis=1),
        np.stack([sb, -sa * cb, ca * cb], axis=1),
    ]
    return np.stack(cols, axis=2)


def cardan_rate_matrix_inverse(angles: np.ndarray) -> np.ndarray:
    """Closed-form inverse of :func:`cardan_rate_matrix`: d(angles)/dt = E^-1 @ omega.

    Args:
        angles: (N, 3) Cardan angles (a, b, c) [rad], |b| < pi/2.

    Returns:
        (N, 3, 3) E^-1.
    """
    a, b = angles[:, 0], angles[:, 1]
    ca, sa, cb, tb = np.cos(a), np.sin(a), np.cos(b), np.tan(b)
    out = np.zeros((len(a), 3, 3))
    out[:, 0, 0] = 1.0
    out[:, 0, 1] = sa * tb
    out[:, 0, 2] = -ca * tb
    out[:, 1, 1] = ca
    out[:, 1, 2] = sa
    out[:, 2, 1] = -sa / cb
    out[:, 2, 2] = ca / cb
    return out


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (N, 3) arrays (faster than ``np.cross`` for small N)."""
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def _quaternion_outer_map() -> tuple[np.ndarray, np.ndarray]:
    """Linear map of a rotation matrix r (9,) to 4 e e^T (16,): 4 e_i e_j = r @ A + b."""
    a, b = np.zeros((9, 4, 4)), np.zeros((4, 4))
    r = lambda i, j: 3 * i + j  # noqa: E731
    b[:] = np.eye(4)  # 4 e0^2 = 1 + tr; 4 e_i^2 = 1 + 2 r_ii - tr
    for i in range(3):
        a[r(i, i), 0, 0] = 1.0
        for k in range(3):
            a[r(k, k), i + 1, i + 1] = 2.0 * (k == i) - 1.0
    for i, (j, k) in enumerate(((2, 1), (0, 2), (1, 0))):  # 4 e0 e_i: skew part
        a[r(j, k), 0, i + 1] = a[r(j, k), i + 1, 0] = 1.0
        a[r(k, j), 0, i + 1] = a[r(k, j), i + 1, 0] = -1.0
    for i, j in ((0, 1), (0, 2), (1, 2)):  # 4 e_i e_j: symmetric part
        for m, n in ((i, j), (j, i)):
            a[r(m, n), i + 1, j + 1] = a[r(m, n), j + 1, i + 1] = 1.0
    return a.reshape(9, 16), b.reshape(16)


_QUAT_A, _QUAT_B = _quaternion_outer_map()


def euler_parameters(rot: np.ndarray) -> np.ndarray:
    """Euler parameters (e0, e1, e2, e3) of rotation matrices (paper eq 5-6, Figure 3).

    The robust branch: the largest of e0^2..e3^2 is taken from the trace or a diagonal entry
    (4 e0^2 = 1 + tr, 4 e_i^2 = 1 + 2 r_ii - tr), the others from the off-diagonal entries
    (4 e0 e_i from the skew part, 4 e_i e_j from the symmetric part) divided by it. All sixteen
    products 4 e_i e_j are one linear map of the matrix entries. The sign is chosen so that
    e0 >= 0.

    Args:
        rot: (N, 3, 3) rotation matrices.

    Returns:
        (N, 4) unit quaternions (scalar first).
    """
    n = len(rot)
    q = (rot.reshape(n, 9) @ _QUAT_A + _QUAT_B).reshape(n, 4, 4)
    k = np.argmax(np.diagonal(q, axis1=1, axis2=2), axis=1)
    row = q[np.arange(n), k]  # 4 e_k e_j
    e = row / (2.0 * np.sqrt(np.maximum(row[np.arange(n), k], 1e-300)))[:, None]
    return e * np.where(e[:, :1] < 0.0, -1.0, 1.0)


def rotation_vector(rot: np.ndarray) -> np.ndarray:
    """Rotation vector phi * h of rotation matrices (paper eq 7-9), from the Euler parameters.

    Uses phi = 2 atan2(|e|, e0), which equals eq 9's arccos(2 e0^2 - 1) but stays accurate near the
    identity and at 180 degrees.

    Args:
        rot: (N, 3, 3) rotation matrices.

    Returns:
        (N, 3) rotation vectors [rad], |phi| <= pi.
    """
    e = euler_parameters(rot)
    norm = np.linalg.norm(e[:, 1:], axis=1)
    phi = 2.0 * np.arctan2(norm, e[:, 0])
    scale = np.where(norm > 1e-12, phi / np.where(norm > 1e-12, norm, 1.0), 2.0)
    return e[:, 1:] * scale[:, None]


def rotation_matrix(rotvec: np.ndarray) -> np.ndarray:
    """Rotation matrices of rotation vectors (Rodrigues), the inverse of :func:`rotation_vector`.

    Args:
        rotvec: (N, 3) rotation vectors [rad].

    Returns:
        (N, 3, 3) rotation matrices.
    """
    phi = np.linalg.norm(rotvec, axis=1)
    safe = np.where(phi > 1e-12, phi, 1.0)
    h = rotvec / safe[:, None]
    k = np.zeros((len(phi), 3, 3))
    k[:, 0, 1], k[:, 0, 2], k[:, 1, 2] = -h[:, 2], h[:, 1], -h[:, 0]
    k = k - k.transpose(0, 2, 1)
    s, c = np.sin(phi)[:, None, None], (1.0 - np.cos(phi))[:, None, None]
    small = (phi <= 1e-12)[:, None, None]
    return np.eye(3) + np.where(small, 0.0, s * k + c * (k @ k))
