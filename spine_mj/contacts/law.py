"""Kelvin-Voigt (Hertz) contact law of a sphere on a plane: paper section 2.3, eq 20-22.

The normal force of every contact at once is

    F = K delta^n + D delta_dot,   D = 3 K (1 - e^2) delta^n / (4 v_impact)        (eq 20, 22)

which can be written ``F = K delta^n (1 + chi delta_dot / v_impact)`` with the dimensionless
hysteresis factor ``chi = 3 (1 - e^2) / 4``. For a free impact of two bodies this law has an exact
first integral: the rebound restitution depends on ``chi`` only (not on K, n, the masses or the
impact speed) and solves ``chi (1 + e_out) = ln((1 + chi) / (1 - chi e_out))``. With eq 22 the
rebound equals ``e`` only for ``e`` close to 1: the paper's ``e = 0.476`` rebounds at 0.719
(:func:`rebound_restitution`). :func:`hysteresis_for_rebound` gives the factor that rebounds at
exactly ``e``, to be passed as ``hysteresis=`` to :func:`contact_force`.

numpy only; SI units (m, s, N, Pa).
"""

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spine_mj.errors import InputError

PAPER_STIFFNESS = 5.862e6
"""Relative contact stiffness K [N/m^1.5] (van der Horst 2002, as used by the paper)."""
PAPER_EXPONENT = 1.5
"""Hertz nonlinearity exponent n [1] (paper)."""
PAPER_RESTITUTION = 0.476
"""Restitution coefficient e [1] (Burgin and Aspden 2008, as used by the paper)."""
PAPER_FRICTION = 0.0
"""Coulomb friction coefficient mu [1]: facet and spinous contacts are frictionless (paper)."""
IMPACT_VELOCITY_FLOOR = 1e-2
"""Smallest impact velocity [m/s] used in eq 22.

A contact that starts at a lower approach rate (or while separating, e.g. by sliding into the
plane limit) uses this value, so the damping coefficient stays bounded by
``K delta^n chi / IMPACT_VELOCITY_FLOOR``. Impacts slower than 10 mm/s are therefore damped less
than eq 22 says (their rebound is closer to elastic); the impact speeds of interest here are
above it.
"""


def hertz_stiffness(
    radius: ArrayLike,
    *,
    young_i: ArrayLike,
    poisson_i: ArrayLike,
    young_j: ArrayLike,
    poisson_j: ArrayLike,
) -> NDArray[np.float64]:
    """Relative stiffness of a sphere (i) on a plane (j), paper eq 21.

    ``K = 0.424 sqrt(r) / (sigma_i + sigma_j)`` with ``sigma = (1 - nu^2) / (pi E)``; this is the
    Hertz value ``(4/3) E* sqrt(r)`` (0.424 ~ 4 / (3 pi)).

    Args:
        radius: Sphere radius r [m], shape (N,) or scalar.
        young_i: Young modulus of the sphere E_i [Pa].
        poisson_i: Poisson ratio of the sphere nu_i [1].
        young_j: Young modulus of the plane E_j [Pa].
        poisson_j: Poisson ratio of the plane nu_j [1].

    Returns:
        K [N/m^1.5], broadcast shape of the inputs.
    """
    sigma_i = (1.0 - np.square(poisson_i)) / (np.pi * np.asarray(young_i, dtype=float))
    sigma_j = (1.0 - np.square(poisson_j)) / (np.pi * np.asarray(young_j, dtype=float))
    return 0.424 * np.sqrt(radius) / (sigma_i + sigma_j)


def hysteresis_factor(restitution: ArrayLike) -> NDArray[np.float64]:
    """Dimensionless hysteresis factor of eq 22, ``chi = 3 (1 - e^2) / 4``.

    Args:
        restitution: Restitution coefficient e [1], shape (N,) or scalar.

    Returns:
        chi [1], same shape.
    """
    return 0.75 * (1.0 - np.square(restitution))


def contact_force(
    penetration: ArrayLike,
    penetration_rate: ArrayLike,
    impact_velocity: ArrayLike,
    *,
    stiffness: ArrayLike,
    exponent: ArrayLike,
    restitution: ArrayLike,
    hysteresis: ArrayLike | None = None,
    impact_velocity_floor: float = IMPACT_VELOCITY_FLOOR,
) -> NDArray[np.float64]:
    """Normal force magnitude of every contact, paper eq 20 with the damping of eq 22.

    ``F = K d^n + D d_dot`` with ``D = 3 K (1 - e^2) d^n / (4 v_impact)``.

    Choices (departures from the letter of the paper, documented here):

    * ``penetration_rate`` is signed, positive while the bodies approach. The paper writes the
      pseudo-velocity as a norm (eq 30), which would add energy while the bodies separate; with the
      signed rate the damping term always dissipates (it raises the force on loading and lowers it
      on unloading).
    * The force never pulls: it is clipped at 0 (possible only when the bodies separate faster
      than ``v_impact / chi``).
    * No force where ``penetration <= 0``.
    * ``impact_velocity`` is raised to ``impact_velocity_floor`` so the damping stays bounded.

    Args:
        penetration: Pseudo-penetration delta [m], shape (N,).
        penetration_rate: d delta / dt [m/s], positive while approaching, shape (N,).
        impact_velocity: Approach rate at the first instant of contact [m/s], shape (N,).
        stiffness: K [N/m^n], scalar or (N,).
        exponent: n [1], scalar or (N,).
        restitution: e in (0, 1] [1], scalar or (N,); sets ``chi`` by eq 22.
        hysteresis: Optional ``chi`` [1], scalar or (N,), used instead of eq 22's
            ``3 (1 - e^2) / 4`` (e.g. from :func:`hysteresis_for_rebound`).
        impact_velocity_floor: Lower bound of the impact velocity [m/s].

    Returns:
        Normal force magnitude F_C >= 0 [N], shape (N,).
    """
    delta = np.asarray(penetration, dtype=float)
    chi = hysteresis_factor(restitution) if hysteresis is None else np.asarray(hysteresis)
    v_impact = np.maximum(impact_velocity, impact_velocity_floor)
    elastic = stiffness * np.power(np.maximum(delta, 0.0), exponent)
    force = elastic * (1.0 + chi * np.asarray(penetration_rate) / v_impact)
    return np.where(delta > 0.0, np.maximum(force, 0.0), 0.0)


