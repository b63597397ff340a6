"""One BLAS thread inside the FE solver.

The FE disc's dense kernels (SuperLU's supernodes, its triangular solves with one to six
right-hand sides) are too small to gain from a second BLAS thread: on 2 cores the threads only
compete with each other and with the MuJoCo step. ``single_blas_thread`` wraps the solver's
entry points so that they run with one BLAS thread and restore the caller's setting on return
(threadpoolctl; the limit costs about 13 us). MKL counts as BLAS here, so PARDISO runs with one
thread too (its results are then the same from run to run); a library loaded after the first
limit (MKL, when PARDISO is first used) is taken in by :func:`refresh`.

The limit is process-wide, and the discs of a step may solve in several threads at once
(:mod:`spine_mj.coupling.concurrent`): the first entry sets it, nested and concurrent entries
only count, and the last exit restores the caller's setting. Concurrent work holds one limit,
entered by the thread that starts the others, for all its threads (:func:`one_blas_thread`):
threadpoolctl (3.8) lets only one thread, the first to set a limit while it lives, change
OpenBLAS's process-wide thread count, and two discs whose threads set and restored the limit
themselves solved 1.7 times slower in two threads than one after the other (measured).
"""

import contextlib
import functools
import threading
from collections.abc import Callable, Iterator
from typing import TypeVar

from threadpoolctl import ThreadpoolController

F = TypeVar("F", bound=Callable)
_controller: ThreadpoolController | None = None
_lock = threading.Lock()
_depth = 0
_limiter = None


def _enter() -> None:
    global _controller, _depth, _limiter
    with _lock:
        if _depth == 0:
            if _controller is None:  # first use: numpy's and scipy's BLAS are loaded by then
                _controller = ThreadpoolController()
            _limiter = _controller.limit(limits=1, user_api="blas")
        _depth += 1


def _exit() -> None:
    global _depth, _limiter
    with _lock:
        _depth -= 1
        if _depth == 0:
            _limiter.restore_original_limits()
            _limiter = None


def refresh() -> None:
    """Look for BLAS libraries again at the next limit (call after loading a new one)."""
    global _controller
    with _lock:
        _controller = None


@contextlib.contextmanager
def one_blas_thread() -> Iterator[None]:
    """Context: one BLAS thread inside (the caller's limit is restored after the last exit)."""
    _enter()
    try:
        yield
    finally:
        _exit()


def single_blas_thread(fn: F) -> F:
    """Decorator: run ``fn`` with one BLAS thread (the caller's limit is restored after)."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        with one_blas_thread():
            return fn(*args, **kwargs)

    return wrapper  # type: ignore[return-value]
