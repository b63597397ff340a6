"""Compiled FE kernels (numba): the Mooney-Rivlin law, the Cauchy stress and the element pass.

The element's most expensive law (:func:`spine_mj.fe.material.isochoric_mooney_rivlin`), the
stress output (:func:`spine_mj.fe.stress.cauchy`) and the whole hex8 element pass
(:func:`spine_mj.fe.element.evaluate`: the Mooney-Rivlin matrix, the linear and tabulated
tension-only fibres, the mean dilatation; forces, tangents and Gauss-point fields) as loops over
the material points and elements. The numpy functions stay the laws and the tested reference:
these kernels evaluate the same formulas point by point, without the (P, 6, 24), (P, 6, 6) and
(P, 3, 3) temporaries, and are held equal to them within 1e-12 of every output's largest value
(``tests/fe/test_compiled.py``, ``tests/fe/test_compiled_element.py``). ``SPINE_MJ_NATIVE=0``
selects the numpy functions. The kernels share one module because numba's disk cache notices a
change only in the file of the function it compiled, not in a function it calls from another.
"""

from __future__ import annotations

import dataclasses
import os

import numpy as np
from numba import njit

from spine_mj.fe import material

_IV = np.array([0, 1, 2, 0, 1, 0])
_JV = np.array([0, 1, 2, 1, 2, 2])
_I6 = np.array([1.0, 1.0, 1.0, 0.0, 0.0, 0.0])
_II6 = np.array([1.0, 1.0, 1.0, 0.5, 0.5, 0.5])


@njit(cache=True, inline="always")
def _mooney_rivlin_point(c, a10, a01, tangent, s, d, work, t):
    """S (6,) and, with ``tangent``, D (6, 6) of one point into ``s`` and ``d``; returns I3.

    c: C in Voigt form (6,); a10, a01: the constants [Pa]; work (5, 6) and t (3, 3): scratch
    (rows of work: the cofactors, C^-1, I1 I - C, I3 C^-1 and the tangent's vector; indexed, not
    sliced, which would cost a view per point). C^-1 stays in work[1] for the caller.
    """
    c11, c22, c33, c12, c23, c13 = c[0], c[1], c[2], c[3], c[4], c[5]
    i1 = c11 + c22 + c33
    i2 = c11 * c22 + c22 * c33 + c11 * c33 - c12**2 - c23**2 - c13**2
    work[0, 0] = c22 * c33 - c23**2
    work[0, 1] = c11 * c33 - c13**2
    work[0, 2] = c11 * c22 - c12**2
    work[0, 3] = c13 * c23 - c12 * c33
    work[0, 4] = c12 * c13 - c11 * c23
    work[0, 5] = c12 * c23 - c13 * c22
    i3 = c11 * work[0, 0] + c12 * work[0, 3] + c13 * work[0, 5]
    r1 = i3 ** (-1 / 3)  # one power: i3^(-n/3) = r1^n
    r2 = r1 * r1
    r4 = r2 * r2
    w1 = a10 * r1
    w2 = a01 * r2
    w3 = -a10 * i1 * r4 / 3 - 2 * a01 * i2 * (r4 * r1) / 3
    for k in range(6):
        work[1, k] = work[0, k] / i3
        work[2, k] = i1 * _I6[k] - c[k]
        work[3, k] = i3 * work[1, k]
        s[k] = 2 * (w1 * _I6[k] + w2 * work[2, k] + w3 * work[3, k])
    if not tangent:
        return i3
    w13 = -a10 * r4 / 3
    w23 = -2 * a01 * (r4 * r1) / 3
    w33 = 4 * a10 * i1 * (r4 * r2 * r1) / 9 + 10 * a01 * i2 * (r4 * r4) / 9
    for k in range(6):
        work[4, k] = w13 * _I6[k] + w23 * work[2, k] + 0.5 * w33 * work[3, k]
    t[0, 0], t[1, 1], t[2, 2] = work[1, 0], work[1, 1], work[1, 2]
    t[0, 1] = t[1, 0] = work[1, 3]
    t[1, 2] = t[2, 1] = work[1, 4]
    t[0, 2] = t[2, 0] = work[1, 5]
    w3i3 = w3 * i3
    for a in range(6):
        for b in range(6):
            cc = work[4, a] * work[3, b] + work[4, b] * work[3, a]
            cc += w2 * (_I6[a] * _I6[b] - (_II6[a] if a == b else 0.0))
            i, j, k, m = _IV[a], _JV[a], _IV[b], _JV[b]
            odot = t[i, k] * t[j, m] + t[i, m] * t[j, k]
            cc += w3i3 * (work[1, a] * work[1, b] - 0.5 * odot)
            d[a, b] = 4 * cc
    return i3