def rebound_restitution(hysteresis: ArrayLike) -> NDArray[np.float64]:
    """Exact rebound restitution of a free impact under ``F = K d^n (1 + chi d_dot / v_impact)``.

    From ``m v dv = -F dd`` integrated over a loading-unloading cycle (the integral of ``d^n dd``
    vanishes): ``chi (1 + e_out) = ln((1 + chi) / (1 - chi e_out))``, solved by bisection on
    ``0 < e_out < min(1, 1 / chi)``. Independent of K, n, the mass and the impact speed.

    Args:
        hysteresis: chi >= 0 [1], shape (N,) or scalar.

    Returns:
        e_out in (0, 1] [1], same shape (1 where chi = 0).
    """
    chi = np.asarray(hysteresis, dtype=float)
    hi = np.minimum(1.0, 1.0 / np.maximum(chi, 1e-300))

    def residual(e_out: NDArray[np.float64]) -> NDArray[np.float64]:
        return chi * (1.0 + e_out) - np.log1p(chi) + np.log1p(-chi * e_out)

    return np.where(chi > 0.0, _bisect(residual, np.zeros_like(hi), hi), 1.0)


def hysteresis_for_rebound(restitution: ArrayLike) -> NDArray[np.float64]:
    """Hysteresis factor chi whose free impact rebounds at exactly ``e`` (inverse of the above).

    Solves ``chi (1 + e) = ln((1 + chi) / (1 - chi e))`` for ``0 < chi < 1 / e`` by bisection.
    Near ``e = 1`` it tends to eq 22's ``3 (1 - e^2) / 4``; for the paper's ``e = 0.476`` it is
    1.567, 2.7 times larger. The force stays >= 0 (``1 - chi e > 0``). Call once at bind time.

    Args:
        restitution: e in (0, 1] [1], shape (N,) or scalar.

    Returns:
        chi [1], same shape (0 where e = 1).
    """
    e = np.asarray(restitution, dtype=float)
    hi = 1.0 / e

    def residual(chi: NDArray[np.float64]) -> NDArray[np.float64]:
        return chi * (1.0 + e) - np.log1p(chi) + np.log1p(-chi * e)

    return np.where(e < 1.0, _bisect(residual, np.zeros_like(hi), hi), 0.0)


def _bisect(residual, lo: NDArray[np.float64], hi: NDArray[np.float64]) -> NDArray[np.float64]:
    """Root of ``residual`` (positive at lo+, negative towards hi), element-wise bisection."""
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        positive = residual(mid) > 0.0
        lo = np.where(positive, mid, lo)
        hi = np.where(positive, hi, mid)
    return 0.5 * (lo + hi)


def check_parameters(
    names: Sequence[str],
    radius: ArrayLike,
    normal: ArrayLike,
    restitution: ArrayLike,
    plane_limit: ArrayLike,
    *,
    stiffness: ArrayLike | None = None,
    exponent: ArrayLike | None = None,
    friction: ArrayLike | None = None,
) -> None:
    """Validate the parameters of N contacts once, at load or bind time.

    Args:
        names: Contact names, length N (used in the messages).
        radius: Sphere radius r [m], (N,), must be > 0.
        normal: Plane normal n_p, (N, 3), must be finite and non-zero (need not be unit).
        restitution: e [1], (N,), must be in (0, 1].
        plane_limit: P_L [m], (N,), must be >= 0.
        stiffness: Optional K [N/m^n], (N,), must be > 0.
        exponent: Optional n [1], (N,), must be > 0.
        friction: Optional mu [1], (N,), must be >= 0.

    Raises:
        InputError: naming the first offending contact, the field, the value and what was
            expected.
    """
    n = len(names)
    normal = np.asarray(normal, dtype=float)
    if normal.shape != (n, 3):
        raise InputError(f"contact normal: expected shape ({n}, 3), got {normal.shape}")
    size = np.linalg.norm(normal, axis=1)
    _first_bad(names, "normal", normal, ~(np.isfinite(size) & (size > 1e-12)), "a non-zero vector")
    checks = [
        ("radius", radius, lambda x: x > 0.0, "> 0 m"),
        ("restitution", restitution, lambda x: (x > 0.0) & (x <= 1.0), "in (0, 1]"),
        ("plane_limit", plane_limit, lambda x: x >= 0.0, ">= 0 m"),
        ("stiffness", stiffness, lambda x: x > 0.0, "> 0 N/m^n"),
        ("exponent", exponent, lambda x: x > 0.0, "> 0"),
        ("friction", friction, lambda x: x >= 0.0, ">= 0"),
    ]
    for field, value, ok, expected in checks:
        if value is None:
            continue
        value = np.broadcast_to(np.asarray(value, dtype=float), (n,))
        _first_bad(names, field, value, ~(np.isfinite(value) & ok(value)), expected)


def _first_bad(names: Sequence[str], field: str, value, bad, expected: str) -> None:
    """Raise InputError for the first True entry of ``bad``."""
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        shown = np.asarray(value)[i]
        raise InputError(f"contact {names[i]!r}: {field} must be {expected}, got {shown}")
