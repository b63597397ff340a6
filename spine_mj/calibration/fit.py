"""Fit the named parameters of a region to the seed's Tables 3-5 within their sourced bounds."""

from __future__ import annotations

import csv
import dataclasses
import io
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

from spine_mj.anatomy.parameters import VALUES_FILE, Parameter, load_parameters, read_values
from spine_mj.anatomy.tables import data_path
from spine_mj.calibration.predict import predict
from spine_mj.calibration.targets import TABLES, Target, load_targets
from spine_mj.errors import InputError

DIFF_STEP = 0.02
"""Finite-difference step of the Jacobian, as a fraction of each parameter's range."""
AT_BOUND = 1e-3
"""A fitted value within this fraction of its range from a bound is reported at the bound."""


@dataclasses.dataclass(frozen=True)
class FitResult:
    """A calibration: fitted values, residuals, and each parameter against its sourced range.

    Attributes:
        region: ``cervical`` or ``lumbar``.
        parameters: the fitted parameters (bounds, start, sources).
        values: fitted value of each fitted parameter.
        targets: the targets fitted.
        start_deg: the model's rotation per target at the start values [deg].
        model_deg: the model's rotation per target at the fitted values [deg].
        evaluations: model evaluations (one rotation per target each).
        message: the optimiser's termination message.
        weights: the tables' weights in the fit (tables not named weighed 1).
    """

    region: str
    parameters: tuple[Parameter, ...]
    values: dict[str, float]
    targets: tuple[Target, ...]
    start_deg: np.ndarray
    model_deg: np.ndarray
    evaluations: int
    message: str
    weights: dict[str, float] = dataclasses.field(default_factory=dict)

    def at_bound(self, name: str) -> str | None:
        """``"lower"`` or ``"upper"`` if the fit of ``name`` ended on that bound, else None."""
        p = next(p for p in self.parameters if p.name == name)
        tol = AT_BOUND * (p.upper - p.lower)
        value = self.values[name]
        return "lower" if value - p.lower <= tol else "upper" if p.upper - value <= tol else None

    def summary(self) -> dict:
        """JSON-ready residuals per target and table, and each parameter against its range."""
        exp = np.array([t.experiment_deg for t in self.targets])
        seed = np.array([t.seed_model_deg for t in self.targets])
        tables = {}
        for table in TABLES:
            mine = np.array([t.table == table for t in self.targets])
            if mine.any():
                tables[table] = {
                    "mae_deg": float(np.abs(self.model_deg - exp)[mine].mean()),
                    "start_mae_deg": float(np.abs(self.start_deg - exp)[mine].mean()),
                    "seed_mae_deg": float(np.abs(seed - exp)[mine].mean()),
                    "weight": float(self.weights.get(table, 1.0)),
                }
        return {
            "region": self.region,
            "evaluations": self.evaluations,
            "message": self.message,
            "tables": tables,
            "parameters": {
                p.name: {
                    "value": self.values[p.name],
                    "start": p.start,
                    "lower": p.lower,
                    "upper": p.upper,
                    "at_bound": self.at_bound(p.name),
                    "source": p.source,
                }
                for p in self.parameters
            },
            "targets": {
                t.key: {
                    "model_deg": float(m),
                    "start_deg": float(s),
                    "experiment_deg": t.experiment_deg,
                    "seed_model_deg": t.seed_model_deg,
                    "residual_deg": float(m - t.experiment_deg),
                }
                for t, m, s in zip(self.targets, self.model_deg, self.start_deg)
            },
        }