@njit(cache=True, nogil=True)
def _kernel(c, c10, c01, tangent, s, d):
    """S (P, 6) and, with ``tangent``, D (P, 6, 6) into ``s`` and ``d`` (see the module)."""
    work = np.empty((5, 6))
    t = np.empty((3, 3))
    scratch = np.empty((6, 6))
    for p in range(c.shape[0]):
        _mooney_rivlin_point(
            c[p], c10[p], c01[p], tangent, s[p], d[p] if tangent else scratch, work, t
        )


def enabled() -> bool:
    """Whether the compiled kernels are used (``SPINE_MJ_NATIVE`` is not ``0``)."""
    return os.environ.get("SPINE_MJ_NATIVE", "1") != "0"


def mooney_rivlin(
    C: np.ndarray, c10: np.ndarray, c01: np.ndarray, *, tangent: bool = True
) -> tuple[np.ndarray, np.ndarray | None]:
    """:func:`spine_mj.fe.material.isochoric_mooney_rivlin`, compiled unless ``SPINE_MJ_NATIVE=0``.

    Args and returns as there: C (P, 6), c10 and c01 (P,) [Pa]; S (P, 6) and D (P, 6, 6) or None.
    """
    if not enabled():
        return material.isochoric_mooney_rivlin(C, c10, c01, tangent=tangent)
    c = np.ascontiguousarray(C, dtype=float)
    s = np.empty_like(c)
    d = np.empty((len(c), 6, 6)) if tangent else np.empty((0, 6, 6))
    _kernel(
        c, np.ascontiguousarray(c10, dtype=float), np.ascontiguousarray(c01, dtype=float),
        tangent, s, d,
    )  # fmt: skip
    return s, (d if tangent else None)


@njit(cache=True, nogil=True)
def _cauchy(f, s, pressure, out):
    """The Cauchy stress F S F^T / J + U' I at every point: F (P, 3, 3), S (P, 6), U' (P,)."""
    t = np.empty((3, 3))
    fs = np.empty((3, 3))
    for p in range(f.shape[0]):
        t[0, 0], t[1, 1], t[2, 2] = s[p, 0], s[p, 1], s[p, 2]
        t[0, 1] = t[1, 0] = s[p, 3]
        t[1, 2] = t[2, 1] = s[p, 4]
        t[0, 2] = t[2, 0] = s[p, 5]
        j = (
            f[p, 0, 0] * (f[p, 1, 1] * f[p, 2, 2] - f[p, 1, 2] * f[p, 2, 1])
            - f[p, 0, 1] * (f[p, 1, 0] * f[p, 2, 2] - f[p, 1, 2] * f[p, 2, 0])
            + f[p, 0, 2] * (f[p, 1, 0] * f[p, 2, 1] - f[p, 1, 1] * f[p, 2, 0])
        )
        for a in range(3):
            for b in range(3):
                acc = 0.0
                for k in range(3):
                    acc += f[p, a, k] * t[k, b]
                fs[a, b] = acc
        for a in range(3):
            for b in range(3):
                acc = 0.0
                for k in range(3):
                    acc += fs[a, k] * f[p, b, k]
                out[p, a, b] = acc / j + (pressure[p] if a == b else 0.0)


