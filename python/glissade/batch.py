"""Batches of optimizations on Dask, stored as one Zarr dataset (docs/batch.md).

    runs = glissade.batch.grid("scenarios/emerging_gait.yaml", {"mu": [0.3, 0.7], "horizon": [0.5, 1.0]})
    result = glissade.batch.run_batch(runs, "friction.zarr")            # a local cluster of processes
    result = glissade.batch.run_batch(runs, "friction.zarr", scheduler="tcp://host:8786")  # a cluster
    table = glissade.batch.open_dataset("friction.zarr").table()        # pandas, one row per run

A run is a scenario file, overrides of its keys (as `glissade sweep --set`; `robot` switches the
robot), an optional replay of the plan in MuJoCo and an iteration limit. Each run is one task on
a Dask worker (the optimization releases the GIL). The client stores every result as it arrives:
the run's entry is written in a staging directory and renamed into place, so it appears whole or
not at all, and a run already in the dataset (same key: the scenario and robot files' contents,
the overrides, the options, the glissade version) is never computed or stored again. A worker
that dies has its runs rerun elsewhere by the scheduler; a run that fails numerically is stored
with its reason. Scenario and robot files must be at the same paths on the workers (a shared
file system); workers need this glissade module importable.

Dataset layout (Zarr v2, a directory):
    .zattrs                      {"glissade_dataset": 1}
    runs/<key>/.zattrs           parameters, status, reason, metrics, solver summary
    runs/<key>/plan/<array>      time (N+1,), q (N+1, nq), v (N+1, nv), u and control (N, nu),
                                 contact_positions (N+1, nc, 3), contact_forces, contact_velocities,
                                 contact_normals (N, nc, 3), gaps (N, nc), friction (N, nc) (each
                                 contact's Coulomb coefficient; absent in datasets of earlier
                                 versions), contact_modes (N, nc) int8
    runs/<key>/history/          statistics (I, fields; names in its attributes): the solver statistics
                                 per iteration; cost_parts (I, terms)
    runs/<key>/replay/<array>    (replayed runs) the executed time, q, v
Failed runs hold attributes only (no array with a non-finite number is ever stored).
"""
import argparse
import hashlib
import itertools
import json
import math
import os
import shutil
import socket
import sys
import time
import uuid
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy

import glissade

__all__ = ["Run", "grid", "sweep_runs", "run_key", "execute_run", "run_batch", "BatchResult", "open_dataset", "Dataset",
           "StoredRun", "main", "MODE_CODES"]

FORMAT = 1
MODE_CODES = {"open": 0, "stick": 1, "slip": 2}  # contact_modes: the plan's modes as int8
_PLAN_ARRAYS = ("q", "v", "u", "control", "contact_positions", "contact_forces", "contact_velocities",
                "contact_normals", "gaps", "friction")


@dataclass(frozen=True)
class Run:
    """One optimization: a scenario file, overrides {dotted key: YAML value} applied in order (as
    --set; "robot" switches the robot YAML, relative to the scenario), a MuJoCo replay of the plan
    (replay=True) and the solver's iteration limit (< 0: the scenario's)."""
    scenario: str
    overrides: Tuple[Tuple[str, str], ...] = ()
    replay: bool = False
    max_iterations: int = -1

    @staticmethod
    def of(scenario: Union[str, os.PathLike], overrides: Union[Mapping[str, Any], Iterable[Tuple[str, Any]]] = (),
           replay: bool = False, max_iterations: int = -1) -> "Run":
        """A Run with overrides given as a dict or pairs; values may be numbers or lists (written as YAML)."""
        pairs = overrides.items() if isinstance(overrides, Mapping) else overrides
        return Run(os.path.abspath(os.fspath(scenario)), tuple((str(k), _yaml_value(v)) for k, v in pairs),
                   bool(replay), int(max_iterations))

    @property
    def label(self) -> str:
        """key=value of the overrides, as glissade sweep names its runs."""
        return ",".join(f"{k}={v}" for k, v in self.overrides) or os.path.basename(self.scenario)


