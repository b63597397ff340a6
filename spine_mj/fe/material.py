"""Hyperelastic laws in the reference (total Lagrangian) form: pure vectorised functions.

Symmetric tensors are Voigt 6-vectors of tensor components in the order (11, 22, 33, 12, 23, 13);
material tangents D = dS/dE = 4 d2W/dC2 are (6, 6) matrices acting on the engineering strain
(shear components doubled). Every function works on P material points at once: C is the right
Cauchy-Green tensor (P, 6), S the second Piola-Kirchhoff stress [Pa] (P, 6), D [Pa] (P, 6, 6).
"""

import numpy as np

IV = np.array([0, 1, 2, 0, 1, 0])
JV = np.array([0, 1, 2, 1, 2, 2])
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
    """C = F^T F as (P, 6) from F (P, 3, 3)."""
    return np.einsum("pki,pkj->pij", F, F)[:, IV, JV]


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
    C: np.ndarray, c10: np.ndarray, c01: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Isochoric Mooney-Rivlin energy W = c10 (I1bar - 3) + c01 (I2bar - 3).

    Args:
        C: right Cauchy-Green tensor, shape (P, 6).
        c10: constant [Pa], shape (P,).
        c01: constant [Pa], shape (P,).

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
    v = w13[:, None] * I6 + w23[:, None] * d2 + 0.5 * w33[:, None] * d3
    m = _outer(v, d3)
    cc = m + m.transpose(0, 2, 1)
    cc += w2[:, None, None] * (np.outer(I6, I6) - II6)
    cc += (w3 * i3)[:, None, None] * (_outer(cinv, cinv) - _odot(cinv))
    return s, 4 * cc


def fibre_tension(
    C: np.ndarray, a0: np.ndarray, stiffness: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tension-only linear fibre (rebar) smeared over the volume.

    Energy per reference volume W = k/2 (lambda - 1)^2 for lambda > 1, else 0, where
    lambda = sqrt(a0 . C a0) is the fibre stretch and k = (rebar volume fraction) x E_fibre.

    Args:
        C: right Cauchy-Green tensor, shape (P, 6).
        a0: unit fibre direction in the reference configuration, shape (P, 3).
        stiffness: k [Pa], shape (P,).

    Returns:
        (S, D, stretch) with shapes (P, 6), (P, 6, 6), (P,).
    """
    aa = a0[:, IV] * a0[:, JV]
    i4 = np.einsum("pv,pv->p", aa * (1.0 + (np.arange(6) >= 3)), C)
    lam = np.sqrt(i4)
    taut = lam > 1.0
    dw = np.where(taut, 0.5 * stiffness * (1.0 - 1.0 / lam), 0.0)
    d2w = np.where(taut, 0.25 * stiffness / lam**3, 0.0)
    return 2 * dw[:, None] * aa, 4 * d2w[:, None, None] * _outer(aa, aa), lam


def volume_derivatives(C: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """J = sqrt(det C), 2 dJ/dC = J C^-1 (P, 6) and 4 d2J/dC2 = J (Ci x Ci - 2 Ci o Ci)."""
    _, _, i3, cinv = _invariants(C)
    j = np.sqrt(i3)
    dj = j[:, None] * cinv
    return j, dj, j[:, None, None] * (_outer(cinv, cinv) - 2 * _odot(cinv))
