"""Nonlinear viscoelastic ligament law of the seed paper (section 2.3, eq 10-13 and 19).

Pure numpy. Every function takes arrays or scalars that broadcast together and returns arrays of
the broadcast shape. SI units: stiffness K in N/m (force per length in the linear region, so that
``K * L0`` is the force per unit strain), rest length L0 in m, damping coefficient C in s, strains
dimensionless, strain rates in 1/s, forces in N.

Elastic force (eq 11, Wismans' toe-linear law) with the paper's failure region::

    F_E = K L0 eps^2 / (2 eps_B)          0 < eps < eps_B        (toe)
    F_E = K L0 (eps - eps_B / 2)          eps_B <= eps < eps_F   (linear)
    F_E = K L0 (eps_F - eps_B / 2)        eps >= eps_F           (failure: constant)

Total tension (eq 10, van der Horst's damping on the loading branch only)::

    F_T = F_E (1 + C deps/dt)   eps > 0 and deps/dt > 0   (loading)
    F_T = F_E                   eps > 0 and deps/dt <= 0  (unloading)
    F_T = 0                     eps <= 0                  (slack)

The damping factor multiplies F_E in every taut region, the failure plateau included.
"""

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from spine_mj.errors import InputError

PRETENSION_N: dict[str, float] = {"ALL": 1.8, "PLL": 3.0, "LF": 18.0}
"""Pretension of the paper in N: anterior (1.8 N) and posterior (3.0 N) longitudinal ligaments
(Hukins et al. 1990, Tkaczuk 1968; refs 58-59) and ligamentum flavum (18.0 N, Nachemson and
Evans 1968; ref 60). Every other ligament type carries none."""


def strain(length: ArrayLike, rest_length: ArrayLike) -> np.ndarray:
    """Ligament strain, eq 12: ``(L - L0) / L0``.

    Args:
        length: current path length L [m], any shape.
        rest_length: rest length L0 [m], broadcastable with ``length``.

    Returns:
        Strain [-], broadcast shape.
    """
    length = np.asarray(length, dtype=float)
    rest_length = np.asarray(rest_length, dtype=float)
    return (length - rest_length) / rest_length


def strain_rate(length_rate: ArrayLike, rest_length: ArrayLike) -> np.ndarray:
    """Ligament strain rate, eq 13: ``dL/dt / L0``.

    Args:
        length_rate: lengthening velocity dL/dt [m/s], any shape.
        rest_length: rest length L0 [m], broadcastable with ``length_rate``.

    Returns:
        Strain rate [1/s], broadcast shape.
    """
    return np.asarray(length_rate, dtype=float) / np.asarray(rest_length, dtype=float)


def elastic_force(
    strain: ArrayLike,
    *,
    stiffness: ArrayLike,
    rest_length: ArrayLike,
    toe_strain: ArrayLike,
    failure_strain: ArrayLike,
) -> np.ndarray:
    """Elastic force F_E of eq 11 with the constant failure plateau [N].

    Args:
        strain: ligament strain eps [-].
        stiffness: linear-region stiffness K [N/m].
        rest_length: rest length L0 [m].
        toe_strain: transition strain eps_B between toe and linear region [-], > 0.
        failure_strain: strain eps_F at which the force stops rising [-], > ``toe_strain``
            (``inf`` for no failure region).

    Returns:
        F_E [N], broadcast shape of the inputs; 0 where ``strain <= 0``.
    """
    eps, k_l0, eps_b, eps_f = _broadcast_law_inputs(
        strain, stiffness, rest_length, toe_strain, failure_strain
    )
    capped = np.minimum(eps, eps_f)
    toe = k_l0 * eps**2 / (2.0 * eps_b)
    linear = k_l0 * (capped - 0.5 * eps_b)
    force = np.where(eps < eps_b, toe, linear)
    return np.where(eps > 0.0, force, 0.0)