def _yaml_value(value: Any) -> str:
    """A Python value as a YAML scalar or flow sequence (strings are taken as YAML text)."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, numpy.integer)):
        return str(int(value))
    if isinstance(value, (float, numpy.floating)):
        if not math.isfinite(value):
            raise ValueError(f"override value {value!r}: a finite number")
        return repr(float(value))
    if isinstance(value, (list, tuple, numpy.ndarray)):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    raise ValueError(f"override value {value!r}: a number, a string or a list of numbers")


def grid(scenario: Union[str, os.PathLike], axes: Mapping[str, Sequence[Any]], replay: bool = False,
         max_iterations: int = -1, fixed: Optional[Mapping[str, Any]] = None) -> List[Run]:
    """The Cartesian product of axes {key: [values]} (first key slowest), each with `fixed` overrides first."""
    keys = list(axes)
    for key in keys:
        if isinstance(axes[key], (str, bytes)) or len(axes[key]) == 0:
            raise ValueError(f"axis {key!r}: a non-empty list of values")
    prefix = list((fixed or {}).items())
    return [Run.of(scenario, prefix + list(zip(keys, values)), replay, max_iterations)
            for values in itertools.product(*(axes[k] for k in keys))]


def sweep_runs(scenario: Union[str, os.PathLike], settings: Sequence[str], replay: bool = False,
               max_iterations: int = -1) -> List[Run]:
    """The runs of `glissade sweep SCENARIO --set key=v1,v2 ...` (parsed by the library's parser)."""
    axes = dict(glissade.parse_sweep_axis(text) for text in settings)
    return grid(scenario, axes, replay, max_iterations)


def _digest(path: str) -> str:
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run_key(run: Run, scenario: "glissade.Scenario") -> str:
    """The run's identity in a dataset: the scenario and robot files' contents, the overrides, the
    replay flag, the iteration limit and the glissade version (not the thread count: results do
    not depend on it)."""
    identity = {"scenario": _digest(run.scenario), "robot": _digest(scenario.robot_file),
                "overrides": [list(p) for p in run.overrides], "replay": run.replay,
                "max_iterations": run.max_iterations, "glissade": glissade.__version__}
    return hashlib.sha256(json.dumps(identity, sort_keys=True).encode()).hexdigest()[:24]


# ---------------------------------------------------------------------------------------------
# The task (runs on a worker)

def _finite(value):
    """JSON-safe attributes: non-finite numbers become None, numpy scalars and arrays plain lists."""
    if isinstance(value, dict):
        return {str(k): _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    if isinstance(value, numpy.ndarray):
        return _finite(value.tolist())
    if isinstance(value, (bool, numpy.bool_)):
        return bool(value)
    if isinstance(value, (int, numpy.integer)):
        return int(value)
    if isinstance(value, (float, numpy.floating)):
        return float(value) if math.isfinite(value) else None
    return value


def _metrics(m) -> dict:
    return {"base_displacement": list(m.base_displacement), "base_yaw": m.base_yaw, "lift_off_count": list(m.lift_off_count),
            "max_clearance": list(m.max_clearance), "slip_distance": list(m.slip_distance),
            "total_slip_distance": m.total_slip_distance, "loaded_slip_distance": m.loaded_slip_distance,
            "longest_flight": m.longest_flight, "max_cone_violation": m.max_cone_violation,
            "max_penetration": m.max_penetration, "com_cop_deviation": m.com_cop_deviation}


def _plan_arrays(plan: "glissade.Plan") -> Dict[str, numpy.ndarray]:
    """The stored arrays of a plan (the dataset's runs/<key>/plan)."""
    arrays = {name: numpy.ascontiguousarray(getattr(plan, name)) for name in _PLAN_ARRAYS}
    arrays["time"] = plan.dt * numpy.arange(plan.knots + 1)
    modes = [MODE_CODES[m] for step in plan.modes for m in step]
    arrays["contact_modes"] = numpy.array(modes, dtype=numpy.int8).reshape(arrays["gaps"].shape)  # (N, nc), as gaps
    return arrays


def _history(iterations: List[dict], names: List[str]) -> Tuple[Dict[str, numpy.ndarray], List[str]]:
    """({statistics (iterations, fields), cost_parts (iterations, terms)}, the fields): the solver's
    per-iteration statistics, the fields being the keys of its dicts in their order."""
    fields = [f for f in (iterations[0] if iterations else {}) if f != "cost_parts"]
    statistics = numpy.array([[float(it[f]) for f in fields] for it in iterations], dtype=float)
    cost_parts = numpy.array([[it["cost_parts"][n] for n in names] for it in iterations], dtype=float)
    return ({"statistics": statistics.reshape(len(iterations), len(fields)),
             "cost_parts": cost_parts.reshape(len(iterations), len(names))}, fields)


def _all_finite(arrays: Mapping[str, numpy.ndarray]) -> bool:
    return all(a.dtype.kind not in "fc" or bool(numpy.isfinite(a).all()) for a in arrays.values())


def execute_run(run: Run, key: str, threads: int = 1) -> dict:
    """Runs one optimization (and its replay) and returns its entry: {"key", "attrs", "groups":
    {group: {name: array}}}. A numerical failure is an entry with status "failed" and its reason;
    bad input raises InputError. What a Dask task of run_batch calls."""
    scenario = glissade.load_scenario(run.scenario, list(run.overrides))
    outcome = glissade.optimize_scenario(scenario, max_iterations=run.max_iterations, threads=threads)
    names = list(outcome.cost_parts.keys())
    plan = outcome.plan
    history, fields = _history(outcome.iterations, names)
    groups = {"plan": _plan_arrays(plan), "history": history}
    reason = glissade.outcome_failure(outcome)
    attrs = {"key": key, "scenario": run.scenario, "scenario_name": scenario.name, "robot": scenario.robot_file,
             "label": run.label, "overrides": [list(p) for p in run.overrides], "replay": run.replay,
             "max_iterations": run.max_iterations, "solver_status": outcome.status.description,
             "converged": outcome.status.converged, "initial_cost": outcome.initial_cost,
             "final_cost": outcome.final_cost, "iterations": len(outcome.iterations), "wall_time": outcome.wall_time,
             "cost_parts": outcome.cost_parts, "metrics": _metrics(outcome.metrics), "cost_part_names": names, "history_fields": fields,
             "knots": plan.knots, "dt": plan.dt, "glissade": glissade.__version__, "host": socket.gethostname()}
    if not reason and run.replay:
        if not glissade.with_mujoco:
            raise glissade.InputError("replay: this glissade module was built without MuJoCo")
        report = glissade.track_plan(scenario.model, plan)
        executed = report.executed
        groups["replay"] = {"time": executed.dt * numpy.arange(executed.knots + 1), "q": executed.q, "v": executed.v}
        attrs["replay_result"] = {"completed": report.completed, "fell": report.fell, "diverged": report.diverged,
                                  "task_relative_error": report.task_relative_error,
                                  "joint_error_rms": report.joints.rms, "joint_error_max": report.joints.max}
        if report.diverged or not _all_finite(groups["replay"]):
            reason = "replay: the MuJoCo execution diverged"
            del groups["replay"]
    attrs["status"] = "failed" if reason else "ok"
    attrs["reason"] = reason
    if reason:
        groups = {}
    return {"key": key, "attrs": _finite(attrs), "groups": groups}


def _task(run: Run, key: str, threads: int) -> dict:
    from distributed import get_worker
    started, clock = time.time(), time.perf_counter()
    entry = execute_run(run, key, threads)
    entry["attrs"]["task_time"] = time.perf_counter() - clock
    entry["attrs"]["task_start"] = started
    entry["attrs"]["worker"] = get_worker().address
    return entry


# ---------------------------------------------------------------------------------------------
# The dataset

class StoredRun:
    """One run of a dataset: attrs (dict), plan, history and replay ({name: numpy array})."""

    def __init__(self, group):
        self.attrs = dict(group.attrs)
        self.key = self.attrs["key"]
        self.status = self.attrs["status"]
        self.reason = self.attrs["reason"]
        self.metrics = self.attrs["metrics"]
        self.plan = self._arrays(group, "plan")
        self.history = self._history(group)
        self.replay = self._arrays(group, "replay")

    @staticmethod
    def _arrays(group, name) -> Dict[str, numpy.ndarray]:
        if name not in group:
            return {}
        return {k: a[...] for k, a in group[name].arrays()}

    @staticmethod
    def _history(group) -> Dict[str, numpy.ndarray]:
        """{statistic: (iterations,)} and cost_parts (iterations, terms)."""
        if "history" not in group:
            return {}
        history = group["history"]
        table = history["statistics"][...]
        out = {name: table[:, i] for i, name in enumerate(history.attrs["statistics"])}
        out["cost_parts"] = history["cost_parts"][...]
        return out

    @property
    def overrides(self) -> Dict[str, str]:
        return dict(self.attrs["overrides"])

    def to_xarray(self):
        """The plan as an xarray.Dataset over (time, contact, ...) with the run's attributes."""
        import xarray
        p = self.plan
        variables = {"q": (("knot", "q_index"), p["q"]), "v": (("knot", "v_index"), p["v"]),
                     "u": (("step", "joint"), p["u"]), "control": (("step", "joint"), p["control"]),
                     "contact_positions": (("knot", "contact", "xyz"), p["contact_positions"]),
                     "contact_forces": (("step", "contact", "xyz"), p["contact_forces"]),
                     "contact_velocities": (("step", "contact", "xyz"), p["contact_velocities"]),
                     "contact_normals": (("step", "contact", "xyz"), p["contact_normals"]),
                     "gaps": (("step", "contact"), p["gaps"]), "contact_modes": (("step", "contact"), p["contact_modes"])}
        if "friction" in p:
            variables["friction"] = (("step", "contact"), p["friction"])
        coords = {"knot": p["time"], "step": p["time"][:-1]}
        attrs = {k: json.dumps(v) if isinstance(v, (dict, list)) else v for k, v in self.attrs.items() if v is not None}
        return xarray.Dataset(variables, coords=coords, attrs=attrs)


class Dataset:
    """A batch's results (the layout in this module's docstring), readable while a batch writes it."""

    def __init__(self, path: Union[str, os.PathLike]):
        import zarr
        self.path = os.fspath(path)
        if not os.path.isdir(self.path):
            raise glissade.InputError(f"{self.path}: no such dataset (a directory written by run_batch)")
        if not os.path.isfile(os.path.join(self.path, ".zgroup")) or \
                zarr.open_group(self.path, mode="r").attrs.get("glissade_dataset") != FORMAT:
            raise glissade.InputError(f"{self.path}: glissade_dataset: {FORMAT} (not a glissade batch dataset)")

    def keys(self) -> List[str]:
        """The stored runs' keys (sorted)."""
        runs = os.path.join(self.path, "runs")
        if not os.path.isdir(runs):
            return []
        return sorted(k for k in os.listdir(runs) if os.path.isfile(os.path.join(runs, k, ".zgroup")))

    def __contains__(self, key: str) -> bool:
        return os.path.isfile(os.path.join(self.path, "runs", key, ".zgroup"))

    def __len__(self) -> int:
        return len(self.keys())

    def __iter__(self):
        return iter(self.keys())

    def run(self, key: str) -> StoredRun:
        import zarr
        if key not in self:
            raise KeyError(f"{self.path}: no run {key}")
        return StoredRun(zarr.open_group(os.path.join(self.path, "runs", key), mode="r"))

    def attrs(self, key: str) -> dict:
        with open(os.path.join(self.path, "runs", key, ".zattrs"), encoding="utf-8") as f:
            return json.load(f)

    def table(self):
        """pandas.DataFrame, one row per run (index: key): the overrides (parsed as YAML), the
        status and reason, the solver summary and the scalar metrics (displacement as dx, dy, dz)."""
        import pandas
        import yaml
        rows = []
        for key in self.keys():
            a = self.attrs(key)
            row = {"key": key, "scenario": a["scenario_name"], "robot": a["robot"], "replay": a["replay"]}
            for k, v in a["overrides"]:
                row[k] = yaml.safe_load(v)
            row.update({k: a[k] for k in ("status", "reason", "solver_status", "converged", "iterations",
                                          "initial_cost", "final_cost", "wall_time")})
            m = a["metrics"]
            d = m["base_displacement"] or [None, None, None]
            row.update({"dx": d[0], "dy": d[1], "dz": d[2], "base_yaw": m["base_yaw"],
                        "lift_offs": sum(m["lift_off_count"] or []), "total_slip_distance": m["total_slip_distance"],
                        "com_cop_deviation": m["com_cop_deviation"], "max_penetration": m["max_penetration"]})
            for k, v in (a.get("replay_result") or {}).items():
                row["replay_" + k] = v
            rows.append(row)
        return pandas.DataFrame(rows).set_index("key") if rows else pandas.DataFrame()


class _Writer:
    """The only writer of a dataset's entries: stage, then rename into runs/ (first one wins)."""

    def __init__(self, path: str):
        import zarr
        self.path = path
        root = zarr.open_group(path, mode="a")
        if root.attrs.get("glissade_dataset", FORMAT) != FORMAT:
            raise glissade.InputError(f"{path}: glissade_dataset: {FORMAT} (not a glissade batch dataset)")
        if "glissade_dataset" not in root.attrs:
            root.attrs["glissade_dataset"] = FORMAT
        if "runs" not in root:
            root.create_group("runs")
        self.staging = os.path.join(path, ".staging")
        os.makedirs(self.staging, exist_ok=True)
        self._remove_abandoned_staging()

    def _remove_abandoned_staging(self):
        """Staging directories of writers on this host that no longer run (a killed batch)."""
        host = socket.gethostname()
        for name in os.listdir(self.staging):
            parts = name.split("~")
            if len(parts) == 3 and parts[0] == host and parts[1].isdigit() and not _alive(int(parts[1])):
                shutil.rmtree(os.path.join(self.staging, name), ignore_errors=True)

    def store(self, entry: dict) -> bool:
        """Writes one entry; False when the run was already stored (nothing changes then)."""
        import zarr
        final = os.path.join(self.path, "runs", entry["key"])
        if os.path.exists(final):
            return False
        stage = os.path.join(self.staging, f"{socket.gethostname()}~{os.getpid()}~{uuid.uuid4().hex}")
        group = zarr.open_group(stage, mode="w")
        for name, arrays in entry["groups"].items():
            sub = group.create_group(name)
            for array_name, array in arrays.items():
                sub.array(array_name, numpy.asarray(array), chunks=False, compressor=None)
            if name == "history":
                sub.attrs.update({"statistics": entry["attrs"]["history_fields"], "cost_parts": entry["attrs"]["cost_part_names"]})
        group.attrs.update(entry["attrs"])
        try:
            os.rename(stage, final)
        except OSError:
            shutil.rmtree(stage, ignore_errors=True)
            if os.path.isdir(final):
                return False
            raise
        return True


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def open_dataset(path: Union[str, os.PathLike]) -> Dataset:
    """Opens a dataset for reading (also while a batch is writing it)."""
    return Dataset(path)


# ---------------------------------------------------------------------------------------------
# The batch (runs on the client)

@dataclass
class BatchResult:
    """What run_batch did: keys stored now, skipped (already stored), stored as failed, and
    runs the cluster could not execute (lost: key -> reason; not stored, a rerun retries them)."""
    dataset: str
    keys: List[str]
    stored: List[str] = field(default_factory=list)
    skipped: List[str] = field(default_factory=list)
    failed: List[str] = field(default_factory=list)
    lost: Dict[str, str] = field(default_factory=dict)
    wall_time: float = 0.0

    @property
    def complete(self) -> bool:
        return not self.lost


def run_batch(runs: Sequence[Run], dataset: Union[str, os.PathLike], client=None, scheduler: Optional[str] = None,
              workers: Optional[int] = None, threads_per_run: int = 1, progress: bool = True, dashboard: bool = False,
              on_stored: Optional[Callable[[str, dict], None]] = None) -> BatchResult:
    """Runs every run not yet in `dataset` and stores each as it completes.

    client: a dask.distributed Client to use; else `scheduler` (an address such as
    "tcp://10.0.0.1:8786") is connected to; else a local cluster of `workers` processes (default:
    the CPU count, at most the number of runs) with one thread each is started and closed after.
    threads_per_run: the solver's threads inside each run. progress: a bar on stderr with done,
    failed and running runs and an ETA. dashboard: the Dask dashboard (needs the Python package
    bokeh; its address is printed). on_stored(key, attrs) is called after each run is stored.
    Every run is validated first (its scenario loaded): bad input raises InputError naming the
    file and the key before anything runs.
    """
    started = time.perf_counter()
    path = os.path.abspath(os.fspath(dataset))
    if threads_per_run < 1:
        raise ValueError("threads_per_run: >= 1")
    keys: List[str] = []
    unique: Dict[str, Run] = {}
    for run in runs:
        if not isinstance(run, Run):
            raise ValueError(f"runs: Run objects (glissade.batch.grid, Run.of), not {type(run).__name__}")
        scenario = glissade.load_scenario(run.scenario, list(run.overrides))
        if run.replay and not glissade.with_mujoco:
            raise glissade.InputError(f"{run.scenario}: replay: this glissade module was built without MuJoCo")
        key = run_key(run, scenario)
        keys.append(key)
        unique.setdefault(key, run)
    writer = _Writer(path)
    result = BatchResult(path, keys)
    pending = {k: r for k, r in unique.items() if not os.path.isdir(os.path.join(path, "runs", k))}
    result.skipped = [k for k in unique if k not in pending]
    if pending:
        if dashboard:
            try:
                import bokeh  # noqa: F401
            except ImportError:
                raise RuntimeError("dashboard: the Dask dashboard needs the Python package bokeh (>= 2.4.2), "
                                   "which is not installed") from None
        _execute(pending, writer, result, client, scheduler, workers, threads_per_run, progress, dashboard, on_stored)
    result.wall_time = time.perf_counter() - started
    return result


def _execute(pending, writer, result, client, scheduler, workers, threads, progress, dashboard, on_stored):
    from distributed import Client, LocalCluster, as_completed
    own_cluster = own_client = None
    try:
        if client is None:
            if scheduler:
                client = own_client = Client(scheduler)
            else:
                n = max(1, min(workers or os.cpu_count() or 1, len(pending)))
                own_cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                           dashboard_address=":8787" if dashboard else ":0")
                client = own_client = Client(own_cluster)
        if dashboard:
            print(f"Dask dashboard: {client.dashboard_link}", file=sys.stderr)
        tag = uuid.uuid4().hex[:8]
        futures = {client.submit(_task, run, key, threads, key=f"glissade-run-{key}-{tag}", pure=False): key
                   for key, run in pending.items()}
        bar = _progress(len(futures), progress)
        finished = as_completed(futures)
        task_keys = {f.key for f in futures}
        last_poll = 0.0
        while not finished.is_empty():
            batch = finished.next_batch(block=False)
            if not batch:
                if bar is not None and time.perf_counter() - last_poll > 0.5:
                    last_poll = time.perf_counter()
                    running = sum(1 for ks in client.processing().values() for k in ks if k in task_keys)
                    _show(bar, result, running)
                time.sleep(0.02)
                continue
            for future in batch:
                key = futures[future]
                if future.status in ("pending", "lost"):
                    finished.add(future)  # its result died with a worker before it was fetched: recomputed
                    continue
                if future.status == "finished":
                    entry = future.result()
                    if writer.store(entry):
                        result.stored.append(key)
                        if entry["attrs"]["status"] == "failed":
                            result.failed.append(key)
                        if on_stored is not None:
                            on_stored(key, entry["attrs"])
                    else:
                        result.skipped.append(key)
                else:
                    try:
                        error = future.exception()
                    except Exception as e:  # cancelled: the scheduler went away
                        error = e
                    result.lost[key] = f"{type(error).__name__}: {error}"
                future.release()
                if bar is not None:
                    bar.update(1)
                    _show(bar, result, None)
        if bar is not None:
            bar.close()
    finally:
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()


def _progress(total: int, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm
    return tqdm(total=total, unit="run", file=sys.stderr, dynamic_ncols=True)


def _show(bar, result: BatchResult, running: Optional[int]):
    done = len(result.stored) - len(result.failed)
    text = f"done {done}, failed {len(result.failed)}"
    if result.lost:
        text += f", lost {len(result.lost)}"
    if running is not None:
        bar._glissade_running = running
    remaining = bar.total - bar.n
    text += f", running {min(getattr(bar, '_glissade_running', 0), remaining)}"
    bar.set_postfix_str(text, refresh=True)


# ---------------------------------------------------------------------------------------------
# glissade sweep SCENARIO --set ... --dataset PATH [--scheduler ADDRESS]

def main(argv: Optional[Sequence[str]] = None) -> int:
    """The `glissade sweep --dataset` command (the glissade executable hands it over here)."""
    parser = argparse.ArgumentParser(prog="glissade sweep", description="One optimization per combination of "
                                     "scenario values, stored in a dataset (docs/batch.md).")
    parser.add_argument("scenario", help="scenario YAML file")
    parser.add_argument("--set", action="append", required=True, metavar="KEY=V1,V2,...",
                        help="values of a scenario key (repeat for a Cartesian product)")
    parser.add_argument("--dataset", required=True, help="the Zarr dataset (a directory; created if missing)")
    parser.add_argument("--scheduler", help="a Dask scheduler's address (default: a local cluster)")
    parser.add_argument("--jobs", type=int, default=0, help="local worker processes (default: all cores)")
    parser.add_argument("--replay", action="store_true", help="replay every plan in MuJoCo")
    parser.add_argument("--max-iterations", type=int, default=-1, help="solver iteration limit (default: the scenario's)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    try:
        if args.jobs < 0:
            raise glissade.InputError("--jobs: >= 0")
        if args.scheduler is not None and args.jobs:
            raise glissade.InputError("--jobs: local workers only (not with --scheduler)")
        runs = sweep_runs(args.scenario, args.set, args.replay, args.max_iterations)
        result = run_batch(runs, args.dataset, scheduler=args.scheduler, workers=args.jobs or None,
                           progress=not args.quiet)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"error: {args.dataset}: {e.strerror or e}", file=sys.stderr)
        return 1
    print(f"{args.dataset}: {len(result.stored)} runs stored ({len(result.failed)} failed), "
          f"{len(result.skipped)} already there, {len(result.lost)} lost")
    for key, reason in result.lost.items():
        print(f"lost {key}: {reason}", file=sys.stderr)
    return 1 if result.lost else 0


if __name__ == "__main__":
    sys.exit(main())
