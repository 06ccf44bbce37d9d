"""Throughput of glissade.batch: a 16-run grid on a local Dask cluster of one worker and of two,
interleaved in one run, and the overhead per run (scheduling, transfer and storing).

    python3 bench/python/batch_throughput.py [--rounds 5] [--iterations 60] [--horizon 1.0]

Each round starts a cluster of one worker and one of two in turn (alternating which goes first),
warms each up with an unmeasured batch of one run per worker, then times one batch into a new dataset. Per round: the wall time of run_batch with one
worker and with two; the overhead per run is (one-worker wall time - the sum of the runs' own
times on the worker) / runs. Figures are medians over the rounds. Targets: two workers >= 1.7x
one worker; overhead <= 50 ms per run. For reference, each round also times the grid split over one
and two plain processes (no Dask, nothing stored): the speed-up this machine allows at all. Refuses to run on a build with assertions. Exit code 1
when a target is missed.
"""
import argparse
import multiprocessing
import pathlib
import statistics
import sys
import tempfile
import time

import glissade
import glissade.batch as batch

ROOT = pathlib.Path(__file__).resolve().parents[2]


def timed_batch(runs, client, directory, name):
    result = batch.run_batch(runs, pathlib.Path(directory) / name, client=client, progress=False)
    assert result.complete and len(result.stored) == len(runs) and not result.failed, result
    data = batch.open_dataset(result.dataset)
    work = sum(data.attrs(k)["task_time"] for k in result.keys)
    return result.wall_time, work


def _plain(runs):
    """The runs one after another in this process, no Dask, nothing stored [s]."""
    started = time.perf_counter()
    for run in runs:
        batch.execute_run(run, "plain")
    return time.perf_counter() - started


def plain_processes(runs, n):
    """Wall time [s] of the grid split over n plain processes (no Dask, nothing stored): what
    the machine allows two processes, the bound for any job system."""
    with multiprocessing.get_context("spawn").Pool(n) as pool:
        pool.map(_plain, [runs[:1]] * n)  # warm up (imports, first load)
        started = time.perf_counter()
        pool.map(_plain, [runs[i::n] for i in range(n)])
        return time.perf_counter() - started


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--iterations", type=int, default=60)
    parser.add_argument("--horizon", type=float, default=1.0)
    args = parser.parse_args()
    if glissade.assertions:
        print("batch_throughput: this glissade module has assertions (a Debug build): no figures from it", file=sys.stderr)
        return 2
    from distributed import Client, LocalCluster
    runs = batch.grid(ROOT / "scenarios" / "emerging_gait.yaml",
                      {"mu": [0.3, 0.5, 0.7, 1.0], "costs.goal.base_displacement": [[d, 0, 0] for d in (0.2, 0.3, 0.4, 0.5)]},
                      max_iterations=args.iterations, fixed={"horizon": args.horizon})
    walls = {1: [], 2: []}
    plain = {1: [], 2: []}
    overheads = []
    with tempfile.TemporaryDirectory() as directory:
        for r in range(args.rounds):
            for n in ((1, 2) if r % 2 == 0 else (2, 1)):
                with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
                        Client(cluster) as client:
                    timed_batch(runs[:n], client, directory, f"warmup{r}-{n}")  # imports, first loads
                    wall, work = timed_batch(runs, client, directory, f"round{r}-{n}")
                walls[n].append(wall)
                if n == 1:
                    overheads.append((wall - work) / len(runs))
            plain[1].append(plain_processes(runs, 1))
            plain[2].append(plain_processes(runs, 2))
    speedups = [a / b for a, b in zip(walls[1], walls[2])]
    speedup, overhead = statistics.median(speedups), statistics.median(overheads)
    print(f"{len(runs)} runs (horizon {args.horizon} s, {args.iterations} iterations), medians of {args.rounds} rounds:")
    print(f"  one worker   {statistics.median(walls[1]):7.3f} s   ({min(walls[1]):.3f} .. {max(walls[1]):.3f})")
    print(f"  two workers  {statistics.median(walls[2]):7.3f} s   ({min(walls[2]):.3f} .. {max(walls[2]):.3f})")
    print(f"  speed-up     {speedup:7.3f}     ({min(speedups):.3f} .. {max(speedups):.3f})   target >= 1.7: "
          f"{'met' if speedup >= 1.7 else 'missed'}")
    bounds = [a / b for a, b in zip(plain[1], plain[2])]
    print(f"  plain processes, no Dask: one {statistics.median(plain[1]):.3f} s, two {statistics.median(plain[2]):.3f} s, "
          f"speed-up {statistics.median(bounds):.3f} ({min(bounds):.3f} .. {max(bounds):.3f}): the machine's bound")
    print(f"  overhead     {1e3 * overhead:7.1f} ms per run ({1e3 * min(overheads):.1f} .. {1e3 * max(overheads):.1f})   "
          f"target <= 50 ms: {'met' if overhead <= 0.05 else 'missed'}")
    return 0 if speedup >= 1.7 and overhead <= 0.05 else 1


if __name__ == "__main__":
    sys.exit(main())
