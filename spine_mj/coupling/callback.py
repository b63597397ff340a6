"""The one module of spine_mj that installs MuJoCo's process-global ``mjcb_passive``.

MuJoCo has a single passive-force callback per process, and compiling any model fails while a Python
callback is installed. This module keeps a registry ``id(model) -> forces``, installs one dispatcher
only while at least one model is active, compiles with the callback removed, and always uninstalls.
Force functions must *add* to ``data.qfrc_passive``, never assign it.
"""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Callable, Iterator

import mujoco

PassiveForces = Callable[[mujoco.MjModel, mujoco.MjData], None]

_lock = threading.Lock()
_active: dict[int, tuple[mujoco.MjModel, PassiveForces]] = {}


def _dispatch(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    entry = _active.get(id(model))
    if entry is not None:
        entry[1](model, data)


@contextlib.contextmanager
def passive_forces(model: mujoco.MjModel, forces: PassiveForces) -> Iterator[None]:
    """Routes MuJoCo's passive callback for ``model`` to ``forces`` inside the ``with`` block.

    Other models stepped meanwhile get no extra forces. The callback is uninstalled when the last
    active model leaves, also on error.

    Raises:
        RuntimeError: if ``model`` is already active, or a foreign mjcb_passive is installed.
    """
    with _lock:
        if id(model) in _active:
            raise RuntimeError("passive forces are already active for this model")
        current = mujoco.get_mjcb_passive()
        if current is not None and current is not _dispatch:
            raise RuntimeError("another mjcb_passive is installed; spine_mj will not replace it")
        _active[id(model)] = (model, forces)  # keeps the model alive so its id is not reused
        mujoco.set_mjcb_passive(_dispatch)
    try:
        yield
    finally:
        with _lock:
            del _active[id(model)]
            if not _active:
                mujoco.set_mjcb_passive(None)


def compile_spec(spec: mujoco.MjSpec) -> mujoco.MjModel:
    """Compiles ``spec`` with the dispatcher removed for the duration, then restores it.

    MuJoCo cannot compile while a Python passive callback is installed.
    """
    with _lock:
        installed = mujoco.get_mjcb_passive()
        mujoco.set_mjcb_passive(None)
        try:
            return spec.compile()
        finally:
            mujoco.set_mjcb_passive(installed)


def is_installed() -> bool:
    """Whether spine_mj's dispatcher (or any mjcb_passive) is installed right now."""
    return mujoco.get_mjcb_passive() is not None
