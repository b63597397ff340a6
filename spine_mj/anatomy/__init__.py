"""Anatomy of the cervical and lumbar spine as data: frames, inertia, disc spaces."""

from spine_mj.anatomy.cervical import load_cervical
from spine_mj.anatomy.lumbar import load_lumbar
from spine_mj.anatomy.segments import Anatomy, DiscSpace, Segment
from spine_mj.errors import InputError

REGIONS = ("cervical", "lumbar")


def load_anatomy(region: str) -> Anatomy:
    """The built-in anatomy of ``region`` (``"cervical"`` or ``"lumbar"``)."""
    if region == "cervical":
        return load_cervical()
    if region == "lumbar":
        return load_lumbar()
    raise InputError(f"region: expected one of {', '.join(REGIONS)}, got {region!r}")


__all__ = ["REGIONS", "Anatomy", "DiscSpace", "Segment", "load_anatomy"]
