"""Per-element material constants for simple bodies (uniform, isotropic)."""

import numpy as np

from spine_mj.errors import InputError
from spine_mj.fe.element import Params
from spine_mj.fe.mesh import Mesh


def check(c10: float, c01: float, kappa: float, name: str = "material") -> None:
    """Reject constants that make the energy non-convex or degenerate (names the parameter)."""
    for key, value in (("c10", c10), ("c01", c01)):
        if not np.isfinite(value) or value < 0:
            raise InputError(f"{name}: {key} = {value!r} Pa: expected >= 0 (polyconvex energy)")
    if not c10 + c01 > 0:
        raise InputError(f"{name}: c10 + c01 = {c10 + c01!r} Pa: expected > 0 (shear modulus)")
    if not np.isfinite(kappa) or kappa <= 0:
        raise InputError(f"{name}: bulk modulus = {kappa!r} Pa: expected > 0")


def from_young(young: float, poisson: float) -> tuple[float, float, float]:
    """(c10, c01, kappa) of the neo-Hookean solid with the given small-strain E [Pa] and nu."""
    if not np.isfinite(young) or young <= 0:
        raise InputError(f"Young's modulus = {young!r} Pa: expected > 0")
    if not -1.0 < poisson < 0.5:
        raise InputError(f"Poisson's ratio = {poisson!r}: expected a value in (-1, 0.5)")
    mu = young / (2 * (1 + poisson))
    return mu / 2, 0.0, young / (3 * (1 - 2 * poisson))


def uniform(mesh: Mesh, c10: float, c01: float, kappa: float, *, p0: float = 0.0) -> Params:
    """The same Mooney-Rivlin constants in every element, no fibres."""
    check(c10, c01, kappa)
    ne = len(mesh.hexes)
    full = lambda v: np.full(ne, float(v))  # noqa: E731
    return Params(
        full(c10), full(c01), full(kappa), full(p0), full(0.0), full(0.0), mesh.circumferential
    )
