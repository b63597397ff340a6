"""Cross-section contour of an intervertebral disc as a star-shaped radius function r(phi).

phi is measured from +x (anterior) towards +y (left); the posterior side is phi = pi.
"""

from collections.abc import Callable

import numpy as np

from spine_mj.errors import InputError

CONCAVITY_WIDTH_RAD = 0.6
"""Angular half-width of the posterior concavity (Gaussian notch) [rad]."""


def ellipse_radius(phi: np.ndarray, half_depth: float, half_width: float) -> np.ndarray:
    """Radius of an ellipse with semi-axes half_depth (x) and half_width (y) [m]."""
    return 1.0 / np.sqrt((np.cos(phi) / half_depth) ** 2 + (np.sin(phi) / half_width) ** 2)


def radius_function(
    width: float, depth: float, *, shape: str = "kidney", concavity: float = 0.12
) -> Callable[[np.ndarray], np.ndarray]:
    """Radius of the disc contour as a function of the polar angle.

    The kidney shape is the ellipse of the given depth and width with a smooth posterior notch:
    r = r_ellipse(phi) * (1 - c exp(-((phi - pi) / w)^2)), c = concavity, w = 0.6 rad.

    Args:
        width: lateral width [m].
        depth: antero-posterior depth [m].
        shape: ``kidney`` or ``ellipse``.
        concavity: notch depth as a fraction of the local radius, in [0, 0.5).

    Returns:
        A vectorised function phi -> r [m].
    """
    if shape not in ("kidney", "ellipse"):
        raise InputError(f"contour shape = {shape!r}: expected 'kidney' or 'ellipse'")
    if not 0.0 <= concavity < 0.5:
        raise InputError(f"contour concavity = {concavity!r}: expected a value in [0, 0.5)")
    c = concavity if shape == "kidney" else 0.0

    def radius(phi: np.ndarray) -> np.ndarray:
        dphi = np.angle(np.exp(1j * (phi - np.pi)))
        notch = 1.0 - c * np.exp(-((dphi / CONCAVITY_WIDTH_RAD) ** 2))
        return ellipse_radius(phi, depth / 2, width / 2) * notch

    return radius


def area(radius: Callable[[np.ndarray], np.ndarray], n: int = 4096) -> float:
    """Area enclosed by a star-shaped contour [m^2] (trapezoidal rule in phi)."""
    phi = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return float(0.5 * np.mean(radius(phi) ** 2) * 2 * np.pi)
