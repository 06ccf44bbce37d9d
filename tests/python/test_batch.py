"""glissade.batch: runs on a real Dask cluster into one Zarr dataset, whole entries only,
resumable, a killed worker's runs rerun elsewhere, failures stored with their reason."""
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import glissade
import glissade.batch as batch

from conftest import scenario_file

GAIT = scenario_file("emerging_gait")


def files_of(path):
    """Every file under path with its size and modification time (what a rerun must not touch)."""
    out = {}
    for directory, _, names in os.walk(path):
        for name in names:
            p = os.path.join(directory, name)
            st = os.stat(p)
            out[p] = (st.st_size, st.st_mtime_ns)
    return out


def reference(run):
    """The same run in this process, without the batch machinery."""
    return glissade.optimize_scenario(glissade.load_scenario(run.scenario, list(run.overrides)),
                                      max_iterations=run.max_iterations, threads=1)


def assert_entry_matches(stored, outcome):
    plan = outcome.plan
    for name in ("q", "v", "u", "control", "contact_positions", "contact_forces", "contact_velocities", "gaps",
                 "friction"):
        assert np.array_equal(stored.plan[name], getattr(plan, name)), name
    modes = np.array([[batch.MODE_CODES[m] for m in step] for step in plan.modes])
    assert np.array_equal(stored.plan["contact_modes"], modes)
    for field in outcome.iterations[0]:  # every solver statistic of every iteration (times: measured, not equal)
        if field.endswith("_ms"):
            assert stored.history[field].shape == (len(outcome.iterations),) and (stored.history[field] >= 0).all()
            continue
        expected = [[it["cost_parts"][n] for n in outcome.cost_parts] for it in outcome.iterations] \
            if field == "cost_parts" else [it[field] for it in outcome.iterations]
        assert np.array_equal(stored.history[field], expected), field
    assert stored.attrs["final_cost"] == outcome.final_cost
    assert stored.attrs["solver_status"] == outcome.status.description
    assert stored.attrs["iterations"] == len(outcome.iterations)


def test_grid_is_the_cartesian_product_and_keys_identify_runs():
    runs = batch.grid(GAIT, {"mu": [0.3, 0.5, 0.7], "costs.goal.base_displacement": [[0.2, 0, 0], [0.4, 0, 0]]})
    assert len(runs) == 6
    assert runs[0].overrides == (("mu", "0.3"), ("costs.goal.base_displacement", "[0.2, 0, 0]"))
    assert runs[-1].overrides == (("mu", "0.7"), ("costs.goal.base_displacement", "[0.4, 0, 0]"))
    assert runs == batch.sweep_runs(GAIT, ["mu=0.3,0.5,0.7", "costs.goal.base_displacement=[0.2, 0, 0],[0.4, 0, 0]"])
    scenario = glissade.load_scenario(GAIT)
    keys = {batch.run_key(r, scenario) for r in runs}
    assert len(keys) == 6
    assert batch.run_key(runs[0], scenario) == batch.run_key(batch.Run.of(GAIT, runs[0].overrides), scenario)
    assert batch.run_key(runs[0], scenario) != batch.run_key(batch.Run.of(GAIT, runs[0].overrides, max_iterations=3), scenario)
    with pytest.raises(ValueError, match="axis 'mu'"):
        batch.grid(GAIT, {"mu": []})
    with pytest.raises(ValueError, match="finite"):
        batch.grid(GAIT, {"mu": [float("nan")]})


def test_the_library_parses_sweep_axes():
    assert glissade.parse_sweep_axis("costs.goal.base_displacement=[0.5,0,0],[1,0,0]") == \
        ("costs.goal.base_displacement", ["[0.5,0,0]", "[1,0,0]"])
    with pytest.raises(glissade.InputError, match="--set mu="):
        glissade.parse_sweep_axis("mu=")


def test_execute_run_is_one_entry_in_this_process():
    run = batch.Run.of(GAIT, {"horizon": 0.2}, max_iterations=2)
    entry = batch.execute_run(run, "k")
    assert entry["key"] == "k" and entry["attrs"]["status"] == "ok" and entry["attrs"]["label"] == run.label == "horizon=0.2"
    outcome = reference(run)
    assert glissade.outcome_failure(outcome) == ""
    diverged = reference(batch.Run.of(GAIT, {"horizon": 0.2, "contact.ground_height": 10}, max_iterations=2))
    failure = glissade.outcome_failure(diverged)
    assert failure.startswith("solver: failed (initial rollout): ") and " 10 m inside the ground" in failure
    assert np.array_equal(entry["groups"]["plan"]["q"], outcome.plan.q)
    assert entry["groups"]["plan"]["time"][-1] == pytest.approx(0.2)
    assert entry["groups"]["history"]["cost_parts"].shape == (2, len(outcome.cost_parts))


