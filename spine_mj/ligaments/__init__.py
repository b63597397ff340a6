"""Ligaments: the seed paper's nonlinear viscoelastic law (eq 10-19) and the material tables."""

from spine_mj.ligaments.law import (
    PRETENSION_N,
    check_parameters,
    elastic_force,
    elastic_stiffness,
    ligament_force,
    pretension_rest_length,
    strain,
    strain_rate,
)
from spine_mj.ligaments.materials import LigamentMaterials, load_materials

__all__ = [
    "PRETENSION_N",
    "LigamentMaterials",
    "check_parameters",
    "elastic_force",
    "elastic_stiffness",
    "ligament_force",
    "load_materials",
    "pretension_rest_length",
    "strain",
    "strain_rate",
]
