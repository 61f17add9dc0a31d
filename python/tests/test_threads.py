"""The GIL is released during evaluations: Python threads run them side by side, and each gets
what a serial run gets (issue 14)."""
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import vjsynth
from conftest import without_timings


def geometries():
    return [vjsynth.Geometry.from_family("P2P2", theta_deg=t, radius=r) for t in (66, 76) for r in (0.05, 0.1, 0.15)] + [
        vjsynth.Geometry.from_family("P1P1", 3, theta_deg=60, radius=0.1),
    ]


def test_threads_give_the_serial_results():
    gs = geometries()
    serial = [without_timings(vjsynth.evaluate(g).to_dict()) for g in gs]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(lambda g: without_timings(vjsynth.evaluate(g).to_dict()), gs + gs[:6]))
    assert threaded == serial + serial[:6]


def test_the_main_thread_runs_while_another_evaluates():
    # A long evaluation (many profile samples) in a worker thread; the main thread counts how
    # long it is kept from running. Holding the GIL through the call would stall it for the
    # whole call; released, it waits at most the interpreter's switch interval (5 ms) at a time.
    # P1P1 v3 at 60 deg: its translation keeps every sample (objectives/x_pruning.hpp), so many
    # samples make a long call (A.2's would be skipped by the bounds).
    g = vjsynth.Geometry.from_family("P1P1", 3, theta_deg=60, radius=0.1)
    done = threading.Event()
    span = {}

    def work():
        t0 = time.perf_counter()
        vjsynth.evaluate(g, samples=8000, reachable=False)
        span["call"] = time.perf_counter() - t0
        done.set()

    worker = threading.Thread(target=work)
    last = time.perf_counter()
    longest = 0.0
    worker.start()
    while not done.is_set():
        now = time.perf_counter()
        longest = max(longest, now - last)
        last = now
    worker.join()
    assert span["call"] > 0.2, "the evaluation is too short to tell"
    assert longest < 0.5 * span["call"], (longest, span["call"])