def test_bad_input_raises_naming_file_and_key_before_anything_runs(tmp_path):
    runs = batch.grid(GAIT, {"mu": [0.5, -1.0]})
    with pytest.raises(glissade.InputError) as error:
        batch.run_batch(runs, tmp_path / "d.zarr", progress=False)
    assert error.value.file.endswith("emerging_gait.yaml") and error.value.key == "mu"
    assert not (tmp_path / "d.zarr").exists()
    with pytest.raises(glissade.InputError, match="not a glissade batch dataset|no such dataset"):
        batch.open_dataset(tmp_path)


def test_local_cluster_stores_failures_with_their_reason(tmp_path):
    path = tmp_path / "d.zarr"
    runs = [batch.Run.of(GAIT, {"horizon": 0.3}, max_iterations=3),
            batch.Run.of(GAIT, {"horizon": 0.3, "contact.ground_height": 10}, max_iterations=3),
            batch.Run.of(GAIT, {"horizon": 0.3, "robot": "../models/hopper/hopper.yaml"}, max_iterations=3),
            batch.Run.of(GAIT, {"horizon": 0.3}, max_iterations=3, replay=True)]
    result = batch.run_batch(runs, path, workers=1, progress=False)
    assert isinstance(result, batch.BatchResult) and result.dataset == str(path) and result.wall_time > 0
    assert sorted(result.stored) == sorted(result.keys) and result.failed == [result.keys[1]] and result.complete
    data = batch.open_dataset(path)
    assert isinstance(data, batch.Dataset) and len(data) == 4 and sorted(data) == data.keys() and result.keys[0] in data
    good, bad = data.run(result.keys[0]), data.run(result.keys[1])
    assert isinstance(good, batch.StoredRun) and good.key == result.keys[0] and good.overrides == {"horizon": "0.3"}
    assert good.metrics["lift_off_count"] == list(reference(runs[0]).metrics.lift_off_count) and good.replay == {}
    assert good.status == "ok" and good.reason == ""
    assert_entry_matches(good, reference(runs[0]))
    assert bad.status == "failed" and bad.reason == glissade.outcome_failure(reference(runs[1]))
    assert bad.reason.startswith("solver: failed (initial rollout): ") and " 10 m inside the ground" in bad.reason
    assert bad.plan == {} and bad.history == {} and bad.attrs["final_cost"] is None  # nothing non-finite stored
    hopper, replayed = data.run(result.keys[2]), data.run(result.keys[3])  # another robot; a MuJoCo replay
    assert hopper.attrs["robot"].endswith("hopper.yaml") and hopper.plan["q"].shape[1] == glissade.load_robot(
        hopper.attrs["robot"]).nq
    assert_entry_matches(hopper, reference(runs[2]))
    assert_entry_matches(replayed, reference(runs[3]))
    expected = glissade.track_plan(glissade.load_robot(replayed.attrs["robot"]), reference(runs[3]).plan)
    assert np.array_equal(replayed.replay["q"], expected.executed.q) and replayed.replay["time"].shape == (31,)
    assert replayed.attrs["replay_result"]["completed"] is True and replayed.attrs["replay_result"]["fell"] is False
    assert replayed.key != good.key  # the replay flag is part of the identity
    table = data.table()
    assert list(table["status"][list(result.keys)]) == ["ok", "failed", "ok", "ok"]
    assert list(table["horizon"]) == [0.3] * 4 and table["replay_completed"][result.keys[3]]
    ds = good.to_xarray()
    assert ds["q"].shape == (31, 19) and ds.attrs["status"] == "ok"
    assert ds["friction"].dims == ("step", "contact") and ds["friction"].shape == (30, 4)
    assert os.listdir(path / ".staging") == []


def start(command, log):
    return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)


