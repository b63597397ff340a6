"""Sphere-plane Kelvin-Voigt (Hertz) contacts of the facets and spinous processes (paper 2.3)."""

from spine_mj.contacts.geometry import (
    ContactForces,
    Kinematics,
    sphere_plane_forces,
    sphere_plane_kinematics,
)
from spine_mj.contacts.law import (
    IMPACT_VELOCITY_FLOOR,
    PAPER_EXPONENT,
    PAPER_FRICTION,
    PAPER_RESTITUTION,
    PAPER_STIFFNESS,
    check_parameters,
    contact_force,
    hertz_stiffness,
    hysteresis_factor,
    hysteresis_for_rebound,
    rebound_restitution,
)
from spine_mj.contacts.state import ImpactMemory

__all__ = [
    "IMPACT_VELOCITY_FLOOR",
    "PAPER_EXPONENT",
    "PAPER_FRICTION",
    "PAPER_RESTITUTION",
    "PAPER_STIFFNESS",
    "ContactForces",
    "ImpactMemory",
    "Kinematics",
    "check_parameters",
    "contact_force",
    "hertz_stiffness",
    "hysteresis_factor",
    "hysteresis_for_rebound",
    "rebound_restitution",
    "sphere_plane_forces",
    "sphere_plane_kinematics",
]