def cauchy_stress(f: np.ndarray, s: np.ndarray, pressure: np.ndarray) -> np.ndarray:
    """Cauchy stress (P, 3, 3) [Pa] from F (P, 3, 3), S (P, 6) [Pa] and U'(Jbar) per point (P,).

    The compiled form of :func:`spine_mj.fe.stress.cauchy` (which calls it when enabled).
    """
    out = np.empty((len(f), 3, 3))
    _cauchy(
        np.ascontiguousarray(f, dtype=float), np.ascontiguousarray(s, dtype=float),
        np.ascontiguousarray(pressure, dtype=float), out,
    )  # fmt: skip
    return out


PASS_OK = -1
"""Status of a pass without failure; otherwise 4 x element + code (1 det F <= 0, 2 non-finite
stress, 3 non-finite internal force)."""


@dataclasses.dataclass(frozen=True)
class PackedCurves:
    """The tabulated fibre laws as arrays for the kernel, c laws of at most n knots.

    Attributes:
        knots: knot strains (c, n), padded.
        coef: the spline pieces' coefficients in powers of eps - knot, highest first, as scipy
            holds them (c, 4, n - 1).
        count: knots of each law (c,).
        end_stress: the last knot's stress (c,) [Pa].
        end_slope: the last knot's slope (c,) [Pa].
    """

    knots: np.ndarray
    coef: np.ndarray
    count: np.ndarray
    end_stress: np.ndarray
    end_slope: np.ndarray


def pack(curves) -> PackedCurves:
    """Pack the laws (:class:`spine_mj.fe.material.FibreCurve`, possibly none) for the kernel."""
    c = max(len(curves), 1)
    n = max([len(law.strain) for law in curves] + [2])
    knots, coef = np.zeros((c, n)), np.zeros((c, 4, n - 1))
    count = np.full(c, 2, dtype=np.int64)
    end_stress, end_slope = np.zeros(c), np.zeros(c)
    for i, law in enumerate(curves):
        k = len(law.strain)
        knots[i, :k], count[i] = law.strain, k
        coef[i, :, : k - 1] = law.spline.c
        end_stress[i], end_slope[i] = law.stress[-1], law.slope[-1]
    return PackedCurves(knots, coef, count, end_stress, end_slope)


@njit(cache=True, inline="always")
def _curve(eps, knots, coef, law, n, end_stress, end_slope):
    """Nominal stress and slope of law ``law`` at strain eps (as material.curve_stress)."""
    if eps <= knots[law, 0]:
        return 0.0, 0.0
    if eps > knots[law, n - 1]:
        return end_stress + end_slope * (eps - knots[law, n - 1]), end_slope
    i = 0
    while i < n - 2 and knots[law, i + 1] <= eps:
        i += 1
    h = eps - knots[law, i]
    val, slope, z = coef[law, 3, i], 0.0, 1.0
    for kp in range(1, 4):  # scipy's PPoly sums: c[3 - kp] h^kp and its derivative
        slope += coef[law, 3 - kp, i] * z * kp
        z *= h
        val += coef[law, 3 - kp, i] * z
    return val, slope


@njit(cache=True, inline="always")
def _deformation_gradient(ue, grad, e, g, f):
    """F = I + sum_a u_a (x) dN_a/dX at Gauss point g of element e into f (3, 3)."""
    for k in range(3):
        for j in range(3):
            acc = 0.0
            for a in range(8):
                acc += ue[e, a, k] * grad[e, g, a, j]
            f[k, j] = acc + (1.0 if k == j else 0.0)


@njit(cache=True, inline="always")
def _det(f):
    return (
        f[0, 0] * (f[1, 1] * f[2, 2] - f[1, 2] * f[2, 1])
        - f[0, 1] * (f[1, 0] * f[2, 2] - f[1, 2] * f[2, 0])
        + f[0, 2] * (f[1, 0] * f[2, 1] - f[1, 1] * f[2, 0])
    )