@pytest.fixture
def cluster(tmp_path):
    """A dask scheduler and two dask workers (one process and one thread each) on the loopback."""
    scheduler_file = tmp_path / "scheduler.json"
    log = open(tmp_path / "cluster.log", "w")
    processes = {"scheduler": start([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                                     "--port", "0", "--no-dashboard", "--scheduler-file", str(scheduler_file)], log)}
    for name in ("w1", "w2"):
        deadline = time.time() + 60
        while not scheduler_file.exists():
            assert time.time() < deadline, (tmp_path / "cluster.log").read_text()
            time.sleep(0.1)
        processes[name] = start([sys.executable, "-m", "distributed.cli.dask_worker", "--scheduler-file", str(scheduler_file),
                                 "--host", "127.0.0.1", "--nworkers", "1", "--nthreads", "1", "--no-dashboard",
                                 "--name", name], log)
    from distributed import Client
    client = Client(scheduler_file=str(scheduler_file), timeout=60)
    client.wait_for_workers(2, timeout=60)
    yield client, processes
    client.close()
    for p in processes.values():
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
        p.wait()
    log.close()


def test_a_killed_worker_loses_nothing_and_a_rerun_recomputes_nothing(cluster, tmp_path):
    client, processes = cluster
    path = tmp_path / "grid.zarr"
    runs = batch.grid(GAIT, {"mu": [0.3, 0.6, 1.0], "costs.goal.base_displacement": [[0.1, 0, 0], [0.2, 0, 0], [0.3, 0, 0], [0.4, 0, 0]]},
                      max_iterations=12, fixed={"horizon": 0.8})
    assert len(runs) == 12
    victim = next(a for a, w in client.scheduler_info()["workers"].items() if w["name"] == "w2")
    killed = {}
    readable = []

    def on_stored(key, attrs):
        readable.append((len(batch.open_dataset(path)), len(readable) + 1))  # the dataset while it is written
        if not killed:
            processing = client.processing(workers=[victim])[victim]
            if processing:
                os.killpg(processes["w2"].pid, signal.SIGKILL)
                killed["tasks"] = list(processing)

    result = batch.run_batch(runs, path, client=client, progress=False, on_stored=on_stored)
    assert killed, "the second worker was never caught running a task"
    assert result.complete and result.failed == []
    assert sorted(result.stored) == sorted(result.keys) and len(set(result.keys)) == 12
    assert all(seen == stored for seen, stored in readable)
    entries = sorted(os.listdir(path / "runs"))  # each run once, nothing else beside the group's metadata
    assert entries == sorted([".zgroup"] + result.keys)
    assert os.listdir(path / ".staging") == []
    data = batch.open_dataset(path)
    survivor = next(a for a in client.scheduler_info()["workers"])
    for task in killed["tasks"]:  # the runs the dead worker held were computed by the other one
        key = task.split("-")[2]
        assert data.attrs(key)["worker"] == survivor
    for run, key in zip(runs, result.keys):
        assert_entry_matches(data.run(key), reference(run))

    before = files_of(path)
    again = batch.run_batch(runs, path, client=client, progress=False,
                            on_stored=lambda key, attrs: pytest.fail("a stored run was computed again"))
    assert again.stored == [] and sorted(again.skipped) == sorted(result.keys)
    assert files_of(path) == before


def test_the_python_entry_point_refuses_bad_flags(tmp_path, capsys):
    assert batch.main([GAIT, "--set", "mu=0.5", "--dataset", str(tmp_path / "d"), "--jobs", "-1"]) == 2
    assert "error: --jobs: >= 0" in capsys.readouterr().err
    assert not (tmp_path / "d").exists()


def test_the_sweep_command_runs_into_a_dataset(cli, tmp_path):
    env = dict(os.environ, GLISSADE_PYTHON=sys.executable)
    path = tmp_path / "sweep.zarr"
    command = [cli, "sweep", GAIT, "--set", "mu=0.4,0.8", "--set", "horizon=0.3", "--dataset", str(path), "--jobs", "2", "--quiet"]
    first = subprocess.run(command, capture_output=True, text=True, env=env, timeout=600)
    assert first.returncode == 0, first.stderr
    assert "2 runs stored (0 failed), 0 already there, 0 lost" in first.stdout
    table = batch.open_dataset(path).table()
    assert sorted(table["mu"]) == [0.4, 0.8] and set(table["status"]) == {"ok"}
    second = subprocess.run(command, capture_output=True, text=True, env=env, timeout=600)
    assert second.returncode == 0 and "0 runs stored (0 failed), 2 already there" in second.stdout
    bad = subprocess.run([cli, "sweep", GAIT, "--set", "mux=1", "--dataset", str(path)], capture_output=True, text=True, env=env)
    assert bad.returncode == 2 and "emerging_gait.yaml: mux" in bad.stderr
    lone = subprocess.run([cli, "sweep", GAIT, "--set", "mu=1", "--scheduler", "tcp://127.0.0.1:1"], capture_output=True, text=True)
    assert lone.returncode == 2 and "--scheduler requires --dataset" in lone.stderr
