"""The run CLI refuses bad input before any simulation: one line on stderr, exit 2."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from lcs_sumo.routes.suite import RouteSpec, write_suite

BUILTIN = ("none", "cfg_action", "cfg_latent", "lcs", "lcs_uncond")


def _run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "lcs_sumo.run", *args], capture_output=True,
                          text=True, timeout=120, cwd=cwd)


@pytest.fixture(scope="module")
def suite(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("suite") / "tiny.rou.xml"
    write_suite([RouteSpec("t0", "grid_tls", ("a", "b"), "none", "light", 0, "eval")], path)
    return path


def _one_line_error(proc: subprocess.CompletedProcess, *needles: str) -> str:
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert "Traceback" not in proc.stderr
    for needle in needles:
        assert needle in lines[0]
    return lines[0]


def test_unknown_variant(suite, tmp_path):
    proc = _run("--routes", str(suite), "--steering", "none,lsc", "--out", str(tmp_path / "o"))
    _one_line_error(proc, "unknown steering variant 'lsc'", "did you mean 'lcs'")
    assert not (tmp_path / "o").exists()


def test_unknown_suite(tmp_path):
    proc = _run("--routes", "no_such_suite", "--out", str(tmp_path / "o"))
    _one_line_error(proc, "no_such_suite")


def test_missing_checkpoint(suite, tmp_path):
    ckpt = tmp_path / "missing" / "model.pt"
    proc = _run("--routes", str(suite), "--steering", "none", "--ckpt", str(ckpt),
                "--out", str(tmp_path / "o"))
    _one_line_error(proc, "checkpoint", str(ckpt))
    assert not (tmp_path / "o").exists()


def test_bad_options_are_one_line_errors(suite, tmp_path):
    _one_line_error(_run("--routes", str(suite), "--executor", "threads"), "unknown executor")
    _one_line_error(_run("--routes", str(suite), "--executor", "proces"),
                    "unknown executor 'proces'; did you mean 'process'?")
    _one_line_error(_run("--routes", str(suite), "--steering", "none", "--backend", "torchscrpt"),
                    "unknown model backend 'torchscrpt'; did you mean 'torchscript'?")
    _one_line_error(_run("--routes", str(suite), "--steering", "none", "--backend", "onnx"),
                    "unknown model backend 'onnx'; known: auto, deterministic, eager, "
                    "onnxruntime, torchscript")
    _one_line_error(_run("--routes", str(suite), "--steering", "none", "--deterministic",
                         "--backend", "eager"), "--deterministic alone")
    _one_line_error(_run("--routes", str(suite), "--seeds", "0,x"), "integers")
    _one_line_error(_run("--routes", str(suite), "--limit", "0"), "--limit")
    try:
        import ray  # noqa: F401
    except ImportError:
        _one_line_error(_run("--routes", str(suite), "--executor", "ray"), "pip install .[ray]")


def test_list_steering_lists_the_builtin_variants_and_parameters():
    proc = _run("--list-steering")
    assert proc.returncode == 0, proc.stderr
    lines = [line for line in proc.stdout.splitlines() if line.strip()]
    names = {line.split()[0] for line in lines}
    assert set(BUILTIN) <= names
    assert all("lcs_sumo" in line for line in lines if line.split()[0] in BUILTIN)
    by_name = {line.split()[0]: line for line in lines}
    assert by_name["lcs"].endswith("gamma: float = 0.1, centroids: str = all")
    assert by_name["cfg_latent"].endswith("w: float = 3, batched: bool = false")


def test_misspelt_spec_key_names_the_valid_one():
    """The spec is checked before anything else: one line naming gamma, exit 2."""
    proc = _run("--routes", "smoke", "--steering", "lcs:gama=0.2")
    line = _one_line_error(proc, "unknown parameter 'gama'", "valid parameters: centroids, gamma",
                           "did you mean 'gamma'?")
    assert line == ("error: unknown parameter 'gama' for steering variant 'lcs'; valid "
                    "parameters: centroids, gamma; did you mean 'gamma'?")
    _one_line_error(_run("--routes", "smoke", "--steering", "cfg_action:w=two"),
                    "cfg_action: expected w to be a number, got 'two'")
    _one_line_error(_run("--routes", "smoke", "--steering", "lcs,lcsx:gamma=1"),
                    "unknown steering variant 'lcsx'; did you mean 'lcs'?")


def test_spec_carried_through_a_real_smoke_run(tmp_path):
    """Specs cross the process pool inside the tasks; the workers rebuild the variants with
    them; ids, results and records carry the parameters."""
    import json

    import pandas as pd

    from lcs_sumo.policy.models.shipped import default_checkpoints

    if not default_checkpoints(existing_only=True):
        pytest.skip("no shipped checkpoints")
    out = tmp_path / "run"
    proc = _run("--routes", "smoke", "--steering", "lcs:gamma=0.2,cfg_action:w=2", "--seeds",
                "0", "--policy", "default", "--limit", "1", "--no-media", "--workers", "2", "--no-progress",
                "--no-report", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    df = pd.read_csv(out / "results.csv").set_index("variant")
    assert sorted(df["task_id"]) == ["smoke_00_grid_tls__cfg_action__w2__s0",
                                     "smoke_00_grid_tls__lcs__gamma0.2__s0"]
    assert df.loc["lcs", "param_gamma"] == 0.2 and df.loc["cfg_action", "param_w"] == 2.0
    assert pd.isna(df.loc["lcs", "param_w"]) and pd.isna(df.loc["cfg_action", "param_gamma"])
    assert "param_batched" not in df.columns
    for variant, config in (("lcs", {"name": "lcs", "gamma": 0.2, "centroids": "all"}),
                            ("cfg_action", {"name": "cfg_action", "w": 2.0, "batched": False})):
        rec = json.loads((out / "records" / f"{df.loc[variant, 'task_id']}.json").read_text())
        assert not rec["status"].startswith("Crashed"), rec["status"]
        assert rec["result"]["meta"]["driver"]["steering"] == config
    run = json.loads((out / "run.json").read_text())
    assert sorted(run["steering"]) == [
        "cfg_action:w=2", "lcs:gamma=0.2"]
    # where its time went, from the records alone
    proc = subprocess.run([sys.executable, "-m", "lcs_sumo.bench", "--breakdown", str(out),
                           "--json"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    b = json.loads(proc.stdout)
    recs = [json.loads(f.read_text())["result"] for f in (out / "records").glob("*.json")]
    busy = sum(r["meta"]["phase_ms_per_step"][k] * r["steps"] / 1e3 for r in recs
               for k in ("sumo_step", "driver"))
    assert b["episodes"] == 2 and b["workers"] == 2 and sorted(b["by_row"]) == ["cfg_action", "lcs"]
    assert b["floor_s"] == pytest.approx(busy / 2) and 0 < b["floor_s"] < b["episodes_over_workers_s"]
    assert b["by_row"]["cfg_action"]["ms_per_step"]["driver"] > b["by_row"]["lcs"]["ms_per_step"]["driver"]


def test_run_json_names_the_machines_and_a_resume_on_another_cpu_says_so(tmp_path):
    """Learned policies' per-route results differ between CPU kinds (their kernels round
    differently), so each folder lists the machines its records came from."""
    import json

    from lcs_sumo.evaluate.machine import machine_info

    out = tmp_path / "o"
    args = ("--routes", "smoke", "--limit", "1", "--steering", "none", "--policy", "expert",
            "--no-media", "--no-report", "--workers", "1", "--no-progress", "--out", str(out))
    first = _run(*args)
    assert first.returncode == 0, first.stderr[-1500:]
    assert "note:" not in first.stderr
    here = machine_info()
    meta = json.loads((out / "run.json").read_text())
    assert meta["machines"] == [here] and here["cpu"] and here["packages"]["onnxruntime"]
    same = _run(*args, "--resume")
    assert same.returncode == 0 and "note:" not in same.stderr, same.stderr[-1500:]
    assert json.loads((out / "run.json").read_text())["machines"] == [here]
    other = dict(here, cpu="Some Other CPU", isa="avx2" if here["isa"] != "avx2" else "avx")
    meta["machines"] = [other]
    (out / "run.json").write_text(json.dumps(meta))
    moved = _run(*args, "--resume")
    assert moved.returncode == 0, moved.stderr[-1500:]
    notes = [ln for ln in moved.stderr.splitlines() if ln.startswith("note: records")]
    assert len(notes) == 1 and "Some Other CPU" in notes[0] and here["cpu"] in notes[0]
    assert json.loads((out / "run.json").read_text())["machines"] == [other, here]


def test_resume_refuses_records_of_another_checkpoint(tmp_path):
    """A retrained checkpoint at the same path must not mix into the old records."""
    import shutil

    repo = Path(__file__).resolve().parents[2]
    ck = tmp_path / "m"
    ck.mkdir()
    for name in ("model.pt", "centroids.pt"):
        shutil.copy(repo / "models" / "default" / "seed0" / name, ck / name)
    out = tmp_path / "o"
    args = ("--routes", "smoke", "--limit", "1", "--steering", "none", "--policy", "default",
            "--ckpt", str(ck / "model.pt"), "--no-media", "--no-report", "--workers", "1",
            "--no-progress", "--out", str(out))
    first = _run(*args, cwd=repo)
    assert first.returncode == 0, first.stderr[-1500:]
    assert len(list((out / "records").glob("*.json"))) == 1
    assert _run(*args, "--resume", cwd=repo).returncode == 0  # same files: resumes
    for name in ("model.pt", "centroids.pt"):  # "retrained": another seed's weights
        shutil.copy(repo / "models" / "default" / "seed1" / name, ck / name)
    _one_line_error(_run(*args, "--resume", cwd=repo), "to hold results of", "sha256",
                    "use a new --out")
    assert len(list((out / "records").glob("*.json"))) == 1


def test_dry_run_lists_the_tasks_with_count_and_estimate_and_runs_nothing(tmp_path):
    out = tmp_path / "o"
    proc = _run("--routes", "smoke", "--steering", "none,lcs", "--seeds", "0", "--workers", "2",
                "--dry-run", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.strip().splitlines()
    ids, count, estimate = lines[:-2], lines[-2], lines[-1]
    assert len(ids) == 6 * 2 + 6  # 6 routes x {none, lcs} on seed 0, and the expert once each
    assert sum("__expert__none__s0" in i for i in ids) == 6
    assert sum(i.endswith("__lcs__gamma0.1__s0") for i in ids) == 6
    assert count.startswith("18 tasks on 6 routes into ")
    minutes = float(estimate.split()[1])
    assert estimate.startswith("estimated ") and " min on 2 worker(s)" in estimate
    assert 0 < minutes < 10 and "reports/reference/results.csv" in estimate
    assert not out.exists()


def test_dry_run_of_a_resume_lists_only_what_is_missing(tmp_path):
    """A reference task id costs its own recorded time; a --resume lists only the tasks
    without a valid record."""
    import json

    out = tmp_path / "o"
    argv = ["--routes", "town_all", "--limit", "1", "--steering", "none,lcs", "--seeds", "0",
            "--policy", "default", "--dry-run", "--out", str(out)]
    proc = _run(*argv)
    assert proc.returncode == 0, proc.stderr
    ids = proc.stdout.strip().splitlines()[:-2]
    assert len(ids) == 2 and "(2 of 2 tasks at their own time there" in proc.stdout
    (out / "records").mkdir(parents=True)
    done, todo = ids
    (out / "records" / f"{done}.json").write_text(json.dumps(
        {"version": 1, "task_id": done, "status": "Completed", "task": {}, "row": {}}))
    (out / "records" / f"{todo}.json").write_text("{")  # a partial record: still to run
    proc = _run(*argv, "--resume")
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.strip().splitlines()
    assert lines[0] == todo and lines[1].startswith("1 tasks on 1 routes into ")
    assert lines[1].endswith("(1 already recorded)")


def test_expert_with_a_steering_variant_is_an_error_naming_what_it_accepts(tmp_path):
    out = tmp_path / "o"
    line = _one_line_error(_run("--routes", "smoke", "--policy", "expert", "--steering", "lcs",
                                "--out", str(out)), "--policy expert", "only the variant none",
                           "got lcs:gamma=0.1")
    assert "--policy default,expert" in line
    _one_line_error(_run("--routes", "smoke", "--policy", "expert", "--steering", "none,cfg_action",
                         "--out", str(out)), "got cfg_action:w=3")
    assert not out.exists()
    # the default steering list on the expert alone: its one unsteered run per route
    proc = _run("--routes", "smoke", "--policy", "expert", "--dry-run", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    ids = proc.stdout.strip().splitlines()[:-2]
    assert len(ids) == 6 and all(i.endswith("__expert__none__s0") for i in ids)


def test_out_that_is_a_file_is_one_line_error(tmp_path):
    f = tmp_path / "afile"
    f.write_text("x")
    line = _one_line_error(_run("--routes", "smoke", "--steering", "none", "--out", str(f)),
                           "--out to be a folder", "existing file")
    assert "Errno" not in line
    _one_line_error(_run("--routes", "smoke", "--steering", "none", "--out", str(f / "sub")),
                    f"under the existing file '{f}'")
    assert f.read_text() == "x"