def elastic_stiffness(
    strain: ArrayLike,
    *,
    stiffness: ArrayLike,
    rest_length: ArrayLike,
    toe_strain: ArrayLike,
    failure_strain: ArrayLike,
) -> np.ndarray:
    """Tangent dF_E/deps of the elastic force [N per unit strain].

    ``K L0 eps / eps_B`` in the toe region, ``K L0`` in the linear region, 0 when slack or failed.
    Divide by L0 to get dF_E/dL in N/m.

    Args:
        strain: ligament strain eps [-].
        stiffness: linear-region stiffness K [N/m].
        rest_length: rest length L0 [m].
        toe_strain: transition strain eps_B [-].
        failure_strain: failure strain eps_F [-].

    Returns:
        dF_E/deps [N], broadcast shape of the inputs.
    """
    eps, k_l0, eps_b, eps_f = _broadcast_law_inputs(
        strain, stiffness, rest_length, toe_strain, failure_strain
    )
    slope = np.where(eps < eps_b, k_l0 * eps / eps_b, k_l0)
    return np.where((eps > 0.0) & (eps < eps_f), slope, 0.0)


def ligament_force(
    strain: ArrayLike,
    strain_rate: ArrayLike,
    *,
    stiffness: ArrayLike,
    rest_length: ArrayLike,
    toe_strain: ArrayLike,
    failure_strain: ArrayLike,
    damping: ArrayLike,
) -> np.ndarray:
    """Total ligament tension F_T of eq 10 [N].

    Args:
        strain: ligament strain eps [-] (eq 12).
        strain_rate: strain rate deps/dt [1/s] (eq 13).
        stiffness: linear-region stiffness K [N/m].
        rest_length: rest length L0 [m].
        toe_strain: transition strain eps_B [-].
        failure_strain: failure strain eps_F [-].
        damping: damping coefficient C [s], applied only while loading.

    Returns:
        F_T [N] >= 0, broadcast shape of all inputs.
    """
    f_e = elastic_force(
        strain,
        stiffness=stiffness,
        rest_length=rest_length,
        toe_strain=toe_strain,
        failure_strain=failure_strain,
    )
    rate = np.asarray(strain_rate, dtype=float)
    loading_rate = np.maximum(rate, 0.0)
    return f_e * (1.0 + np.asarray(damping, dtype=float) * loading_rate)


def pretension_rest_length(
    length: ArrayLike,
    *,
    stiffness: ArrayLike,
    toe_strain: ArrayLike,
    pretension: ArrayLike,
    failure_strain: ArrayLike = np.inf,
) -> np.ndarray:
    """Rest length L0 at which a ligament of current length L carries ``pretension`` (eq 19).

    Derivation from eq 11 with K in N/m, so that ``K L0 eps = K (L - L0)``:

    * Toe region: ``F = K L0 eps^2 / (2 eps_B) = K (L - L0)^2 / (2 eps_B L0)``. With
      ``b = eps_B F / K`` [m] this is ``(L - L0)^2 = 2 b L0``, i.e.
      ``L0^2 - 2 (L + b) L0 + L^2 = 0``, whose root below L is
      ``L0 = L + b - sqrt(b (2 L + b))``. This is the printed eq 19 with its ``K L0`` read as our
      K (the printed form is only dimensionally consistent that way) and its L0 read as the
      current length L.
    * The toe root is valid while its strain is below eps_B, i.e. while
      ``F < F_B = K L eps_B / (2 (1 + eps_B))`` (the force at ``L0 = L / (1 + eps_B)``).
    * Linear region (``F >= F_B``): ``F = K (L - L0) - K L0 eps_B / 2`` gives
      ``L0 = (L - F / K) / (1 + eps_B / 2)``.

    Both branches give ``L0 = L / (1 + eps_B)`` at ``F = F_B``, and L0 falls monotonically with F.
    Zero pretension gives ``L0 = L``.

    Args:
        length: current (reference-posture) length L [m].
        stiffness: linear-region stiffness K [N/m], > 0.
        toe_strain: transition strain eps_B [-], > 0.
        pretension: required tension F_PT [N], >= 0.
        failure_strain: failure strain eps_F [-]; a pretension that would need eps >= eps_F (or
            L0 <= 0) has no solution.

    Returns:
        L0 [m], broadcast shape of the inputs.

    Raises:
        InputError: negative pretension, or a pretension the ligament cannot carry below its
            failure strain; the message lists the offending flat indices.
    """
    length, k, eps_b, force, eps_f = np.broadcast_arrays(
        *(
            np.asarray(a, dtype=float)
            for a in (length, stiffness, toe_strain, pretension, failure_strain)
        )
    )
    if np.any(force < 0.0):
        raise InputError(f"pretension: must be >= 0 N, negative at indices {_bad(force < 0.0)}")
    b = eps_b * force / k
    toe_l0 = length + b - np.sqrt(b * (2.0 * length + b))
    linear_l0 = (length - force / k) / (1.0 + 0.5 * eps_b)
    in_toe = force < k * length * eps_b / (2.0 * (1.0 + eps_b))
    rest = np.where(in_toe, toe_l0, linear_l0)
    with np.errstate(divide="ignore", invalid="ignore"):
        failed = (rest <= 0.0) | ((length - rest) / rest >= eps_f)
    if np.any(failed):
        raise InputError(
            "pretension: exceeds what the ligament carries below its failure strain at indices "
            f"{_bad(failed)}"
        )
    return rest


