"""Hyperelastic laws in the reference (total Lagrangian) form: pure vectorised functions.

Symmetric tensors are Voigt 6-vectors of tensor components in the order (11, 22, 33, 12, 23, 13);
material tangents D = dS/dE = 4 d2W/dC2 are (6, 6) matrices acting on the engineering strain
(shear components doubled). Every function works on P material points at once: C is the right
Cauchy-Green tensor (P, 6), S the second Piola-Kirchhoff stress [Pa] (P, 6), D [Pa] (P, 6, 6).
"""

import dataclasses
import functools

import numpy as np
from scipy.interpolate import CubicHermiteSpline, PchipInterpolator

IV = np.array([0, 1, 2, 0, 1, 0])
JV = np.array([0, 1, 2, 1, 2, 2])
_PAIRS = tuple(zip(IV.tolist(), JV.tolist()))
I6 = np.array([1.0, 1.0, 1.0, 0.0, 0.0, 0.0])
II6 = np.diag([1.0, 1.0, 1.0, 0.5, 0.5, 0.5])
"""Symmetric fourth-order identity in this Voigt form."""


def voigt(a: np.ndarray) -> np.ndarray:
    """Symmetric (P, 3, 3) -> (P, 6)."""
    return a[:, IV, JV]


def tensor(v: np.ndarray) -> np.ndarray:
    """(P, 6) -> symmetric (P, 3, 3)."""
    return v[:, [[0, 3, 5], [3, 1, 4], [5, 4, 2]]]


def right_cauchy_green(F: np.ndarray) -> np.ndarray:
    """C = F^T F as (P, 6) from F (P, 3, 3).

    Component by component (C_IJ = F_kI F_kJ summed over k): a batched 3 x 3 matmul costs about
    four times as much for the few thousand Gauss points of a disc.
    """
    f = np.ascontiguousarray(F.transpose(1, 2, 0))  # f[k, I] = F_kI over the points
    return np.stack(
        [f[0, i] * f[0, j] + f[1, i] * f[1, j] + f[2, i] * f[2, j] for i, j in _PAIRS], 1
    )


def det3(F: np.ndarray) -> np.ndarray:
    """Determinant of (P, 3, 3) matrices by cofactors."""
    return (
        F[:, 0, 0] * (F[:, 1, 1] * F[:, 2, 2] - F[:, 1, 2] * F[:, 2, 1])
        - F[:, 0, 1] * (F[:, 1, 0] * F[:, 2, 2] - F[:, 1, 2] * F[:, 2, 0])
        + F[:, 0, 2] * (F[:, 1, 0] * F[:, 2, 1] - F[:, 1, 1] * F[:, 2, 0])
    )


def _invariants(c: np.ndarray):
    c11, c22, c33, c12, c23, c13 = c.T
    i1 = c11 + c22 + c33
    i2 = c11 * c22 + c22 * c33 + c11 * c33 - c12**2 - c23**2 - c13**2
    cof = np.column_stack(
        [
            c22 * c33 - c23**2,
            c11 * c33 - c13**2,
            c11 * c22 - c12**2,
            c13 * c23 - c12 * c33,
            c12 * c13 - c11 * c23,
            c12 * c23 - c13 * c22,
        ]
    )
    i3 = c11 * cof[:, 0] + c12 * cof[:, 3] + c13 * cof[:, 5]
    return i1, i2, i3, cof / i3[:, None]