@njit(cache=True, inline="always")
def _volume_terms(i3, work, g, dj, d2j, tangent, t):
    """J = sqrt(I3) of one point (returned) and its derivatives.

    2 dJ/dC = J C^-1 goes into dj[g] and, with ``tangent``, 4 d2J/dC2 = J (Ci x Ci - 2 Ci o Ci)
    into d2j[g]; C^-1 is work[1] as :func:`_mooney_rivlin_point` leaves it, t (3, 3) scratch.
    """
    j = np.sqrt(i3)
    for k in range(6):
        dj[g, k] = j * work[1, k]
    if not tangent:
        return j
    t[0, 0], t[1, 1], t[2, 2] = work[1, 0], work[1, 1], work[1, 2]
    t[0, 1] = t[1, 0] = work[1, 3]
    t[1, 2] = t[2, 1] = work[1, 4]
    t[0, 2] = t[2, 0] = work[1, 5]
    for a in range(6):
        for b in range(6):
            p, q, r, s = _IV[a], _JV[a], _IV[b], _JV[b]
            odot = 0.5 * (t[p, r] * t[q, s] + t[p, s] * t[q, r])
            d2j[g, a, b] = j * (work[1, a] * work[1, b] - 2 * odot)
    return j


@njit(cache=True, inline="always")
def _fibre(c, a0, e, law, scale, k_lin, knots, coef, count, ends, s, d, tangent, aa):
    """Adds the tension-only fibre's S and D of one point to s (6,) and d (6, 6).

    Returns the fibre stretch; aa (6,): scratch for the structural tensor a0 a0; ends (2, c):
    the laws' last-knot stresses and slopes.
    """
    i4 = 0.0
    for v in range(6):
        aa[v] = a0[e, _IV[v]] * a0[e, _JV[v]]
        i4 += aa[v] * (2.0 if v >= 3 else 1.0) * c[v]
    lam = np.sqrt(i4)
    if law >= 0:
        sig, dsig = _curve(lam - 1.0, knots, coef, law, count[law], ends[0, law], ends[1, law])
        p, dp = scale * sig, scale * dsig
    elif lam > 1.0:
        p, dp = k_lin * (lam - 1.0), k_lin
    else:
        p, dp = 0.0, 0.0
    dw = 0.5 * p / lam
    for v in range(6):
        s[v] += 2 * dw * aa[v]
    if tangent:
        d2w = 0.25 * (lam * dp - p) / lam**3
        for v in range(6):
            for w in range(6):
                d[v, w] += 4 * d2w * aa[v] * aa[w]
    return lam


@njit(cache=True, inline="always")
def _forces(fo, e, g, sw, grad, out, row):
    """Adds B0^T sw = (F S)_kJ dN_a/dX_J of Gauss point g of element e to out[row] (24,)."""
    for k in range(3):
        pk0 = fo[e, g, k, 0] * sw[0] + fo[e, g, k, 1] * sw[3] + fo[e, g, k, 2] * sw[5]
        pk1 = fo[e, g, k, 0] * sw[3] + fo[e, g, k, 1] * sw[1] + fo[e, g, k, 2] * sw[4]
        pk2 = fo[e, g, k, 0] * sw[5] + fo[e, g, k, 1] * sw[4] + fo[e, g, k, 2] * sw[2]
        for a in range(8):
            x = pk0 * grad[e, g, a, 0] + pk1 * grad[e, g, a, 1] + pk2 * grad[e, g, a, 2]
            out[row, 3 * a + k] += x


