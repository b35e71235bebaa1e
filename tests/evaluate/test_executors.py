"""One contract test over every WorkerPool implementation (as nuPlan's test_worker_pool)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

import pytest

from lcs_sumo.core.errors import LcsError, UnknownNameError
from lcs_sumo.evaluate.executors import (
    EXECUTORS,
    ProcessPool,
    SequentialPool,
    Task,
    check_executor,
    make_pool,
)


def square_or_fail(x: int) -> int:
    """Module-level (picklable) test task: fails on 3, else squares."""
    if x == 3:
        raise ValueError("three is not allowed")
    return x * x


def die_on_two(x: int) -> int:
    """Kills its own worker process on item 2."""
    if x == 2:
        os.kill(os.getpid(), signal.SIGKILL)
    return x + 100


class CountingFn:
    """A picklable callable whose per-worker state shows the worker keeps one copy."""

    def __init__(self) -> None:
        self.calls = 0

    def __call__(self, x: int) -> tuple[int, int]:
        self.calls += 1
        return os.getpid(), self.calls


def _pools():
    pools = [pytest.param(lambda: SequentialPool(), id="sequential")]
    pools.append(pytest.param(lambda: ProcessPool(2), id="process"))
    pools.append(pytest.param(lambda: ProcessPool(2, max_tasks_per_worker=2), id="process-recycle"))
    pools.append(pytest.param(_ray_pool, id="ray"))
    return pools


def _ray_pool():
    pytest.importorskip("ray")
    return make_pool("ray", 2)


@pytest.mark.parametrize("make", _pools())
def test_map_order_and_failures_become_outcomes(make):
    with make() as pool:
        items = list(range(7))
        seen = []
        outcomes = pool.map(Task(square_or_fail), items, on_outcome=seen.append)
    assert [o.index for o in outcomes] == items
    assert [o.value for o in outcomes if o.ok] == [x * x for x in items if x != 3]
    bad = outcomes[3]
    assert not bad.ok and bad.error_type == "ValueError" and "three" in bad.error
    assert "Traceback" in bad.traceback and "square_or_fail" in bad.traceback
    assert bad.status == "Crashed: ValueError: three is not allowed"
    assert sorted(o.index for o in seen) == items  # callback once per item


@pytest.mark.parametrize("make", _pools())
def test_empty_and_invalid_arguments(make):
    with make() as pool:
        assert pool.map(Task(square_or_fail), []) == []
        with pytest.raises(TypeError, match="expected a Task"):
            pool.map(square_or_fail, [1])
        with pytest.raises(TypeError, match="expected a sequence"):
            pool.map(Task(square_or_fail), iter([1]))


@pytest.mark.parametrize(
    "make",
    [pytest.param(lambda: ProcessPool(2), id="process"), pytest.param(_ray_pool, id="ray")],
)
def test_killed_worker_becomes_failed_outcome_and_rest_complete(make):
    with make() as pool:
        outcomes = pool.map(Task(die_on_two), list(range(6)))
    assert [o.index for o in outcomes] == list(range(6))
    died = outcomes[2]
    assert not died.ok and died.worker_died and died.error_type == "WorkerDied"
    assert [o.value for i, o in enumerate(outcomes) if i != 2] == [100, 101, 103, 104, 105]


def test_process_workers_keep_their_fn_and_recycle():
    with ProcessPool(1) as pool:
        values = [o.value for o in pool.map(Task(CountingFn()), list(range(4)))]
    assert len({pid for pid, _ in values}) == 1 and [c for _, c in values] == [1, 2, 3, 4]
    with ProcessPool(1, max_tasks_per_worker=2) as pool:
        values = [o.value for o in pool.map(Task(CountingFn()), list(range(4)))]
    assert len({pid for pid, _ in values}) == 2 and [c for _, c in values] == [1, 2, 1, 2]
    assert os.getpid() not in {pid for pid, _ in values}


def test_pool_and_task_validation():
    with pytest.raises(ValueError, match="max_workers"):
        ProcessPool(0)
    with pytest.raises(TypeError, match="callable"):
        Task(42)
    with pytest.raises(ValueError, match="num_cpus"):
        Task(square_or_fail, num_cpus=0)
    with pytest.raises(UnknownNameError, match="did you mean 'process'"):
        make_pool("proces")


def test_ray_missing_is_one_line_error():
    try:
        import ray  # noqa: F401

        pytest.skip("ray is installed")
    except ImportError:
        pass
    with pytest.raises(LcsError, match=r"pip install \.\[ray\]"):
        make_pool("ray", 2)


def test_executor_registry_names_and_lazy_ray():
    assert EXECUTORS.names() == ["process", "ray", "sequential"]
    assert check_executor("process") is ProcessPool
    assert check_executor("sequential") is SequentialPool
    with make_pool("sequential", 4) as pool:
        assert isinstance(pool, SequentialPool) and pool.max_workers == 1
    with pytest.raises(UnknownNameError, match="unknown executor 'threads'; known: process, "
                                               "ray, sequential"):
        check_executor("threads")
    code = ("import sys; from lcs_sumo.evaluate.executors import EXECUTORS, make_pool; "
            "make_pool('sequential').close(); EXECUTORS.check('ray'); "
            "print('lcs_sumo.evaluate.executors.ray_pool' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.stdout.strip() == "False", out.stderr


def test_check_executor_ray_missing_is_one_line_error():
    try:
        import ray  # noqa: F401

        pytest.skip("ray is installed")
    except ImportError:
        pass
    with pytest.raises(LcsError, match=r"pip install \.\[ray\]"):
        check_executor("ray")


def test_registry_style():
    """lcs_sumo.core.registry.Registry: immutable, lazy, None for names with nothing to load."""
    from lcs_sumo.core.registry import Registry

    reg = Registry("colour", {"red": "lcs_sumo.core.commands:Command", "none": None,
                              "obj": square_or_fail})
    assert reg.names() == ["none", "obj", "red"] and "red" in reg and "blue" not in reg
    assert reg.get("none") is None and reg.get("obj") is square_or_fail
    from lcs_sumo.core.commands import Command

    assert reg.get("red") is Command
    with pytest.raises(UnknownNameError, match="unknown colour 'rd'; did you mean 'red'"):
        reg.get("rd")
    with pytest.raises(TypeError):
        reg.entries()["blue"] = None  # the table is read-only
    broken = Registry("colour", {"x": "no_such_module_xyz:Thing", "y": "lcs_sumo.core:nope"})
    with pytest.raises(LcsError, match="cannot import colour module 'no_such_module_xyz'"):
        broken.get("x")
    with pytest.raises(LcsError, match="has no attribute 'nope'"):
        broken.get("y")


def test_ray_address_needs_the_ray_executor(capsys):
    from lcs_sumo.cli import main_guard
    from lcs_sumo.tools.run import main as run_main

    rc = main_guard(run_main, ["--routes", "smoke", "--limit", "1", "--ray-address",
                               "127.0.0.1:6379", "--executor", "process"])
    err = capsys.readouterr().err
    assert rc == 2 and "--ray-address only with --executor ray" in err and err.count("\n") == 1


def test_two_node_ray_cluster_gives_the_process_pool_rows(tmp_path):
    """A real two-node Ray cluster on loopback (a head and a second node joining it, both
    started and stopped here): ``--executor ray --ray-address`` gives the process pool's
    results row for row."""
    ray = pytest.importorskip("ray", reason="ray not installed (pip install -e .[ray])")
    import shutil
    import socket
    from pathlib import Path

    from lcs_sumo.evaluate.runner import TIMING_COLUMNS, RunConfig, run_tasks
    from lcs_sumo.evaluate.store import RecordStore
    from lcs_sumo.evaluate.tasks import PolicySpec, make_tasks
    from lcs_sumo.policy.models.shipped import default_checkpoints
    from lcs_sumo.routes.suite import load_suite
    from lcs_sumo.steering.spec import SteeringSpec

    found = default_checkpoints(existing_only=True)
    if not found:
        pytest.skip("no shipped checkpoint")
    cli = shutil.which("ray") or str(Path(sys.executable).with_name("ray"))
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    address = f"127.0.0.1:{port}"
    env = {**os.environ, "RAY_ENABLE_UV_RUN_RUNTIME_ENV": "0"}
    seed, ck, tb = found[0]
    tasks = make_tasks(load_suite("smoke")[:2],
                       [SteeringSpec("none"), SteeringSpec("lcs", (("gamma", 0.1),))],
                       [PolicySpec(seed, str(ck), str(tb))],
                       episode={"time_cap_s": 20.0, "capture_frames": False})
    try:
        subprocess.run([cli, "start", "--head", "--node-ip-address=127.0.0.1", f"--port={port}",
                        "--num-cpus=1", "--include-dashboard=false", "--disable-usage-stats"],
                       check=True, env=env, capture_output=True, timeout=180)
        subprocess.run([cli, "start", f"--address={address}", "--node-ip-address=127.0.0.1",
                        "--num-cpus=1", "--disable-usage-stats"],
                       check=True, env=env, capture_output=True, timeout=180)
        # the cluster has both nodes, one CPU each: the run's two one-CPU actors need both
        ray.init(address=address, log_to_driver=False)
        alive = [n for n in ray.nodes() if n["Alive"]]
        assert len(alive) == 2 and ray.cluster_resources().get("CPU") == 2.0
        ray.shutdown()
        rows = {}
        for name, extra in (("process", {}), ("ray", {"ray_address": address})):
            out = tmp_path / name
            run_tasks(RunConfig(suite="smoke", tasks=tasks, out_dir=out, executor=name,
                                workers=2, progress=False, report=False, media=False, **extra))
            rows[name] = {r["row"]["task_id"]: r["row"] for r in RecordStore(out).load_records()}
        assert len(rows["ray"]) == len(tasks) == len(rows["process"])
        for tid, row in rows["process"].items():
            got = rows["ray"][tid]
            for key, value in row.items():
                if key not in TIMING_COLUMNS:
                    assert got[key] == value, (tid, key)
    finally:
        if ray.is_initialized():
            ray.shutdown()
        subprocess.run([cli, "stop", "--force"], env=env, capture_output=True, timeout=120)