def _outer(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[:, :, None] * b[:, None, :]


_IK = (3 * IV[:, None] + IV[None, :]).ravel()
_JL = (3 * JV[:, None] + JV[None, :]).ravel()
_IL = (3 * IV[:, None] + JV[None, :]).ravel()
_JK = (3 * JV[:, None] + IV[None, :]).ravel()


def _odot(a: np.ndarray) -> np.ndarray:
    """(a odot a)_IJKL = (a_IK a_JL + a_IL a_JK) / 2 in Voigt form, shape (P, 6, 6)."""
    t = tensor(a).reshape(-1, 9)
    out = t[:, _IK] * t[:, _JL] + t[:, _IL] * t[:, _JK]
    return 0.5 * out.reshape(-1, 6, 6)


def isochoric_mooney_rivlin(
    C: np.ndarray, c10: np.ndarray, c01: np.ndarray, *, tangent: bool = True
) -> tuple[np.ndarray, np.ndarray | None]:
    """Isochoric Mooney-Rivlin energy W = c10 (I1bar - 3) + c01 (I2bar - 3).

    Args:
        C: right Cauchy-Green tensor, shape (P, 6).
        c10: constant [Pa], shape (P,).
        c01: constant [Pa], shape (P,).
        tangent: also return D (else None).

    Returns:
        (S, D) with shapes (P, 6) and (P, 6, 6).
    """
    i1, i2, i3, cinv = _invariants(C)
    w1 = c10 * i3 ** (-1 / 3)
    w2 = c01 * i3 ** (-2 / 3)
    w3 = -c10 * i1 * i3 ** (-4 / 3) / 3 - 2 * c01 * i2 * i3 ** (-5 / 3) / 3
    w13 = -c10 * i3 ** (-4 / 3) / 3
    w23 = -2 * c01 * i3 ** (-5 / 3) / 3
    w33 = 4 * c10 * i1 * i3 ** (-7 / 3) / 9 + 10 * c01 * i2 * i3 ** (-8 / 3) / 9
    d2 = i1[:, None] * I6 - C
    d3 = i3[:, None] * cinv
    s = 2 * (w1[:, None] * I6 + w2[:, None] * d2 + w3[:, None] * d3)
    if not tangent:
        return s, None
    v = w13[:, None] * I6 + w23[:, None] * d2 + 0.5 * w33[:, None] * d3
    m = _outer(v, d3)
    cc = m + m.transpose(0, 2, 1)
    cc += w2[:, None, None] * (np.outer(I6, I6) - II6)
    cc += (w3 * i3)[:, None, None] * (_outer(cinv, cinv) - _odot(cinv))
    return s, 4 * cc


def fibre_stretch(C: np.ndarray, a0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Structural tensor and fibre stretch.

    Args:
        C: right Cauchy-Green tensor, shape (P, 6).
        a0: unit fibre direction in the reference configuration, shape (P, 3).

    Returns:
        (A, lambda): A = a0 a0 in Voigt form (P, 6) and lambda = sqrt(a0 . C a0) (P,).
    """
    aa = a0[:, IV] * a0[:, JV]
    i4 = np.einsum("pv,pv->p", aa * (1.0 + (np.arange(6) >= 3)), C)
    return aa, np.sqrt(i4)


def _fibre_from_nominal(
    aa: np.ndarray, lam: np.ndarray, p: np.ndarray, dp: np.ndarray, tangent: bool = True
) -> tuple[np.ndarray, np.ndarray | None]:
    """S and D of a fibre energy W(lambda) from its nominal stress P = dW/dlambda and dP/dlambda.

    dW/dI4 = P / (2 lambda), d2W/dI4^2 = (lambda dP - P) / (4 lambda^3); S = 2 dW/dI4 A and
    D = 4 d2W/dI4^2 A x A.
    """
    dw = 0.5 * p / lam
    if not tangent:
        return 2 * dw[:, None] * aa, None
    d2w = 0.25 * (lam * dp - p) / lam**3
    return 2 * dw[:, None] * aa, 4 * d2w[:, None, None] * _outer(aa, aa)


def fibre_tension(
    C: np.ndarray, a0: np.ndarray, stiffness: np.ndarray, *, tangent: bool = True
) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """Tension-only linear fibre (rebar) smeared over the volume.

    Energy per reference volume W = k/2 (lambda - 1)^2 for lambda > 1, else 0, where
    lambda = sqrt(a0 . C a0) is the fibre stretch and k = (rebar volume fraction) x E_fibre.

    Args:
        C: right Cauchy-Green tensor, shape (P, 6).
        a0: unit fibre direction in the reference configuration, shape (P, 3).
        stiffness: k [Pa], shape (P,).
        tangent: also return D (else None).

    Returns:
        (S, D, stretch) with shapes (P, 6), (P, 6, 6), (P,).
    """
    aa, lam = fibre_stretch(C, a0)
    taut = lam > 1.0
    p = np.where(taut, stiffness * (lam - 1.0), 0.0)
    dp = np.where(taut, stiffness, 0.0)
    s, d = _fibre_from_nominal(aa, lam, p, dp, tangent)
    return s, d, lam


@dataclasses.dataclass(frozen=True)
class FibreCurve:
    """A tabulated tension-only fibre law sigma(eps) as a C1 monotone cubic Hermite spline.

    sigma is the nominal (first Piola-Kirchhoff) fibre stress, eps = lambda - 1 the engineering
    fibre strain. Zero (slack) for eps <= strain[0], the cubic Hermite spline through the knots
    with the given slopes in between, and linear with the end slope beyond strain[-1]. C1 if
    stress[0] = slope[0] = 0 (checked by :func:`pchip_curve`).

    Attributes:
        strain: knot strains, strictly increasing, >= 0, shape (n,) [-].
        stress: knot stresses, non-decreasing, stress[0] = 0, shape (n,) [Pa].
        slope: dsigma/deps at the knots, >= 0, shape (n,) [Pa].
    """

    strain: np.ndarray
    stress: np.ndarray
    slope: np.ndarray

    @functools.cached_property
    def spline(self) -> CubicHermiteSpline:
        """The cubic Hermite spline through the knots with their slopes."""
        return CubicHermiteSpline(self.strain, self.stress, self.slope)


def pchip_curve(strain: np.ndarray, stress: np.ndarray) -> FibreCurve:
    """The monotone (Fritsch-Carlson / PCHIP) cubic through tabulated points, slack-continuous.

    The slope at the first knot (where the fibre starts to carry load) is set to 0, so the law is
    C1 at the end of the slack region; the other slopes are scipy's PCHIP slopes, which keep the
    interpolant monotone.

    Args:
        strain: knot strains, strictly increasing, >= 0, shape (n,), n >= 2 [-].
        stress: knot stresses, non-decreasing, starting at 0, shape (n,) [Pa].

    Returns:
        The curve.

    Raises:
        ValueError: the points are not a monotone tension curve starting at zero stress.
    """
    x, y = np.asarray(strain, float), np.asarray(stress, float)
    if x.ndim != 1 or x.shape != y.shape or len(x) < 2:
        raise ValueError("expected two equal 1-D arrays of at least 2 points")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("non-finite value")
    if x[0] < 0 or np.any(y < 0):
        raise ValueError("negative strain or stress")
    if np.any(np.diff(x) <= 0):
        raise ValueError("strain not strictly increasing")
    if np.any(np.diff(y) < 0):
        raise ValueError("stress not non-decreasing (monotone)")
    if y[0] != 0:
        raise ValueError("expected zero stress at the first (slack-end) point")
    m = PchipInterpolator(x, y).derivative()(x)
    m[0] = 0.0
    return FibreCurve(x, y, np.maximum(m, 0.0))


def curve_stress(eps: np.ndarray, curve: FibreCurve) -> tuple[np.ndarray, np.ndarray]:
    """Nominal stress and tangent of a tabulated fibre law.

    Args:
        eps: fibre strain lambda - 1, shape (P,) [-].
        curve: the law.

    Returns:
        (sigma, dsigma/deps), both shape (P,) [Pa].
    """
    x, y, m = curve.strain, curve.stress, curve.slope
    inside = np.clip(eps, x[0], x[-1])
    s, ds = curve.spline(inside), curve.spline(inside, 1)
    above = eps > x[-1]
    s = np.where(above, y[-1] + m[-1] * (eps - x[-1]), s)
    ds = np.where(above, m[-1], ds)
    slack = eps <= x[0]
    return np.where(slack, 0.0, s), np.where(slack, 0.0, ds)


def tabulated_fibre_tension(
    C: np.ndarray,
    a0: np.ndarray,
    scale: np.ndarray,
    curve: np.ndarray,
    curves: tuple[FibreCurve, ...],
    *,
    tangent: bool = True,
) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """Tension-only fibres with tabulated stress-strain laws, smeared over the volume.

    Nominal smeared stress dW/dlambda = scale x sigma_c(lambda - 1) with the law c = curve[p] of
    every point; scale = (fibre volume fraction) x (radial stiffness factor).

    Args:
        C: right Cauchy-Green tensor, shape (P, 6).
        a0: unit fibre direction in the reference configuration, shape (P, 3).
        scale: smeared fraction [-], shape (P,) (0 = no fibre).
        curve: index into ``curves`` of every point, shape (P,) (negative = no fibre).
        curves: the laws.
        tangent: also return D (else None).

    Returns:
        (S, D, stretch) with shapes (P, 6), (P, 6, 6), (P,).
    """
    aa, lam = fibre_stretch(C, a0)
    p, dp = np.zeros(len(lam)), np.zeros(len(lam))
    for c, law in enumerate(curves):
        sel = np.flatnonzero(curve == c)
        if len(sel):
            sig, dsig = curve_stress(lam[sel] - 1.0, law)
            p[sel], dp[sel] = scale[sel] * sig, scale[sel] * dsig
    s, d = _fibre_from_nominal(aa, lam, p, dp, tangent)
    return s, d, lam


def volume_derivatives(
    C: np.ndarray, *, tangent: bool = True
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """J = sqrt(det C), 2 dJ/dC = J C^-1 (P, 6) and 4 d2J/dC2 = J (Ci x Ci - 2 Ci o Ci).

    The second derivative is None with ``tangent`` False.
    """
    _, _, i3, cinv = _invariants(C)
    j = np.sqrt(i3)
    dj = j[:, None] * cinv
    if not tangent:
        return j, dj, None
    return j, dj, j[:, None, None] * (_outer(cinv, cinv) - 2 * _odot(cinv))