def check_parameters(
    names: Sequence[str],
    stiffness: ArrayLike,
    rest_length: ArrayLike,
    toe_strain: ArrayLike,
    failure_strain: ArrayLike,
    damping: ArrayLike,
) -> None:
    """Validate ligament parameters once, at the edge (a loader or a bind step).

    Args:
        names: ligament names, length n.
        stiffness: K [N/m], shape (n,) or scalar; must be finite and > 0.
        rest_length: L0 [m]; must be finite and > 0.
        toe_strain: eps_B [-]; must be finite and > 0.
        failure_strain: eps_F [-]; must be > ``toe_strain`` (``inf`` allowed).
        damping: C [s]; must be finite and >= 0.

    Raises:
        InputError: naming every offending ligament and field and what was expected.
    """
    n = len(names)
    given = {
        "stiffness": stiffness,
        "rest_length": rest_length,
        "toe_strain": toe_strain,
        "failure_strain": failure_strain,
        "damping": damping,
    }
    v = {field: _per_ligament(field, value, n) for field, value in given.items()}
    k, l0, eps_b, eps_f, c = v.values()
    rules = (
        ("stiffness", np.isfinite(k) & (k > 0.0), "a finite value > 0 N/m"),
        ("rest_length", np.isfinite(l0) & (l0 > 0.0), "a finite value > 0 m"),
        ("toe_strain", np.isfinite(eps_b) & (eps_b > 0.0), "a finite value > 0"),
        ("failure_strain", eps_f > eps_b, "a value > toe_strain"),
        ("damping", np.isfinite(c) & (c >= 0.0), "a finite value >= 0 s"),
    )
    problems = [
        f"{names[i]}.{field} = {v[field][i]!r}, expected {expected}"
        for field, ok, expected in rules
        for i in np.flatnonzero(~ok)
    ]
    if problems:
        raise InputError("bad ligament parameters: " + "; ".join(problems))


def _per_ligament(field: str, value: ArrayLike, n: int) -> np.ndarray:
    """``value`` as a float array of shape (n,); a scalar is repeated."""
    a = np.asarray(value, dtype=float)
    if a.ndim and a.shape != (n,):
        raise InputError(f"{field}: expected a scalar or shape ({n},), got shape {a.shape}")
    return np.broadcast_to(a, (n,))


def _broadcast_law_inputs(
    strain: ArrayLike,
    stiffness: ArrayLike,
    rest_length: ArrayLike,
    toe_strain: ArrayLike,
    failure_strain: ArrayLike,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Float arrays (eps, K L0, eps_B, eps_F) broadcast to one shape."""
    eps, k, l0, eps_b, eps_f = np.broadcast_arrays(
        *(
            np.asarray(a, dtype=float)
            for a in (strain, stiffness, rest_length, toe_strain, failure_strain)
        )
    )
    return eps, k * l0, eps_b, eps_f


def _bad(mask: np.ndarray) -> list[int]:
    """Flat indices where ``mask`` is true."""
    return np.flatnonzero(mask).tolist()
