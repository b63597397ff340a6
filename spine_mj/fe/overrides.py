"""Material constants changed for one run: ``--set section.entry=value``.

A sensitivity study changes constants of fe_materials.toml (``[fibres] outer_angle_deg``, the
cervical annulus ``c10``...) without editing the packaged file: ``apply`` returns a changed copy
of the tables, which :func:`spine_mj.fe.levels.build` takes as ``table``. Values are in the
file's units (each entry's name carries its unit: ``c10_MPa``, ``outer_angle_deg``); the disc
builder then checks them as it checks the file (a non-convex energy, a fraction outside (0, 1)).
"""

from __future__ import annotations

import argparse
import copy
import math
from collections.abc import Sequence

from spine_mj.errors import InputError
from spine_mj.fe import levels


def add_set_argument(parser: argparse.ArgumentParser, flag: str = "--set") -> None:
    """Add the repeatable ``flag SECTION.ENTRY=VALUE`` option (a list, default empty)."""
    parser.add_argument(
        flag,
        action="append",
        default=[],
        metavar="SECTION.ENTRY=VALUE",
        help=f"change a constant of {levels.MATERIALS_FILE} for this run, in the file's units "
        "(e.g. fibres.outer_angle_deg=35; a list entry takes comma-separated numbers); "
        "repeat for several",
    )


def apply(table: dict, assignments: Sequence[str], option: str = "--set") -> tuple[dict, dict]:
    """A copy of the material tables with the assignments ``section.entry=value`` made.

    Args:
        table: material tables in the layout of fe_materials.toml (not modified).
        assignments: ``section.entry=value`` texts; a number entry takes a number, a list
            entry comma-separated numbers, a text entry (``fibres.law``) a text.
        option: the option name used in error messages.

    Returns:
        (changed tables, {``section.entry``: new value}).

    Raises:
        InputError: a malformed assignment, an unknown section or entry, a source text, a value
            of the wrong kind or not finite, or an entry given twice; the message names the
            assignment and what was expected.
    """
    out, changed = copy.deepcopy(table), {}
    for text in assignments:
        key, value = _assignment(out, text, option)
        if key in changed:
            raise InputError(f"{option} {text!r}: {key} is given twice")
        section, _, entry = key.partition(".")
        out[section][entry] = changed[key] = value
    return out, changed


def tables_for_run(
    assignments: Sequence[str],
    names: Sequence[str],
    *,
    viscous: bool,
    endplate: bool,
    prepressure: bool = False,
    option: str = "--set",
) -> tuple[dict, dict]:
    """fe_materials.toml with ``assignments`` made (:func:`apply`), each checked to change a disc.

    Args:
        assignments: ``section.entry=value`` texts.
        names: the levels whose discs the run builds.
        viscous: the solves use the viscoelastic constants.
        endplate: the discs have endplate layers.
        prepressure: the solves use the lumbar pre-pressure entry (disc-tables compression).
        option: the option name used in error messages.

    Returns:
        (changed tables, {``section.entry``: new value}).

    Raises:
        InputError: a bad assignment, or an entry that changes none of the discs.
    """
    table, changed = apply(levels.materials(), assignments, option)
    levels.check_used(
        table,
        changed,
        names,
        viscous=viscous,
        endplate=endplate,
        prepressure=prepressure,
        option=option,
    )
    return table, changed


def describe(changed: dict) -> str:
    """One line naming the changed constants (``materials set: fibres.x = 35.0, ...``)."""
    return "materials set: " + ", ".join(f"{k} = {v}" for k, v in changed.items())


def _assignment(table: dict, text: str, option: str) -> tuple[str, object]:
    key, sep, raw = text.partition("=")
    section, dot, entry = key.strip().partition(".")
    if not (sep and dot and section and entry):
        raise InputError(f"{option} {text!r}: expected SECTION.ENTRY=VALUE")
    where = f"{option} {text!r}: {levels.MATERIALS_FILE}"
    if section not in table or not isinstance(table[section], dict):
        raise InputError(f"{where} has no section [{section}]; expected one of {sorted(table)}")
    if entry not in table[section]:
        raise InputError(
            f"{where} [{section}] has no entry {entry!r}; expected one of {sorted(table[section])}"
        )
    if entry.endswith("source"):
        raise InputError(f"{where} [{section}] {entry} is a source text, not a constant")
    return f"{section}.{entry}", _value(table[section][entry], raw.strip(), where)


def _value(old: object, raw: str, where: str) -> object:
    if isinstance(old, str):
        if not raw:
            raise InputError(f"{where}: expected a non-empty text")
        return raw
    if isinstance(old, list):
        return [finite_number(x.strip(), where) for x in raw.split(",")]
    return finite_number(raw, where)


def finite_number(raw: str, where: str) -> float:
    """``raw`` as a finite float; an InputError starting with ``where`` otherwise."""
    try:
        v = float(raw)
    except ValueError:
        raise InputError(f"{where}: value {raw!r} is not a number") from None
    if not math.isfinite(v):
        raise InputError(f"{where}: expected a finite number, got {raw!r}")
    return v
