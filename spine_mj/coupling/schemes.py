"""How often the FE disc is solved: every integrator stage, or far less with a predictor.

A scheme serves one FE disc. ``predict(q, t)`` is called at every force evaluation (all RK4
stages) and must not change the FE history; ``accept(q, t)`` is called once per accepted step
and decides whether to solve and commit. ``t`` is the simulation time [s]; the FE time step of a
solve is the time since the last committed solve.

* ``EveryStage``: the reference; solves at every stage and at every accepted step.
* ``Regression``: the paper's method; a weighted linear regression of recent FE outputs against
  the prescribed motion, re-solved when the motion leaves the neighbourhood of the samples.
* ``Tangent``: first-order prediction from the FE's consistent 6x6 tangent about the last solve,
  plus the viscoelastic relaxation of the wrench since that solve (from the FE's history), with
  an error indicator (scaled motion since the solve, plus a periodic check solve whose
  prediction error adapts the motion tolerance).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Protocol

import numpy as np


class Solution(Protocol):
    """What a scheme needs of an FE solution."""

    wrench: np.ndarray
    tangent: np.ndarray | None


class DiscSolver(Protocol):
    """What a scheme needs of an FE disc (``spine_mj.fe.disc.Disc`` provides it)."""

    def solve_motion(self, q: np.ndarray, dt: float | None = None, *, tangent: bool = True):
        """Equilibrium at motion q (6,), without changing the FE history."""

    def commit(self, sol) -> None:
        """Accepts a solution: updates the history and the next initial guess."""


WRENCH_FLOOR_N = 1e-3
"""The smallest wrench a prediction error is relative to [N; moments over the scale's arm]."""

TIME_TIE_S = 1e-12
"""A check interval counts as passed within this [s]: the interval is often a whole number of
steps, and a tie must not be decided by the round-off of the time or of the interval (the
compiled and the numpy prediction differ in the last bits, which would flip it)."""


@dataclasses.dataclass
class Counters:
    """FE solves, first-order extrapolations of the FE state and all FE wall time of a disc [s]."""

    solves: int = 0
    extrapolations: int = 0
    wall_s: float = 0.0


@dataclasses.dataclass(frozen=True)
class MotionScale:
    """Size of a motion change for the error indicators: translation [m] and rotation [rad]."""

    translation_m: float = 2e-5
    rotation_rad: float = 2e-3

    def norm(self, dq: np.ndarray) -> float:
        """Largest scaled component of a motion change dq (6,)."""
        t = np.abs(dq[:3]).max() / self.translation_m
        r = np.abs(dq[3:]).max() / self.rotation_rad
        return float(max(t, r))

    def wrench_error(self, predicted: np.ndarray, solved: np.ndarray, previous: np.ndarray):
        """Relative error of a predicted wrench, moments divided by the length t/r of the scale.

        Relative to the larger of the solved and the previous wrench, so that a wrench near zero
        (a moment under a pure axial load) does not read as a large error, and to at least
        :data:`WRENCH_FLOOR_N`: at rest the wrenches are round-off (1e-10 N) and their relative
        error would be noise, steering the checks by the last bits of the motion.
        """
        arm = self.translation_m / self.rotation_rad
        flat = lambda w: np.concatenate([w[:3], w[3:] / arm])  # noqa: E731
        size = max(np.linalg.norm(flat(solved)), np.linalg.norm(flat(previous)), WRENCH_FLOOR_N)
        return float(np.linalg.norm(flat(predicted) - flat(solved)) / size)


class Scheme:
    """Common state: the disc, the last committed solution and the counters."""

    name = "scheme"

    def __init__(self, disc: DiscSolver, *, tangent: bool = False):
        self.disc = disc
        self.counters = Counters()
        state = getattr(disc, "state", None)  # zero motion, or a prestressed disc's rest
        self.q_ref = np.zeros(6) if state is None else np.array(state.q, dtype=float)
        self.t_ref = 0.0
        self.solution = self._solve(self.q_ref, None, tangent=tangent)
        self.disc.commit(self.solution)

    def _solve(self, q: np.ndarray, dt: float | None, *, tangent: bool):
        """One FE solve; ``dt`` None or <= 0 is quasi-static."""
        start = time.perf_counter()
        sol = self.disc.solve_motion(q, dt if dt is None or dt > 0 else None, tangent=tangent)
        self.counters.solves += 1
        self.counters.wall_s += time.perf_counter() - start
        return sol

    def _commit(self, q: np.ndarray, t: float, sol) -> None:
        self.disc.commit(sol)
        self.q_ref, self.t_ref, self.solution = q.copy(), t, sol

    def _at_solve(self, q: np.ndarray, t: float) -> bool:
        """Whether (q, t) is the last committed solve itself."""
        return t <= self.t_ref and np.array_equal(q, self.q_ref)

    @property
    def wrench(self) -> np.ndarray:
        """Wrench of the last committed solution (6,)."""
        return self.solution.wrench

    def predict(self, q: np.ndarray, t: float) -> np.ndarray:
        """The wrench (6,) at motion q and time t."""
        raise NotImplementedError

    checks_together = False
    """Whether the discs of a run solve together: when one disc's scheme is due, every disc
    solves (:meth:`spine_mj.coupling.fe_discs.FeDiscs.commit`), so that the solves run
    concurrently."""

    def due(self, q: np.ndarray, t: float) -> bool:
        """Whether :meth:`accept` at (q, t) solves (without ``force``); this default always."""
        return True

    def accept(self, q: np.ndarray, t: float, *, force: bool = False) -> None:
        """Called once per accepted step, at motion q and time t.

        ``force`` asks for a solve (so that stresses are current at a record time).
        """
        raise NotImplementedError

    def current(self, q: np.ndarray, t: float):
        """Accepts the step at (q, t) and returns the FE solution that describes it.

        Used at record times, so that recorded stresses belong to the recorded state; this
        default solves there.
        """
        self.accept(q, t, force=True)
        return self.solution


class EveryStage(Scheme):
    """Solve the FE at every force evaluation and at every accepted step (the reference)."""

    name = "every-stage"

    def predict(self, q, t):  # noqa: D102
        if self._at_solve(q, t):
            return self.solution.wrench
        return self._solve(q, t - self.t_ref, tangent=False).wrench

    def accept(self, q, t, *, force=False):  # noqa: D102
        self._commit(q, t, self._solve(q, t - self.t_ref, tangent=False))


class Tangent(Scheme):
    """W(q, t) = W_ref + K_eff (q - q_ref) + relaxation; re-solve when the scaled motion reaches 1.

    K_eff = K_ref + c/2 (K_ref - K_prev) adds the curvature seen between the last two solves:
    with D = q_ref - q_prev, the change of tangent is the second derivative of the wrench along
    D, so for a motion dq = c D the prediction is exact to second order (c = <D, dq> / <D, D>
    in the initial motion scale, within -2 .. 2; c = -1 returns the previous wrench of a
    quadratic response exactly). The FE state at records follows the same correction of the
    sensitivity du/dq.

    The relaxation term is the wrench the FE's Prony history releases while the slave is held,
    sum_i rate_i tau_i (1 - exp(-(t - t_ref) / tau_i)) (``Disc.relaxation_rate``): without it
    the prediction error of a viscoelastic disc grows with the time since the solve.

    A check solve also happens when the check interval has passed since the last solve; its
    relative prediction error tunes both the motion scale and the check interval (step-size
    control towards ``target_error``, see ``_adapt``), the interval starting at
    ``first_check_s`` and bounded by ``check_every_s``. A tension-only fibre network
    has no single tangent at rest, so the first predictions are checked early.
    """

    name = "tangent"

    def __init__(
        self,
        disc: DiscSolver,
        *,
        scale: MotionScale = MotionScale(),  # noqa: B008
        check_every_s: float = 2e-2,
        first_check_s: float = 2.5e-4,
        target_error: float = 1.5e-3,
    ):
        super().__init__(disc, tangent=True)
        self.rates = self._rates()
        self.scale, self.initial_scale = scale, scale
        self.check_every_s, self.target_error = check_every_s, target_error
        self.interval = min(first_check_s, check_every_s)
        self.errors: list[float] = []
        self.previous = None
        """The solve before the last one, or None."""
        self._weight = 1.0 / np.repeat([scale.translation_m, scale.rotation_rad], 3)
        self._direction: np.ndarray | None = None  # w D / <w D, w D>, or None

    def _commit(self, q, t, sol) -> None:
        d = (q - self.q_ref) * self._weight
        dd = float(d @ d)  # < 1e-6: the two solves at (nearly) the same motion, no curvature
        self._direction = d / dd if dd >= 1e-6 else None
        self.previous = self.solution
        super()._commit(q, t, sol)
        self.rates = self._rates()

    def _effective(self, dq: np.ndarray, name: str) -> np.ndarray | None:
        """The solution's ``tangent`` or ``sensitivity`` corrected for curvature.

        It is taken plus c/2 times its change since the previous solve, c the multiple of the
        last solve-to-solve motion D that dq repeats.
        """
        current = getattr(self.solution, name, None)
        old = getattr(self.previous, name, None)
        if self._direction is None or old is None or current is None:
            return current
        half_c = 0.5 * float(np.clip(self._direction @ (dq * self._weight), -2.0, 2.0))
        return current + half_c * (current - old)

    def _rates(self) -> np.ndarray:
        """Relaxation rates (terms, 6) of the committed solution (none without a Prony series)."""
        rate = getattr(self.disc, "relaxation_rate", None)
        if rate is None:
            return np.zeros((0, 6))
        start = time.perf_counter()
        out = rate(self.solution)
        self.counters.wall_s += time.perf_counter() - start
        return out

    def predict(self, q, t):  # noqa: D102
        dq = q - self.q_ref
        w = self.solution.wrench + self._effective(dq, "tangent") @ dq
        if len(self.rates) and t > self.t_ref:
            tau = self.disc.prony.tau
            w = w + (tau * -np.expm1(-(t - self.t_ref) / tau)) @ self.rates
        return w

    checks_together = True

    def due(self, q, t):  # noqa: D102
        waited = t - self.t_ref >= self.interval - TIME_TIE_S
        return waited or self.scale.norm(q - self.q_ref) >= 1.0

    def accept(self, q, t, *, force=False):  # noqa: D102
        if not (force and t > self.t_ref) and not self.due(q, t):
            return
        predicted = self.predict(q, t)
        sol = self._solve(q, t - self.t_ref, tangent=True)
        err = self.scale.wrench_error(predicted, sol.wrench, self.solution.wrench)
        self.errors.append(float(err))
        self._adapt(err)
        self._commit(q, t, sol)

    def current(self, q, t):
        """Accepts the step, then extrapolates the last solve to (q, t) to first order.

        The FE state (displacements, stresses) follows the same first-order prediction as the
        wrench, at the cost of one element evaluation instead of a solve. Only a record at the
        last solve itself (same time and motion) returns that solve: a solve a few microns
        away is stale, since the peak stress of a thin cervical disc changes by several percent
        over 0.2 ms of its early transient.
        """
        self.accept(q, t)
        if self._at_solve(q, t):
            return self.solution
        start = time.perf_counter()
        sens = self._effective(q - self.q_ref, "sensitivity")
        out = self.disc.extrapolate(
            self.solution, q, t - self.t_ref, wrench=self.predict(q, t), sensitivity=sens
        )
        self.counters.extrapolations += 1
        self.counters.wall_s += time.perf_counter() - start
        return out

    def _adapt(self, err: float) -> None:
        """Step-size control of the motion scale and check interval from a prediction error.

        The error of a first-order prediction grows about quadratically with the motion, so
        both are scaled by 0.8 sqrt(target / error), within x0.5 .. x2 per check; the scale
        stays within 1e-3 .. 16 times its initial value.
        """
        factor = float(np.clip(0.8 * np.sqrt(self.target_error / max(err, 1e-12)), 0.5, 2.0))
        self.interval = float(np.clip(self.interval * factor, 1e-5, self.check_every_s))
        init = self.initial_scale
        t = np.clip(
            self.scale.translation_m * factor, 1e-3 * init.translation_m, 16 * init.translation_m
        )
        r = np.clip(
            self.scale.rotation_rad * factor, 1e-3 * init.rotation_rad, 16 * init.rotation_rad
        )
        self.scale = MotionScale(float(t), float(r))


class Regression(Scheme):
    """The paper's efficiency method: weighted linear regression of recent FE outputs.

    The last ``samples`` committed solves (q_i, W_i) are fitted by W ~ a + B (q - q_last) with
    weights 1 / (d_i + 0.1), d_i the scaled distance of q_i from q (minimum-norm least squares
    while fewer than seven samples span the six motion directions). A new solve is made when the
    motion is farther than 1 (scaled) from every sample, or every ``check_every_s``.
    """

    name = "regression"

    def __init__(
        self,
        disc: DiscSolver,
        *,
        scale: MotionScale = MotionScale(),  # noqa: B008
        samples: int = 12,
        check_every_s: float = 2e-3,
    ):
        super().__init__(disc, tangent=False)
        self.scale, self.capacity, self.check_every_s = scale, samples, check_every_s
        self.qs: list[np.ndarray] = [self.q_ref.copy()]
        self.ws: list[np.ndarray] = [self.solution.wrench.copy()]

    def _distances(self, q: np.ndarray) -> np.ndarray:
        return np.array([self.scale.norm(q - qi) for qi in self.qs])

    def predict(self, q, t):  # noqa: D102
        d = self._distances(q)
        if len(self.qs) < 2:
            return self.ws[0]
        q0 = self.qs[-1]
        x = np.hstack([np.ones((len(self.qs), 1)), np.array(self.qs) - q0])
        w = 1.0 / (d + 0.1)
        coef, *_ = np.linalg.lstsq(x * w[:, None], np.array(self.ws) * w[:, None], rcond=None)
        return np.concatenate([[1.0], q - q0]) @ coef

    def due(self, q, t):  # noqa: D102
        return self._distances(q).min() >= 1.0 or t - self.t_ref >= self.check_every_s

    def accept(self, q, t, *, force=False):  # noqa: D102
        if not (force and t > self.t_ref) and not self.due(q, t):
            return
        sol = self._solve(q, t - self.t_ref, tangent=False)
        self._commit(q, t, sol)
        self.qs.append(q.copy())
        self.ws.append(sol.wrench.copy())
        del self.qs[: -self.capacity], self.ws[: -self.capacity]


SCHEMES = {"every-stage": EveryStage, "regression": Regression, "tangent": Tangent}
"""Scheme classes by the name of ``--coupling``."""
