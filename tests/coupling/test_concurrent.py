import threading

import pytest

from spine_mj.coupling import concurrent


@pytest.mark.parametrize("threads", [1, 2, 3, 8])
def test_results_come_back_in_task_order(threads):
    tasks = [lambda i=i: i * i for i in range(7)]
    assert concurrent.run(tasks, threads) == [i * i for i in range(7)]


def test_a_group_runs_its_tasks_in_order_on_one_thread():
    seen = []
    lock = threading.Lock()

    def task(i):
        with lock:
            seen.append((i, threading.get_ident()))
        return i

    concurrent.run([lambda i=i: task(i) for i in range(6)], 2)
    order = {k: [i for i, ident in seen if i % 2 == k] for k in (0, 1)}
    assert order == {0: [0, 2, 4], 1: [1, 3, 5]}
    idents = {k: {ident for i, ident in seen if i % 2 == k} for k in (0, 1)}
    assert all(len(v) == 1 for v in idents.values())  # one thread per group
    assert threading.get_ident() not in idents[0] | idents[1]


def test_the_first_failure_in_task_order_is_raised_after_every_group_finished():
    done = []

    def fail(msg):
        raise ValueError(msg)

    tasks = [lambda: done.append(0), lambda: fail("task 1"), lambda: fail("task 2"),
             lambda: done.append(3)]  # fmt: skip
    with pytest.raises(ValueError, match="task 1"):
        concurrent.run(tasks, 2)
    assert done == [0]  # group 0 stops at its failing task 2; group 1 at task 1


def test_one_thread_per_task_at_most_one_per_core(monkeypatch):
    monkeypatch.setattr(concurrent.os, "sched_getaffinity", lambda pid: {0, 1, 2}, raising=False)
    assert [concurrent.default_threads(n) for n in (0, 1, 2, 3, 8)] == [1, 1, 2, 3, 3]
