"""Prony-series viscoelasticity of the isochoric (deviatoric) matrix stress.

The tabulated hyperelastic constants are the long-term (equilibrium) response S_inf. The stress
is S = S_inf + sum_i H_i with dH_i/dt = r_i dS_inf/dt - H_i / tau_i (relaxation function
1 + sum_i r_i exp(-t / tau_i)). Over a step dt, with e_i = exp(-dt/tau_i) and
g_i = tau_i (1 - e_i) / dt (exact for S_inf linear in time):

    H_i(n+1) = e_i H_i(n) + r_i g_i (S_inf(n+1) - S_inf(n))

so S(n+1) = alpha S_inf(n+1) + S_hist with alpha = 1 + sum r_i g_i and
S_hist = sum_i (e_i H_i(n) - r_i g_i S_inf(n)). ``dt = None`` is the quasi-static limit
dt -> infinity: alpha = 1 and no history stress.
"""

import dataclasses

import numpy as np

from spine_mj.errors import InputError


@dataclasses.dataclass(frozen=True)
class Prony:
    """Relaxation terms: ratio r_i of the instantaneous extra stiffness (-) and time tau_i [s]."""

    ratio: np.ndarray
    tau: np.ndarray

    def __post_init__(self):
        r, t = np.atleast_1d(self.ratio), np.atleast_1d(self.tau)
        if r.shape != t.shape or np.any(r < 0) or np.any(t <= 0):
            raise InputError(f"Prony series ratio={r}, tau={t}: expected ratio >= 0, tau > 0")


NONE = Prony(np.zeros(0), np.zeros(0))
"""No viscoelasticity."""


def coefficients(prony: Prony, dt: float | None) -> tuple[float, np.ndarray, np.ndarray]:
    """(alpha, e_i, r_i g_i) of the step; dt None is the quasi-static (relaxed) limit."""
    if dt is not None and not dt > 0:
        raise InputError(f"dt = {dt!r}: expected a positive time step [s] or None")
    if dt is None or len(prony.tau) == 0:
        z = np.zeros(len(prony.tau))
        return 1.0, z, z
    x = dt / prony.tau
    e = np.exp(-x)
    rg = prony.ratio * -np.expm1(-x) / x
    return 1.0 + float(rg.sum()), e, rg


def history_stress(
    prony: Prony, dt: float | None, h: np.ndarray, s_prev: np.ndarray
) -> np.ndarray | None:
    """S_hist [Pa], shape of s_prev, from the history h (m, ...) and the last S_inf; or None."""
    if dt is None or len(prony.tau) == 0:
        return None
    _, e, rg = coefficients(prony, dt)
    return np.tensordot(e, h, axes=1) - rg.sum() * s_prev


def update(
    prony: Prony, dt: float | None, h: np.ndarray, s_prev: np.ndarray, s_new: np.ndarray
) -> np.ndarray:
    """History H_i after an accepted step, shape (m, ...)."""
    _, e, rg = coefficients(prony, dt)
    return e.reshape(-1, *([1] * s_new.ndim)) * h + rg.reshape(-1, *([1] * s_new.ndim)) * (
        s_new - s_prev
    )
