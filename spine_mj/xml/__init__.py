"""Committed MJCF models of the spine and the MjSpec builder that writes them."""

from pathlib import Path

XML_DIR = Path(__file__).resolve().parent
"""Folder of the committed MJCF files."""


def model_path(region: str, *, scene: bool = False) -> Path:
    """Path of the committed MJCF of ``region`` (``cervical.xml``, or ``cervical_scene.xml``)."""
    return XML_DIR / (f"{region}_scene.xml" if scene else f"{region}.xml")
