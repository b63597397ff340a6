"""Writing runs to disk: ``summary.json`` and ``timeseries.csv``."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from spine_mj.protocols.loads import mode_axis
from spine_mj.protocols.simulate import Run

AXES = ("x", "y", "z")
POINT_KEYS = ("point_m", "force_vector_N")
"""Observed per-item vectors that say where a force acts, not how much: no peaks, drawn in 3D."""


def summary(run: Run) -> dict:
    """A JSON-ready summary: load, integration, per-level rotation, per-element peaks."""
    axis, _ = mode_axis(run.load.mode)
    rot = run.rotation_deg(axis)
    peak_index = np.argmax(np.abs(rot), axis=0)
    return {
        "region": run.region,
        "mode": run.load.mode,
        "moment_Nm": run.load.moment_Nm,
        "ramp_s": run.load.ramp_s,
        "compression_N": run.load.compression_N,
        "gravity": run.gravity,
        "duration_s": float(run.time_s[-1]),
        "timestep_s": run.timestep_s,
        "steps": run.steps,
        "wall_s": round(run.wall_s, 3),
        "rotation_axis": AXES[axis],
        "levels": {
            lv: {
                "final_rotation_deg": float(rot[-1, i]),
                "peak_rotation_deg": float(rot[peak_index[i], i]),
                "peak_time_s": float(run.time_s[peak_index[i]]),
            }
            for i, lv in enumerate(run.levels)
        },
        "elements": {name: _peaks(run, name) for name in run.elements},
        **({"fe_discs": _fe_summary(run)} if "fe_discs" in run.elements else {}),
    }


def _fe_summary(run: Run) -> dict:
    """Per FE disc: peak von Mises stress and nucleus pressure [MPa], FE solves and wall time."""
    obs, names = run.elements["fe_discs"], run.element_names["fe_discs"]
    out = {}
    for i, level in enumerate(names):
        vm = obs["von_mises_peak_Pa"][:, i]
        out[level] = {
            "peak_von_mises_MPa": float(vm.max() / 1e6),
            "peak_von_mises_time_s": float(run.time_s[int(np.argmax(vm))]),
            "nucleus_pressure_MPa_final": float(obs["nucleus_pressure_Pa"][-1, i] / 1e6),
            "nucleus_pressure_MPa_peak": float(np.nanmax(obs["nucleus_pressure_Pa"][:, i]) / 1e6),
            **run.element_stats["fe_discs"][level],
        }
    return out


def _peaks(run: Run, element: str) -> dict:
    """Per item, the peak magnitude of every observed quantity (vectors: Euclidean norm)."""
    out: dict[str, dict[str, float]] = {}
    for quantity, series in run.elements[element].items():
        if quantity in POINT_KEYS:
            continue
        mags = np.linalg.norm(series, axis=2) if series.ndim == 3 else np.abs(series)
        for i, item in enumerate(run.element_names[element]):
            out.setdefault(item, {})[f"peak_{quantity}"] = float(mags[:, i].max())
    return out


def write_summary(run: Run, path: Path, extra: dict | None = None) -> None:
    """Writes :func:`summary` (and the entries of ``extra``, e.g. the run's options) as JSON."""
    Path(path).write_text(json.dumps(dict(summary(run), **(extra or {})), indent=2) + "\n")


def write_timeseries(run: Run, path: Path) -> None:
    """Writes time and the three rotation-vector components of every level [deg] as CSV."""
    header = ["time_s"] + [f"{lv}_r{a}_deg" for lv in run.levels for a in AXES]
    rows = np.degrees(run.rotation_rad).reshape(len(run.time_s), -1)
    with Path(path).open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        for t, row in zip(run.time_s, rows):
            writer.writerow([f"{t:.6f}"] + [f"{v:.6g}" for v in row])