def calibrate(
    region: str,
    names: Sequence[str] | None = None,
    *,
    tables: tuple[str, ...] = TABLES,
    targets: Sequence[Target] | None = None,
    max_evaluations: int = 200,
    model: Callable[[Sequence[Target], dict], np.ndarray] | None = None,
    weights: Mapping[str, float] | None = None,
) -> FitResult:
    """Bounded least squares of (model - experiment) [deg] over the named parameters.

    Each parameter is scaled to [0, 1] over its sourced range; scipy's trust-region-reflective
    method keeps it inside. Every target weighs 1 deg, or its table's weight: a residual is
    multiplied by it, so weight w counts a target as w^2 targets.

    Args:
        region: ``cervical`` or ``lumbar``.
        names: the parameters to fit (None: all of the region's); the others keep their values.
        tables: which of the seed's tables to fit.
        targets: explicit targets instead of ``tables`` (e.g. for a test).
        max_evaluations: the optimiser's budget of model evaluations.
        model: ``model(targets, parameters) -> rotations`` (default :func:`predict`).
        weights: table -> weight of its residuals (finite, > 0; tables not named weigh 1).

    Raises:
        InputError: an unknown parameter, no target in ``tables`` for the region, or a bad
            weight.
    """
    params = load_parameters(region)
    names = list(params) if names is None else list(names)
    unknown = [n for n in names if n not in params]
    if unknown:
        raise InputError(
            f"parameters: {unknown} unknown for {region}; expected some of {list(params)}"
        )
    targets = tuple(load_targets(region, tables) if targets is None else targets)
    if not targets:
        raise InputError(f"calibrate: no {region} target in {', '.join(tables)}")
    model = predict if model is None else model
    chosen = tuple(params[n] for n in names)
    lo = np.array([p.lower for p in chosen])
    span = np.array([p.upper - p.lower for p in chosen])
    exp = np.array([t.experiment_deg for t in targets])
    weight = table_weights(targets, weights)

    def values_of(x: np.ndarray) -> dict[str, float]:
        return {p.name: float(np.clip(lo[i] + x[i] * span[i], p.lower, p.upper))
                for i, p in enumerate(chosen)}  # fmt: skip

    def residual(x: np.ndarray) -> np.ndarray:
        return weight * (model(targets, values_of(x)) - exp)

    x0 = np.array([(p.start - p.lower) / s if s > 0 else 0.0 for p, s in zip(chosen, span)])
    start = residual(x0) / weight + exp
    fit = least_squares(
        residual, x0, bounds=(0.0, 1.0), diff_step=DIFF_STEP, max_nfev=max_evaluations,
        x_scale=1.0, method="trf",
    )  # fmt: skip
    values = values_of(fit.x)
    return FitResult(
        region, chosen, values, targets, start, fit.fun / weight + exp, int(fit.nfev) + 1,
        fit.message, dict(weights or {}),
    )  # fmt: skip


def table_weights(targets: Sequence[Target], weights: Mapping[str, float] | None) -> np.ndarray:
    """Each target's weight (its table's, default 1), shape (len(targets),).

    Raises:
        InputError: a weight for a table without targets, or one not finite and > 0.
    """
    weights = dict(weights or {})
    tables = {t.table for t in targets}
    for table, w in weights.items():
        if table not in tables:
            raise InputError(
                f"weight {table}={w:g}: no target of that table is fitted "
                f"(expected one of {', '.join(sorted(tables))})"
            )
        if not (np.isfinite(w) and w > 0):
            raise InputError(f"weight {table}={w:g}: expected a finite number > 0")
    return np.array([float(weights.get(t.table, 1.0)) for t in targets])


def parameters_table(
    results: Sequence[FitResult], command: str, current: Path | None = None
) -> str:
    """The values table (``model_parameters.csv``) with the fitted values of ``results``.

    Parameters that were not fitted keep their row as it is in ``current`` (default the packaged
    table) when this is called, not as the process read it at its start: two fits of different
    regions that run at the same time each keep the other's result.
    """
    fitted = {(r.region, n): (r, v) for r in results for n, v in r.values.items()}
    on_disk = read_values(current)
    rows = [("region", "parameter", "value", "source")]
    for region in ("cervical", "lumbar"):
        for name, p in load_parameters(region).items():
            if (region, name) not in fitted:
                value, source, _ = on_disk.get(region, {}).get(name, (p.value, p.provenance, ""))
                rows.append((region, name, repr(value), source))
                continue
            r, value = fitted[(region, name)]
            summary = r.summary()["tables"]
            maes = ", ".join(f"{t} MAE {s['mae_deg']:.2f} deg" for t, s in summary.items())
            bound = r.at_bound(name)
            how = f"fitted by `{command}` ({r.evaluations} evaluations; {maes})"
            if bound:
                how += f"; at the {bound} bound"
                p = r.parameters[[q.name for q in r.parameters].index(name)]
                value = p.lower if bound == "lower" else p.upper
            rows.append((region, name, repr(round(value, 6)), how))
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows(rows)
    return out.getvalue()


def values_path() -> Path:
    """The packaged values table the models read."""
    return data_path(VALUES_FILE)
