"""Ligaments: law (eq 10-19), material tables, viapoint paths as tendons, the bound element."""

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
from spine_mj.ligaments.passive import Ligaments, bind_ligaments
from spine_mj.ligaments.paths import LigamentPath, add_ligaments, ligament_paths

__all__ = [
    "PRETENSION_N",
    "LigamentMaterials",
    "LigamentPath",
    "Ligaments",
    "add_ligaments",
    "bind_ligaments",
    "check_parameters",
    "elastic_force",
    "elastic_stiffness",
    "ligament_force",
    "ligament_paths",
    "load_materials",
    "pretension_rest_length",
    "strain",
    "strain_rate",
]
