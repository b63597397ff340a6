import numpy as np
from threadpoolctl import threadpool_info, threadpool_limits

from spine_mj.fe import disc, levels
from spine_mj.fe.threads import single_blas_thread


def _blas_threads() -> list[int]:
    return [lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"]


def test_single_blas_thread_limits_and_restores():
    with threadpool_limits(limits=2, user_api="blas"):  # as on a 2-core machine
        assert _blas_threads() and all(n == 2 for n in _blas_threads())
        seen = single_blas_thread(_blas_threads)()
        assert all(n == 2 for n in _blas_threads())  # restored
    assert seen and all(n == 1 for n in seen)


def test_fe_solves_run_with_one_blas_thread(monkeypatch):
    seen = []
    evaluate = disc.element.evaluate

    def spy(*args, **kwargs):
        seen.extend(_blas_threads())
        return evaluate(*args, **kwargs)

    monkeypatch.setattr(disc.element, "evaluate", spy)
    d = levels.build("C5-C6", viscous=False, n_layers=2)
    with threadpool_limits(limits=2, user_api="blas"):
        d.solve_motion(np.array([0, 0, -1e-5, 0, 0, 0]))
        d.solve_load(np.array([0, 0, -10.0, 0, 0, 0]))
    assert seen and all(n == 1 for n in seen)


def test_nested_and_concurrent_entries_set_the_limit_once_and_restore_it_at_the_last_exit(
    monkeypatch,
):
    import threading

    from spine_mj.fe import threads

    calls = []

    class Limiter:
        def restore_original_limits(self):
            calls.append("restore")

    class Controller:  # records what the real one (threadpoolctl) would be asked
        def limit(self, limits, user_api):
            calls.append(("limit", limits, user_api))
            return Limiter()

    monkeypatch.setattr(threads, "_controller", Controller())
    inside = threading.Event()

    def worker():  # as a disc's thread of spine_mj.coupling.concurrent
        with threads.one_blas_thread():
            inside.set()

    with threads.one_blas_thread():
        with threads.one_blas_thread():  # nested: a decorated solver method calling another
            thread = threading.Thread(target=worker)
            thread.start()
            thread.join(10)
        assert inside.is_set() and calls == [("limit", 1, "blas")]
    assert calls == [("limit", 1, "blas"), "restore"]
