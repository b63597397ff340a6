"""The FE discs' work of one accepted step, run concurrently: one thread per disc.

What a disc's solve costs is almost all in code that releases the GIL: SuperLU's factorisations
and triangular solves and the compiled element pass (``nogil``), so two discs solve in about the
time of one on two cores. The tasks are split into at most ``threads`` groups in disc order
(disc i in group i mod threads), each group run in order on one thread, so the work of every
disc is the same whatever the number of threads and the results are identical to a serial run.

The threads belong to the process and live until it exits: a disc's SuperLU factor is made in
one step and used in the next ones, and SciPy's development version was reported to free a
factor's memory when the thread that made it exits (scipy/scipy#25759).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

from spine_mj.fe.threads import one_blas_thread

T = TypeVar("T")

_pool: ThreadPoolExecutor | None = None


def default_threads(tasks: int) -> int:
    """One thread per task, at most one per CPU core available to the process."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(1, min(tasks, cores or 1))


def _executor() -> ThreadPoolExecutor:
    global _pool
    if _pool is None:
        _pool = ThreadPoolExecutor(
            max_workers=max(2, os.cpu_count() or 1), thread_name_prefix="spine_mj-fe"
        )
    return _pool


def run(tasks: Sequence[Callable[[], T]], threads: int) -> list[T]:
    """Every task's result, in order; the tasks run in ``threads`` threads (1: here, in order).

    A failing task stops its own group; the other groups finish, and then the first failure in
    task order is raised.
    """
    groups = min(max(int(threads), 1), len(tasks))
    if groups <= 1:
        return [task() for task in tasks]

    def group(k: int) -> list:
        out = []
        for task in tasks[k::groups]:
            try:
                out.append((task(), None))
            except Exception as exc:  # noqa: BLE001 - raised below, in task order
                out.append((None, exc))
                break
        return out

    with one_blas_thread():  # one limit for all the threads (see spine_mj.fe.threads)
        done = [f.result() for f in [_executor().submit(group, k) for k in range(groups)]]
    results: list = [None] * len(tasks)
    failures = {}
    for k, outcomes in enumerate(done):
        for j, (value, exc) in enumerate(outcomes):
            index = k + j * groups
            if exc is not None:
                failures[index] = exc
            results[index] = value
    if failures:
        raise failures[min(failures)]
    return results
