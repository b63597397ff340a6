"""Sphere-plane Kelvin-Voigt (Hertz) contacts of the facets and spinous processes (paper 2.3).

Law (eq 20-22), geometry (eq 23-34), impact memory, tables and site placement, the bound element.
"""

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
from spine_mj.contacts.passive import HYSTERESIS, Contacts, bind_contacts
from spine_mj.contacts.placement import (
    ContactTable,
    Placement,
    add_contacts,
    load_contacts,
    place_contacts,
    read_contacts,
)
from spine_mj.contacts.state import ImpactMemory

__all__ = [
    "HYSTERESIS",
    "IMPACT_VELOCITY_FLOOR",
    "PAPER_EXPONENT",
    "PAPER_FRICTION",
    "PAPER_RESTITUTION",
    "PAPER_STIFFNESS",
    "ContactForces",
    "ContactTable",
    "Contacts",
    "ImpactMemory",
    "Kinematics",
    "Placement",
    "add_contacts",
    "bind_contacts",
    "check_parameters",
    "contact_force",
    "hertz_stiffness",
    "hysteresis_factor",
    "hysteresis_for_rebound",
    "load_contacts",
    "place_contacts",
    "read_contacts",
    "rebound_restitution",
    "sphere_plane_forces",
    "sphere_plane_kinematics",
]