@njit(cache=True, inline="always")
def _stiffness(fo, e, g, dw, sw, grad, b0, db, ke, row):
    """Adds B0^T D B0 w + G S G^T w x I3 of Gauss point g of element e to ke[row] (24, 24)."""
    for v in range(6):
        i, j = _IV[v], _JV[v]
        for a in range(8):
            for k in range(3):
                x = grad[e, g, a, j] * fo[e, g, k, i]
                if v >= 3:
                    x += grad[e, g, a, i] * fo[e, g, k, j]
                b0[v, 3 * a + k] = x
    for v in range(6):
        for m in range(24):
            acc = 0.0
            for w in range(6):
                acc += dw[v, w] * b0[w, m]
            db[v, m] = acc
    for m in range(24):
        for n in range(24):
            acc = 0.0
            for v in range(6):
                acc += b0[v, m] * db[v, n]
            ke[row, m, n] += acc
    for a in range(8):
        ga0, ga1, ga2 = grad[e, g, a, 0], grad[e, g, a, 1], grad[e, g, a, 2]
        t0 = ga0 * sw[0] + ga1 * sw[3] + ga2 * sw[5]
        t1 = ga0 * sw[3] + ga1 * sw[1] + ga2 * sw[4]
        t2 = ga0 * sw[5] + ga1 * sw[4] + ga2 * sw[2]
        for b in range(8):
            geo = t0 * grad[e, g, b, 0] + t1 * grad[e, g, b, 1] + t2 * grad[e, g, b, 2]
            for k in range(3):
                ke[row, 3 * a + k, 3 * b + k] += geo


@njit(cache=True, nogil=True)
def _pass(
    ue, grad, wdet, volume, c10, c01, kappa, p0, a0, curve, scale, k_lin,
    knots, coef, count, ends, alpha, s_hist, has_hist, tangent, forces,
    f_out, s_out, siso_out, lam_out, jbar_out, du_out, fe_out, ke_out,
):  # fmt: skip
    """The element pass (see :func:`element_pass`): the status, :data:`PASS_OK` or a failure.

    Works on scratch arrays and indexes the outputs (a slice would cost a view per point).
    """
    ne = ue.shape[0]
    bad_det, bad_stress, bad_force = -1, -1, -1
    f, c, aa, sl = np.empty((3, 3)), np.empty(6), np.empty(6), np.empty(6)
    work, t, dl = np.empty((5, 6)), np.empty((3, 3)), np.empty((6, 6))
    j8, dj, d2j, d = np.empty(8), np.empty((8, 6)), np.empty((8, 6, 6)), np.empty((8, 6, 6))
    sw, dwm = np.empty(6), np.empty((6, 6))
    b0, db, gv = np.empty((6, 24)), np.empty((6, 24)), np.empty((1, 24))
    for e in range(ne):
        failed = False
        for g in range(8):
            _deformation_gradient(ue, grad, e, g, f)
            for k in range(3):
                for j in range(3):
                    f_out[e, g, k, j] = f[k, j]
            if not _det(f) > 0.0:
                failed = True
                continue
            for v in range(6):
                c[v] = f[0, _IV[v]] * f[0, _JV[v]] + f[1, _IV[v]] * f[1, _JV[v]]
                c[v] += f[2, _IV[v]] * f[2, _JV[v]]
            i3 = _mooney_rivlin_point(c, c10[e], c01[e], tangent, sl, dl, work, t)
            for v in range(6):
                siso_out[e, g, v] = sl[v]
                sl[v] = alpha * sl[v] + (s_hist[e, g, v] if has_hist else 0.0)
            if tangent:
                for v in range(6):
                    for w in range(6):
                        dl[v, w] *= alpha
            law = curve[e]
            lam_out[e, g] = _fibre(
                c, a0, e, law, scale[e], k_lin[e], knots, coef, count, ends, sl, dl, tangent, aa
            )
            for v in range(6):
                s_out[e, g, v] = sl[v]
            if tangent:
                for v in range(6):
                    for w in range(6):
                        d[g, v, w] = dl[v, w]
            j8[g] = _volume_terms(i3, work, g, dj, d2j, tangent, t)
        if failed:
            if bad_det < 0:
                bad_det = e
            continue
        if bad_det >= 0:
            continue
        acc = 0.0
        for g in range(8):
            acc += wdet[e, g] * j8[g]
        jbar = acc / volume[e]
        du = kappa[e] * (jbar - 1.0) - p0[e]
        jbar_out[e], du_out[e] = jbar, du
        if not (forces or tangent):
            for g in range(8):
                for v in range(6):
                    if not np.isfinite(s_out[e, g, v]) and bad_stress < 0:
                        bad_stress = e
            continue
        for m in range(24):
            fe_out[e, m] = 0.0
        row = e if tangent else 0
        if tangent:
            for m in range(24):
                gv[0, m] = 0.0
                for n in range(24):
                    ke_out[row, m, n] = 0.0
        for g in range(8):
            w = wdet[e, g]
            for v in range(6):
                sw[v] = (s_out[e, g, v] + du * dj[g, v]) * w
            _forces(f_out, e, g, sw, grad, fe_out, e)
            if tangent:
                for v in range(6):
                    for x in range(6):
                        dwm[v, x] = (d[g, v, x] + du * d2j[g, v, x]) * w
                _stiffness(f_out, e, g, dwm, sw, grad, b0, db, ke_out, row)
                for v in range(6):
                    sw[v] = dj[g, v] * w
                _forces(f_out, e, g, sw, grad, gv, 0)
        if tangent:
            kv = kappa[e] / volume[e]
            for m in range(24):
                for n in range(24):
                    ke_out[row, m, n] += kv * gv[0, m] * gv[0, n]
        for m in range(24):
            if not np.isfinite(fe_out[e, m]) and bad_force < 0:
                bad_force = e
    if bad_det >= 0:
        return 4 * bad_det + 1
    if bad_stress >= 0:
        return 4 * bad_stress + 2
    if bad_force >= 0:
        return 4 * bad_force + 3
    return PASS_OK


