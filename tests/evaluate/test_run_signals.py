"""Signals to a real run (libsumo, the shipped model): a worker killed with SIGKILL is the
machine's failure and ``--resume`` reruns it to the clean run's rows; SIGTERM to ``run``
keeps the finished records and writes the partial results, as Ctrl-C does."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from lcs_sumo.evaluate.runner import TIMING_COLUMNS
from lcs_sumo.evaluate.store import RecordStore
from lcs_sumo.paths import models_dir, routes_dir

pytestmark = pytest.mark.skipif(
    not (routes_dir() / "smoke.rou.xml").is_file()
    or not (models_dir() / "default" / "seed0" / "model.pt").is_file(),
    reason="smoke suite or shipped model missing")

#: Two smoke routes x {none, lcs} of the shipped seed 0: four real episodes.
BASE = ["--routes", "smoke", "--limit", "2", "--steering", "none,lcs", "--seeds", "0",
        "--policy", "default", "--time-cap-s", "15", "--no-media", "--no-report",
        "--no-progress"]


def _cmd(out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "lcs_sumo.run", *BASE, "--out", str(out), *extra]


def _results(out: Path) -> pd.DataFrame:
    return pd.read_csv(out / "results.csv").drop(columns=list(TIMING_COLUMNS))


def _workers(pid: int) -> list[int]:
    """The pool's worker processes: children of ``pid`` (forked, so the same command line)."""
    try:
        children = Path(f"/proc/{pid}/task/{pid}/children").read_text().split()
    except OSError:
        return []
    return [int(c) for c in children]


@pytest.fixture(scope="module")
def clean(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("clean") / "run"
    proc = subprocess.run(_cmd(out, "--workers", "2"), capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return out


def test_a_worker_killed_by_sigkill_is_rerun_by_resume(tmp_path, clean):
    out = tmp_path / "run"
    proc = subprocess.Popen(_cmd(out, "--workers", "2"), stderr=subprocess.PIPE, text=True)
    deadline, victim = time.monotonic() + 120, None
    while victim is None and time.monotonic() < deadline and proc.poll() is None:
        workers = _workers(proc.pid)
        if len(workers) == 2:  # both workers hold their first task; none has ended
            time.sleep(1.0)
            if not RecordStore(out).record_ids():
                victim = workers[0]
                os.kill(victim, signal.SIGKILL)
        time.sleep(0.05)
    assert victim is not None, "no worker to kill before the first record"
    _, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err[-2000:]
    assert "1 tasks lost to the machine" in err and "killed by signal SIGKILL" in err
    assert "INCOMPLETE" in err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False and summary["missing"] == 1 and summary["crashed"] == 0
    partial = pd.read_csv(out / "results.csv")
    assert len(partial) == 3 and not partial["status"].str.startswith("Crashed").any()

    resumed = subprocess.run(_cmd(out, "--workers", "2", "--resume"), capture_output=True,
                             text=True, timeout=600)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert "1 episodes" in resumed.stderr and "INCOMPLETE" not in resumed.stderr
    assert json.loads((out / "summary.json").read_text())["complete"] is True
    pd.testing.assert_frame_equal(_results(out), _results(clean))


def test_sigterm_keeps_finished_records_and_writes_partial_results(tmp_path, clean):
    out = tmp_path / "run"
    proc = subprocess.Popen(_cmd(out, "--workers", "1"), stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 300
    while (not RecordStore(out).valid_ids() and time.monotonic() < deadline
           and proc.poll() is None):
        time.sleep(0.05)
    assert proc.poll() is None, "the run ended before a record was written"
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err[-2000:]
    assert "INCOMPLETE" in err and "(interrupted)" in err and "Traceback" not in err
    done = sorted(RecordStore(out).valid_ids())
    assert 1 <= len(done) < 4
    partial = _results(out)
    assert partial["task_id"].tolist() == done
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False and summary["tasks"] == len(done)
    ref = _results(clean).set_index("task_id").loc[done].reset_index()
    pd.testing.assert_frame_equal(partial, ref)  # what it finished is the clean run's
