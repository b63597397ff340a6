"""Typed errors of spine_mj.

``InputError`` is bad input (a data file, a CLI option, a parameter): the CLI turns it into exit
code 2 and one readable line. ``NumericalError`` is a failure of a computation (non-convergence,
an inverted element, NaN): it says where and when.
"""


class SpineError(Exception):
    """Base class of every error spine_mj raises on purpose."""


class InputError(SpineError, ValueError):
    """Bad input: names the file, row or field and what was expected."""


class NumericalError(SpineError, RuntimeError):
    """A computation failed: names where (element, level, body) and when (time, load step)."""
