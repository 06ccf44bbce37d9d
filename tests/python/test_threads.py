"""Long calls release the GIL: two optimizations in two Python threads run at the same time, and
give the results they give alone."""
import threading
import time

import numpy as np

import glissade
from conftest import scenario_file


def test_two_optimizations_in_two_threads_run_concurrently():
    scenarios = [glissade.load_scenario(scenario_file("emerging_gait"), {"mu": mu}) for mu in ("0.7", "0.3")]
    iterations = 12
    alone = [glissade.optimize_scenario(s, max_iterations=iterations, threads=1) for s in scenarios]

    stamps = {0: [], 1: []}
    outcomes = [None, None]
    start = threading.Barrier(2)

    def run(k):
        start.wait()
        outcomes[k] = glissade.optimize_scenario(scenarios[k], max_iterations=iterations, threads=1,
                                                 callback=lambda _: stamps[k].append(time.perf_counter()))

    threads = [threading.Thread(target=run, args=(k,)) for k in (0, 1)]
    for t in threads:
        t.start()
    # The main thread keeps running Python meanwhile.
    ticks = 0
    while any(t.is_alive() for t in threads):
        ticks += 1
        time.sleep(0.001)
    for t in threads:
        t.join()

    assert len(stamps[0]) == len(alone[0].iterations) and len(stamps[1]) == len(alone[1].iterations)
    # Each optimization reported iterations while the other was still running: they overlapped.
    assert stamps[0][0] < stamps[1][-1] and stamps[1][0] < stamps[0][-1]
    merged = sorted([(t, 0) for t in stamps[0]] + [(t, 1) for t in stamps[1]])
    switches = sum(1 for a, b in zip(merged, merged[1:]) if a[1] != b[1])
    assert switches >= 2, "the two optimizations ran one after the other"
    assert ticks > 10
    for outcome, reference in zip(outcomes, alone):
        np.testing.assert_array_equal(outcome.controls, reference.controls)
        assert outcome.final_cost == reference.final_cost
