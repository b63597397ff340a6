"""Sphere-plane contact geometry and force vectors: paper section 2.3, eq 23-34.

Every contact is a sphere (centre r_s, radius r) on one body and a plane (reference point r_p,
normal n_p, plane limit P_L) on the other. All arrays are in world coordinates and vectorised
over N contacts; the caller transforms the local points and normals and supplies the velocities.

Conventions (documented choices):

* ``n_p`` points out of the plane body, towards the side where the sphere belongs. The normal
  distance is the *signed* ``s = d . n`` (the paper's ``||d_n||`` of eq 27/29 is its absolute
  value): a sphere behind the plane is deeper in contact (``delta = r - s > r``) and is pushed back
  out along ``+n``, not towards the wrong side.
* ``plane_velocity`` is the velocity of the plane body's material point at the sphere centre (or
  at its projection on the plane: their normal components agree). Then ``penetration_rate`` is
  the exact time derivative of ``penetration`` even when the plane rotates.
* The force of eq 31 (and the friction of eq 34) acts on the sphere body at the point of eq 32/33;
  the plane body receives the opposite force at the same point.
* Coulomb friction (eq 34) is regularised: ``F_F = -mu F_C tanh(|v_t| / v_s) v_t / |v_t|`` with
  ``v_s = SLIDING_SPEED_SCALE``, continuous through zero sliding speed (``v_t`` is the tangential
  part of the sphere centre's velocity relative to the plane).

numpy only; SI units.
"""

import dataclasses
import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spine_mj.contacts.law import IMPACT_VELOCITY_FLOOR, contact_force

SLIDING_SPEED_SCALE = 1e-3
"""Sliding speed [m/s] below which the friction force ramps (tanh) from 0 to mu F_C."""

Array = NDArray[np.float64]


@dataclasses.dataclass(frozen=True)
class Kinematics:
    """Contact kinematics of N sphere-plane pairs (world frame, SI).

    Attributes:
        in_contact: (N,) bool, eq 27 and eq 28 both hold.
        penetration: (N,) [m], ``r - d . n`` (eq 29, signed distance); negative is a gap.
        penetration_rate: (N,) [m/s], its time derivative, positive while approaching.
        point: (N, 3) [m], application point, eq 32 (or eq 33 beyond the plane limit).
        normal: (N, 3) [1], unit plane normal.
        sliding_velocity: (N, 3) [m/s], tangential relative velocity of the sphere.
    """

    in_contact: NDArray[np.bool_]
    penetration: Array
    penetration_rate: Array
    point: Array
    normal: Array
    sliding_velocity: Array


@dataclasses.dataclass(frozen=True)
class ContactForces:
    """Contact forces of N sphere-plane pairs, acting on the sphere body at ``point``.

    Attributes:
        in_contact: (N,) bool.
        penetration: (N,) [m], signed as in :class:`Kinematics`.
        penetration_rate: (N,) [m/s].
        point: (N, 3) [m], application point (eq 32/33).
        magnitude: (N,) [N], normal force magnitude F_C (eq 20), 0 outside contact.
        normal_force: (N, 3) [N], eq 31.
        friction_force: (N, 3) [N], eq 34 (regularised).
        force: (N, 3) [N], normal + friction; the plane body receives ``-force``.
    """

    in_contact: NDArray[np.bool_]
    penetration: Array
    penetration_rate: Array
    point: Array
    magnitude: Array
    normal_force: Array
    friction_force: Array
    force: Array


def sphere_plane_kinematics(
    sphere_centre: ArrayLike,
    plane_point: ArrayLike,
    plane_normal: ArrayLike,
    sphere_velocity: ArrayLike,
    plane_velocity: ArrayLike,
    radius: ArrayLike,
    plane_limit: ArrayLike,
) -> Kinematics:
    """Contact test, penetration, its rate and the application point, eq 23-30, 32-33.

    Args:
        sphere_centre: r_s [m], (N, 3).
        plane_point: r_p [m], (N, 3).
        plane_normal: n_p, (N, 3), non-zero, need not be unit.
        sphere_velocity: Velocity of the sphere centre [m/s], (N, 3).
        plane_velocity: Velocity of the plane body's material point at the sphere centre
            [m/s], (N, 3).
        radius: r [m], (N,).
        plane_limit: P_L [m], (N,).

    Returns:
        The :class:`Kinematics` of the N contacts.
    """
    n = np.asarray(plane_normal, dtype=float)
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    d = np.subtract(sphere_centre, plane_point)  # eq 23
    d_dot = np.subtract(sphere_velocity, plane_velocity)  # eq 24
    s = np.einsum("ij,ij->i", d, n)  # signed eq 25
    d_t = d - s[:, None] * n  # eq 26
    rate_n = np.einsum("ij,ij->i", d_dot, n)
    t = np.linalg.norm(d_t, axis=1)
    in_contact = (s <= radius) & (t - radius <= plane_limit)  # eq 27, 28
    beyond = t > plane_limit
    scale = np.where(beyond, plane_limit / np.where(beyond, t, 1.0), 1.0)
    return Kinematics(
        in_contact=in_contact,
        penetration=radius - s,  # eq 29
        penetration_rate=-rate_n,  # eq 30, signed
        point=np.add(plane_point, scale[:, None] * d_t),  # eq 32 / 33
        normal=n,
        sliding_velocity=d_dot - rate_n[:, None] * n,
    )