def element_pass(u_e, geo, prm, packed, alpha, s_hist, tangent, forces):
    """The compiled :func:`spine_mj.fe.element.evaluate`: its outputs and a status.

    Args:
        u_e: nodal displacements [m], (e, 8, 3).
        geo: the elements' reference geometry (:class:`spine_mj.fe.element.Geometry`).
        prm: material constants (:class:`spine_mj.fe.element.Params`).
        packed: ``prm``'s tabulated fibre laws (:func:`pack`).
        alpha: viscoelastic factor on the isochoric stress and tangent.
        s_hist: history stress (e, 8, 6) [Pa] or None.
        tangent: also the element stiffness matrices.
        forces: the nodal forces (with ``tangent`` False and this False: fields only).

    Returns:
        (status, F (e, 8, 3, 3), S (e, 8, 6), S_iso (e, 8, 6), U' (e,), stretch (e, 8),
        Jbar (e,), forces (e, 24) or None, tangents (e, 24, 24) or None).
    """
    ne = len(u_e)
    f = np.empty((ne, 8, 3, 3))
    s, s_iso = np.empty((ne, 8, 6)), np.empty((ne, 8, 6))
    lam, jbar, du = np.empty((ne, 8)), np.empty(ne), np.empty(ne)
    fe = np.empty((ne if forces or tangent else 1, 24))
    ke = np.empty((ne if tangent else 1, 24, 24))
    tab = prm.tabulated
    curve = np.where(tab, prm.fibre_curve if prm.fibre_curve is not None else -1, -1)
    scale = prm.fibre_fraction * prm.fibre_scale if tab.any() else np.zeros(ne)
    k_lin = np.where(tab, 0.0, prm.fibre_k)
    hist = np.zeros((0, 8, 6)) if s_hist is None else np.ascontiguousarray(s_hist, dtype=float)
    ends = np.vstack([packed.end_stress, packed.end_slope])
    status = _pass(
        np.ascontiguousarray(u_e, dtype=float), geo.grad, geo.wdet, geo.volume,
        prm.c10, prm.c01, prm.kappa, prm.p0, np.ascontiguousarray(prm.fibre_dir, dtype=float),
        np.ascontiguousarray(curve, dtype=np.int64), np.ascontiguousarray(scale, dtype=float),
        np.ascontiguousarray(k_lin, dtype=float),
        packed.knots, packed.coef, packed.count, ends,
        float(alpha), hist, s_hist is not None, bool(tangent), bool(forces),
        f, s, s_iso, lam, jbar, du, fe, ke,
    )  # fmt: skip
    return (
        status, f, s, s_iso, du, lam, jbar,
        fe if forces or tangent else None, ke if tangent else None,
    )  # fmt: skip
