"""Runner machinery: atomic records, resume, crashes and killed workers become rows.

The episode here is a small deterministic module-level function (no SUMO): these tests are
about the store, the pool and resume, not about driving (tests/test_e2e_smoke.py drives).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import zlib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from lcs_sumo.core.errors import LcsError, SimulationError
from lcs_sumo.evaluate.runner import TIMING_COLUMNS, RunConfig, run_tasks
from lcs_sumo.evaluate.store import RecordStore
from lcs_sumo.evaluate.tasks import PolicySpec, make_tasks, task_id
from lcs_sumo.core.records import TRACE_COLUMNS, EpisodeResult, Infraction
from lcs_sumo.routes.suite import RouteSpec

ROUTES = [RouteSpec(f"r{i}", "grid_tls", ("a", "b"), "turn_left", "light", i, "eval") for i in range(5)]
VARIANTS = [("none", {}), ("lcs", {"gamma": 0.1})]
POLICIES = [PolicySpec(0, "m0.pt", "c0.pt"), PolicySpec(1, "m1.pt", "c1.pt")]


def fake_episode(task) -> EpisodeResult:
    """Deterministic stand-in for run_episode; env vars make it raise, die or log calls."""
    rid = task.route.route_id
    calls = os.environ.get("LCS_TEST_CALLS")
    if calls:
        Path(calls, f"{task.task_id}.{os.getpid()}.{os.urandom(4).hex()}").touch()
    if rid == os.environ.get("LCS_TEST_RAISE_ROUTE"):
        raise SimulationError(f"libsumo died on {rid}")
    if rid == os.environ.get("LCS_TEST_OOM_ROUTE"):
        raise MemoryError()
    if task.task_id == os.environ.get("LCS_TEST_KILL_TASK"):
        os.kill(os.getpid(), signal.SIGKILL)
    if os.environ.get("LCS_TEST_SLEEP_S"):
        time.sleep(float(os.environ["LCS_TEST_SLEEP_S"]))
    gate = os.environ.get("LCS_TEST_GATE_DIR")
    if gate:  # once 4 records exist, hold further tasks (up to 8 s) so Ctrl-C lands mid-run;
        # the runner lets running tasks finish after Ctrl-C, so the hold must end by itself
        t_end = time.monotonic() + 8
        while len(list(Path(gate).glob("*.json"))) >= 4 and time.monotonic() < t_end:
            time.sleep(0.05)
    h = zlib.crc32(task.task_id.encode())
    n = 40
    t = np.arange(n) * 0.05
    trace = {c: np.zeros(n) for c in TRACE_COLUMNS}
    trace.update(t=t, x=t * 5.0, speed=np.full(n, 5.0), route_s=t * 5.0,
                 bg_mean_speed=np.full(n, 6.0), on_route_lanes=np.ones(n), command=np.full(n, 4.0))
    rc = float(h % 101)
    infr = [Infraction("collision_vehicle", 1.0, 0.0, 0.0, "v1")] if h % 3 == 0 else []
    return EpisodeResult(
        route_id=rid, town=task.route.town, scenario=task.route.scenario,
        status="Completed" if rc == 100 else "Failed: agent_blocked", rc=rc,
        route_length_m=10.0, distance_driven_m=10.0, distance_outside_lanes_m=0.0,
        infractions=infr, latency_ms=[1.0, 2.0], sim_time_s=2.0, wall_time_s=0.01, steps=n,
        meta={"held_out": False}, trace=trace,
    )


def _config(out: Path, **kw) -> RunConfig:
    tasks = make_tasks(ROUTES, VARIANTS, POLICIES)
    base = dict(suite="test", tasks=tasks, out_dir=out, executor="sequential", workers=1,
                progress=False, report=False, media=False, episode_fn=fake_episode)
    return RunConfig(**(base | kw))


def _results(out: Path) -> pd.DataFrame:
    df = pd.read_csv(out / "results.csv")
    return df.drop(columns=[c for c in TIMING_COLUMNS if c in df.columns])


def _calls(d: Path) -> list[str]:
    return sorted(p.name.split(".")[0] for p in d.iterdir())


@pytest.fixture
def calls_dir(tmp_path, monkeypatch):
    d = tmp_path / "calls"
    d.mkdir()
    monkeypatch.setenv("LCS_TEST_CALLS", str(d))
    return d


def test_task_ids_are_deterministic_and_only_carry_used_params():
    assert task_id("r1", "lcs", {"gamma": 0.1}, 2) == "r1__lcs__gamma0.1__s2"
    assert task_id("r1", "none", {}, 0) == "r1__none__s0"
    assert task_id("r/1", "pkg.mod:Cls", {"w": 3.0}, 0) == "r-1__pkg.mod-Cls__w3__s0"
    tasks = make_tasks(ROUTES, VARIANTS, POLICIES)
    ids = [t.task_id for t in tasks]
    assert ids == sorted(ids) and len(set(ids)) == len(ROUTES) * len(VARIANTS) * len(POLICIES)
    with pytest.raises(LcsError, match="distinct task ids"):
        make_tasks(ROUTES[:1] + [RouteSpec("r0", "other", ("x",), "s", "light", 9, "eval")],
                   VARIANTS, POLICIES)


def test_store_atomic_write_and_invalid_records(tmp_path):
    store = RecordStore(tmp_path)
    rec = {"status": "Completed", "task": {"a": 1}, "row": {"ds": float("nan"), "x": np.int64(3)}}
    store.write_record("t1", rec)
    got = store.read_record("t1")
    assert got["row"] == {"ds": None, "x": 3} and got["task_id"] == "t1"
    assert not list(store.records_dir.glob(".*tmp"))  # no temporary left behind
    store.record_path("t2").write_text('{"version": 1, "task_id": "t2", "stat')  # partial
    store.record_path("t3").write_text(json.dumps({"version": 1, "task_id": "other",
                                                   "status": "x", "task": {}, "row": {}}))
    (store.records_dir / ".t4.json.123.tmp").write_text("{}")
    assert store.read_record("t2") is None and store.read_record("t3") is None
    assert store.record_ids() == ["t1", "t2", "t3"] and store.valid_ids() == {"t1"}
    with pytest.raises(ValueError, match="missing"):
        store.write_record("t5", {"status": "x"})
    store.write_trace("t1", {"t": np.arange(3.0)})
    np.testing.assert_array_equal(store.read_trace("t1")["t"], np.arange(3.0))
    assert store.read_trace("nope") is None


def test_exception_becomes_crashed_row_with_log_and_suite_goes_on(tmp_path, monkeypatch):
    monkeypatch.setenv("LCS_TEST_RAISE_ROUTE", "r2")
    out = tmp_path / "run"
    outcome = run_tasks(_config(out))
    df = pd.read_csv(out / "results.csv")
    assert len(df) == 20 and df["task_id"].tolist() == sorted(df["task_id"])
    crashed = df[df["route_id"] == "r2"]
    assert (crashed["status"] == "Crashed: SimulationError: libsumo died on r2").all()
    assert (crashed["ds"] == 0).all() and (df[df["route_id"] != "r2"]["status"].str.startswith(
        ("Completed", "Failed"))).all()
    log = (out / "logs" / "r2__none__s0.log").read_text()
    assert "Traceback" in log and "libsumo died on r2" in log
    assert (out / "traces" / "r0__none__s0.npz").is_file()
    assert (out / "results.parquet").is_file()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] and summary["crashed"] == 4 and outcome.complete
    assert set(summary["variants"]) == {"none", "lcs"}
    with pytest.raises(LcsError, match="--resume"):
        run_tasks(_config(out))


def test_resume_skips_valid_and_reruns_corrupt_and_missing(tmp_path, calls_dir):
    out = tmp_path / "run"
    run_tasks(_config(out))
    first = _results(out)
    assert len(_calls(calls_dir)) == 20
    for p in calls_dir.iterdir():
        p.unlink()
    store = RecordStore(out)
    store.record_path("r1__lcs__gamma0.1__s1").write_text("{not json")
    store.record_path("r3__none__s0").unlink()
    outcome = run_tasks(_config(out, resume=True))
    assert _calls(calls_dir) == ["r1__lcs__gamma0", "r3__none__s0"]  # name cut at the dot
    assert outcome.ran == 2 and outcome.skipped == 18
    pd.testing.assert_frame_equal(_results(out), first)


def test_killed_worker_leaves_no_result_and_resume_gives_uninterrupted_results(tmp_path,
                                                                              monkeypatch,
                                                                              capfd):
    ref = tmp_path / "ref"
    run_tasks(_config(ref, executor="process", workers=2))
    monkeypatch.setenv("LCS_TEST_KILL_TASK", "r1__none__s1")
    out = tmp_path / "run"
    outcome = run_tasks(_config(out, executor="process", workers=2))
    assert "1 tasks lost to the machine" in capfd.readouterr().err
    df = pd.read_csv(out / "results.csv").set_index("task_id")
    assert "r1__none__s1" not in df.index and len(df) == 19
    assert df["status"].str.startswith(("Completed", "Failed")).all()
    assert not outcome.complete and outcome.summary["missing"] == 1
    assert outcome.summary["missing_tasks"][0]["route_id"] == "r1"
    assert "SIGKILL" in (out / "logs" / "r1__none__s1.log").read_text()
    monkeypatch.delenv("LCS_TEST_KILL_TASK")
    outcome = run_tasks(_config(out, executor="process", workers=2, resume=True))
    assert outcome.ran == 1 and outcome.complete
    pd.testing.assert_frame_equal(_results(out), _results(ref))


def test_out_of_memory_is_the_machines_and_an_exit_code_the_tasks(tmp_path, monkeypatch):
    from lcs_sumo.evaluate.executors.base import TaskOutcome, died_outcome

    assert died_outcome(0, "killed by signal SIGKILL").machine_failure
    assert died_outcome(0, "RayActorError: The actor died unexpectedly").machine_failure
    assert not died_outcome(0, "exited with code 3").machine_failure
    assert TaskOutcome(0, ok=False, error_type="MemoryError").machine_failure
    assert not TaskOutcome(0, ok=False, error_type="SimulationError").machine_failure
    monkeypatch.setenv("LCS_TEST_OOM_ROUTE", "r3")
    out = tmp_path / "run"
    outcome = run_tasks(_config(out))
    assert outcome.summary["missing"] == 4 and not outcome.complete
    assert not any(RecordStore(out).record_path(t).exists() for t in
                   ("r3__none__s0", "r3__none__s1", "r3__lcs__gamma0.1__s0"))
    assert "MemoryError" in (out / "logs" / "r3__none__s0.log").read_text()
    monkeypatch.delenv("LCS_TEST_OOM_ROUTE")
    assert run_tasks(_config(out, resume=True)).ran == 4


def test_resume_reruns_a_killed_workers_crashed_record_of_earlier_versions(tmp_path):
    ref = tmp_path / "ref"
    run_tasks(_config(ref))
    out = tmp_path / "run"
    run_tasks(_config(out))
    store = RecordStore(out)
    record = store.read_record("r1__none__s1")
    record["status"] = record["row"]["status"] = "Crashed: WorkerDied: killed by signal SIGKILL"
    store.write_record("r1__none__s1", record)
    raised = store.read_record("r2__none__s0")
    raised["status"] = raised["row"]["status"] = "Crashed: SimulationError: libsumo died"
    store.write_record("r2__none__s0", raised)
    from lcs_sumo.evaluate.runner import finalize

    summary = finalize(out, _config(out).tasks, report=False)
    assert not summary["complete"] and summary["missing"] == 1 and summary["crashed"] == 1
    outcome = run_tasks(_config(out, resume=True))
    assert outcome.ran == 1 and outcome.complete  # the policy's crash stays a result
    df = _results(out).set_index("task_id")
    assert df.loc["r2__none__s0", "status"] == "Crashed: SimulationError: libsumo died"
    pd.testing.assert_frame_equal(df.drop(index="r2__none__s0"),
                                  _results(ref).set_index("task_id").drop(index="r2__none__s0"))


_KILLED_RUN = """
import sys; sys.path.insert(0, {tests!r})
from pathlib import Path
from test_runner import _config
from lcs_sumo.evaluate.runner import run_tasks
run_tasks(_config(Path({out!r})))
"""


def test_resume_after_killed_run_equals_uninterrupted_run(tmp_path, calls_dir):
    ref = tmp_path / "ref"
    run_tasks(_config(ref))
    for p in calls_dir.iterdir():
        p.unlink()
    out = tmp_path / "run"
    env = dict(os.environ, LCS_TEST_KILL_TASK="r2__lcs__gamma0.1__s1")  # sequential: kills the run
    code = _KILLED_RUN.format(tests=str(Path(__file__).parent), out=str(out))
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, timeout=120)
    assert proc.returncode == -signal.SIGKILL
    before = RecordStore(out).valid_ids()
    assert 0 < len(before) < 20 and not (out / "results.csv").exists()
    outcome = run_tasks(_config(out, resume=True))
    assert outcome.ran == 20 - len(before) and outcome.complete
    df = _results(out)
    assert df["task_id"].is_unique and len(df) == 20
    pd.testing.assert_frame_equal(df, _results(ref))


def test_sweep_values_share_one_store_and_are_summarised_apart(tmp_path):
    from lcs_sumo.evaluate.sweep import plot_sweep_table, sweep_table
    from lcs_sumo.evaluate.runner import results_frame

    out = tmp_path / "sweep"
    variants = [("lcs", {"gamma": g}) for g in (0.1, 0.5)]
    tasks = make_tasks(ROUTES[:3], variants, POLICIES[:1])
    run_tasks(_config(out, tasks=tasks[:3]))  # a part first, the rest on resume
    outcome = run_tasks(_config(out, tasks=tasks, resume=True))
    assert outcome.ran == 3 and outcome.complete
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["variants"]) == {"lcs[gamma=0.1]", "lcs[gamma=0.5]"}
    df = results_frame(RecordStore(out), tasks)
    table = sweep_table(df, tasks, "gamma")
    assert table["gamma"].tolist() == [0.1, 0.5] and table["tasks"].tolist() == [3, 3]
    for g, row in zip((0.1, 0.5), table.itertuples()):
        ds = df[df["param_gamma"] == g]["ds"].mean()
        assert row.ds == pytest.approx(ds)
    assert plot_sweep_table(table, "gamma", out / "plots" / "sweep.png").stat().st_size > 0
    assert plot_sweep_table(table, "gamma", out / "plots" / "sweep2.png", df).stat().st_size > 0


_INTERRUPTED_RUN = """
import sys; sys.path.insert(0, {tests!r})
from pathlib import Path
from test_runner import _config
from lcs_sumo.evaluate.runner import run_tasks
outcome = run_tasks(_config(Path({out!r}), executor="process", workers=2))
sys.exit(130 if outcome.interrupted else 0)
"""


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["ctrl_c", "sigterm"])
def test_an_interrupt_keeps_records_and_writes_partial_results_flagged_incomplete(tmp_path,
                                                                                   signum):
    out = tmp_path / "run"
    env = dict(os.environ, LCS_TEST_SLEEP_S="0.2", LCS_TEST_GATE_DIR=str(out / "records"))
    code = _INTERRUPTED_RUN.format(tests=str(Path(__file__).parent), out=str(out))
    # a shell's Ctrl-C reaches a process with the default disposition; do not inherit
    # whatever the test process has (an ignored SIGINT survives exec)
    proc = subprocess.Popen([sys.executable, "-c", code], env=env, stderr=subprocess.PIPE,
                            text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 60
    while len(RecordStore(out).valid_ids()) < 4 and time.monotonic() < deadline:
        time.sleep(0.05)
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "INCOMPLETE" in err and "--resume" in err
    summary = json.loads((out / "summary.json").read_text())
    df = pd.read_csv(out / "results.csv")
    kept = RecordStore(out).valid_ids()
    assert not summary["complete"] and summary["missing"] == 20 - len(kept) > 0
    assert set(df["task_id"]) == kept and len(kept) >= 4
    outcome = run_tasks(_config(out, resume=True))
    assert outcome.complete and outcome.ran == 20 - len(kept)


def test_worker_loads_each_policy_once_across_route_cycles(monkeypatch, tmp_path):
    """Tasks come route by route through every (variant, seed): the default job's 12 pairs
    must each load once per worker, not once per task (a small FIFO cache thrashed)."""
    from types import SimpleNamespace

    import lcs_sumo.steering.steered_driver as steered_driver
    from lcs_sumo.evaluate.tasks import EpisodeWorker
    from lcs_sumo.policy.registry import PolicyRegistry
    from lcs_sumo.steering.registry import SteeringRegistry

    loads = []
    monkeypatch.setattr(steered_driver, "load_policy",
                        lambda ck, tb, name, reg, backend="auto", **kw:
                        loads.append((ck, name)) or SimpleNamespace(info={}))
    variants = [("none", {}), ("cfg_action", {"w": 3.0}), ("cfg_latent", {"w": 3.0}),
                ("lcs", {"gamma": 0.1})]
    policies = [PolicySpec(s, f"m{s}.pt", f"c{s}.pt") for s in range(3)]
    worker = EpisodeWorker(str(tmp_path), steering_registry=SteeringRegistry(),
                           policy_registry=PolicyRegistry())
    tasks = make_tasks(ROUTES, variants, policies)
    drivers = [worker.driver(t) for t in tasks]
    assert len(loads) == 12 and len(set(loads)) == 12
    assert len({id(d) for d in drivers}) == 12


def test_forked_workers_do_not_hang_after_parent_used_thread_pools(tmp_path):
    """Forked workers whose parent already ran torch's and OpenCV's thread pools (as pytest's
    process, or a notebook, has) must still start, load a policy and finish. Setting
    cv2.setNumThreads inside such a worker hung it forever."""
    script = f"""
import sys
sys.path.insert(0, {str(Path(__file__).parent)!r})
import cv2, numpy as np, torch
from lcs_sumo.evaluate.executors.process import ProcessPool
from lcs_sumo.evaluate.executors.base import Task
from lcs_sumo.evaluate.tasks import EpisodeWorker, make_tasks
from lcs_sumo.policy.models.model import DrivingPolicy
from test_runner import ROUTES, VARIANTS, POLICIES, fake_episode
img = np.random.rand(1500, 1500).astype(np.float32)
cv2.warpAffine(img, np.float32([[1, 0, 1], [0, 1, 1]]), (1500, 1500))  # OpenCV pool up
m = DrivingPolicy().eval()
with torch.no_grad():
    m.encode(torch.zeros(8, 8, 96, 96, dtype=torch.uint8), torch.zeros(8), torch.zeros(8, dtype=torch.long))
worker = EpisodeWorker({str(tmp_path)!r}, episode_fn=fake_episode)
tasks = make_tasks(ROUTES[:2], VARIANTS, POLICIES[:1])
outs = ProcessPool(2).map(Task(worker), tasks)
print("done", sum(o.ok for o in outs))
"""
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "done 4" in proc.stdout