def sphere_plane_forces(
    kin: Kinematics,
    impact_velocity: ArrayLike,
    *,
    stiffness: ArrayLike,
    exponent: ArrayLike,
    restitution: ArrayLike,
    friction: ArrayLike = 0.0,
    hysteresis: ArrayLike | None = None,
    sliding_speed_scale: float = SLIDING_SPEED_SCALE,
    impact_velocity_floor: float = IMPACT_VELOCITY_FLOOR,
) -> ContactForces:
    """Normal (eq 20, 31) and friction (eq 34) force vectors on the sphere body.

    Args:
        kin: Kinematics from :func:`sphere_plane_kinematics`.
        impact_velocity: Approach rate at the first instant of contact [m/s], (N,).
        stiffness: K [N/m^n], scalar or (N,).
        exponent: n [1], scalar or (N,).
        restitution: e [1], scalar or (N,).
        friction: mu [1], scalar or (N,).
        hysteresis: Optional chi [1] replacing eq 22's (see :func:`.law.contact_force`).
        sliding_speed_scale: Friction regularisation speed [m/s].
        impact_velocity_floor: Lower bound of the impact velocity [m/s].

    Returns:
        The :class:`ContactForces` of the N contacts.
    """
    magnitude = contact_force(
        kin.penetration,
        kin.penetration_rate,
        impact_velocity,
        stiffness=stiffness,
        exponent=exponent,
        restitution=restitution,
        hysteresis=hysteresis,
        impact_velocity_floor=impact_velocity_floor,
    )
    magnitude = np.where(kin.in_contact, magnitude, 0.0)
    normal_force = magnitude[:, None] * kin.normal
    speed = np.linalg.norm(kin.sliding_velocity, axis=1)
    moving = speed > 0.0
    ramp = np.where(
        moving,
        np.tanh(speed / sliding_speed_scale) / np.where(moving, speed, 1.0),
        1.0 / sliding_speed_scale,
    )
    friction_force = -(np.multiply(friction, magnitude) * ramp)[:, None] * kin.sliding_velocity
    return ContactForces(
        in_contact=kin.in_contact,
        penetration=kin.penetration,
        penetration_rate=kin.penetration_rate,
        point=kin.point,
        magnitude=magnitude,
        normal_force=normal_force,
        friction_force=friction_force,
        force=normal_force + friction_force,
    )


def _reference_single(
    sphere_centre,
    plane_point,
    plane_normal,
    sphere_velocity,
    plane_velocity,
    radius: float,
    plane_limit: float,
    impact_velocity: float,
    *,
    stiffness: float,
    exponent: float,
    restitution: float,
    friction: float = 0.0,
    sliding_speed_scale: float = SLIDING_SPEED_SCALE,
    impact_velocity_floor: float = IMPACT_VELOCITY_FLOOR,
) -> dict:
    """One contact in plain Python floats, written out step by step; the test reference.

    Same arguments as the vectorised pair above for a single contact (3-sequences and floats).
    Returns a dict with the fields of :class:`ContactForces` as floats and 3-tuples.
    """

    def dot(a, b):
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]

    length = math.sqrt(dot(plane_normal, plane_normal))
    unit = [c / length for c in plane_normal]
    d = [sphere_centre[k] - plane_point[k] for k in range(3)]
    d_dot = [sphere_velocity[k] - plane_velocity[k] for k in range(3)]
    normal_distance = dot(d, unit)
    d_t = [d[k] - normal_distance * unit[k] for k in range(3)]
    v_t = [d_dot[k] - dot(d_dot, unit) * unit[k] for k in range(3)]
    tangential = math.sqrt(dot(d_t, d_t))
    penetration = radius - normal_distance
    rate = -dot(d_dot, unit)
    touching = normal_distance <= radius and tangential - radius <= plane_limit
    if tangential <= plane_limit:
        point = [plane_point[k] + d_t[k] for k in range(3)]
    else:
        point = [plane_point[k] + plane_limit * d_t[k] / tangential for k in range(3)]
    magnitude = 0.0
    if touching and penetration > 0.0:
        v_impact = max(impact_velocity, impact_velocity_floor)
        damping = 3.0 * stiffness * (1.0 - restitution**2) * penetration**exponent / (4 * v_impact)
        magnitude = max(stiffness * penetration**exponent + damping * rate, 0.0)
    sliding = math.sqrt(dot(v_t, v_t))
    friction_force = [0.0, 0.0, 0.0]
    if sliding > 0.0:
        size = friction * magnitude * math.tanh(sliding / sliding_speed_scale)
        friction_force = [-size * v_t[k] / sliding for k in range(3)]
    normal_force = [magnitude * unit[k] for k in range(3)]
    return {
        "in_contact": touching,
        "penetration": penetration,
        "penetration_rate": rate,
        "point": tuple(point),
        "magnitude": magnitude,
        "normal_force": tuple(normal_force),
        "friction_force": tuple(friction_force),
        "force": tuple(normal_force[k] + friction_force[k] for k in range(3)),
    }
