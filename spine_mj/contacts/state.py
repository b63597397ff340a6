"""Impact-velocity bookkeeping of the contacts (the ``v_impact`` of paper eq 22).

The impact velocity of a contact is its approach rate at the first instant of contact, kept while
the contact persists. It is the only state of the contact law, and it must change only on
accepted integrator steps: MuJoCo's RK4 evaluates the forces four times per step. Hence two
calls:

* :meth:`ImpactMemory.trial` (any force evaluation, RK4 stage or not): the impact velocity to use
  now, without changing anything;
* :meth:`ImpactMemory.commit` (once per accepted step, with the kinematics of the accepted state):
  stores the impact velocity of new contacts and forgets the lost ones.
"""

import dataclasses

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spine_mj.contacts.law import IMPACT_VELOCITY_FLOOR


@dataclasses.dataclass
class ImpactMemory:
    """Impact velocity and contact flag of N contacts at the last accepted step.

    Attributes:
        impact_velocity: (N,) [m/s], stored impact velocity (>= floor) of the contacts that were
            in contact at the last accepted step, 0 for the others.
        in_contact_prev: (N,) bool, contact flag at the last accepted step.
        floor: Lower bound of a new impact velocity [m/s].
    """

    impact_velocity: NDArray[np.float64]
    in_contact_prev: NDArray[np.bool_]
    floor: float = IMPACT_VELOCITY_FLOOR

    @classmethod
    def for_contacts(cls, n: int, *, floor: float = IMPACT_VELOCITY_FLOOR) -> "ImpactMemory":
        """Memory of ``n`` contacts, none of them in contact."""
        return cls(np.zeros(n), np.zeros(n, dtype=bool), floor)

    def trial(self, in_contact: ArrayLike, penetration_rate: ArrayLike) -> NDArray[np.float64]:
        """Impact velocity to use for the current evaluation; does not mutate.

        Args:
            in_contact: (N,) bool, current contact flags.
            penetration_rate: (N,) [m/s], current approach rates.

        Returns:
            (N,) [m/s]: the stored value for a persisting contact, else the current approach rate
            raised to the floor (a new contact, or a value that is not used).
        """
        new = np.maximum(penetration_rate, self.floor)
        return np.where(np.logical_and(in_contact, self.in_contact_prev), self.impact_velocity, new)

    def commit(self, in_contact: ArrayLike, penetration_rate: ArrayLike) -> None:
        """Record an accepted step: keep persisting contacts, store new ones, reset lost ones.

        Args:
            in_contact: (N,) bool, contact flags at the accepted state.
            penetration_rate: (N,) [m/s], approach rates at the accepted state.
        """
        in_contact = np.asarray(in_contact, dtype=bool)
        value = np.where(in_contact, self.trial(in_contact, penetration_rate), 0.0)
        self.impact_velocity[...] = value
        self.in_contact_prev[...] = in_contact
