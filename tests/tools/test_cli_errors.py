"""Bad input to every CLI: one ``error:`` line on stderr, exit 2, no traceback, nothing run.

Most cases call ``main`` in-process through ``lcs_sumo.cli.main_guard`` (torch imports once);
a few run ``python -m`` in a subprocess to check the real entry points and exit codes.
"""

from __future__ import annotations

import importlib
import json
import os
import pickle
import subprocess
import sys
from pathlib import Path

import pytest

from lcs_sumo.cli import ENTRY_MODULES, main_guard

VALID = ('<param key="town" value="grid_tls"/><param key="scenario" value="none"/>'
         '<param key="density" value="light"/><param key="seed" value="1"/>'
         '<param key="split" value="eval"/>')


def _netconvert(d: Path, name: str, edge_attrs: str) -> Path:
    (d / f"{name}.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/>'
                                       '<node id="b" x="300" y="0"/></nodes>')
    (d / f"{name}.edg.xml").write_text(f'<edges><edge id="ab" from="a" to="b" {edge_attrs}/>'
                                       '</edges>')
    exe = os.path.join(os.path.dirname(sys.executable), "netconvert")
    out = d / f"{name}.net.xml"
    subprocess.run([exe, "-n", str(d / f"{name}.nod.xml"), "-e", str(d / f"{name}.edg.xml"),
                    "-o", str(out)], check=True, capture_output=True, timeout=60)
    return out


@pytest.fixture(scope="module")
def g(tmp_path_factory) -> Path:
    """Bad inputs (and one tiny valid checkpoint + table pair) in one folder."""
    import torch

    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.checkpoint import save_checkpoint
    from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig

    d = tmp_path_factory.mktemp("cli_errors")
    _netconvert(d, "straight", 'numLanes="2" speed="13.9"')
    _netconvert(d, "ped", 'numLanes="1" speed="13.9" allow="pedestrian"')
    (d / "notxml.rou.xml").write_text("hello, not xml")
    (d / "noroute.rou.xml").write_text(
        f'<routes><vehicle id="r1" type="ego" depart="0">{VALID}</vehicle></routes>')
    (d / "noparams.rou.xml").write_text(
        '<routes><vehicle id="r1" type="ego" depart="0"><route edges="a b"/></vehicle></routes>')
    (d / "badedges.rou.xml").write_text('<routes><vehicle id="r1" type="ego" depart="0">'
                                        f'<route edges="nope1 nope2"/>{VALID}</vehicle></routes>')
    (d / "badtag.rou.xml").write_text('<routes><vehicle id="r1" type="ego" depart="0">'
                                      '<route edges="a b"/>'
                                      + VALID.replace('value="none"', 'value="lead_brak"')
                                      + '</vehicle></routes>')
    (d / "random.pt").write_bytes(os.urandom(2000))
    (d / "empty.pt").write_bytes(b"")
    (d / "foreign.pt").write_bytes(pickle.dumps({"a": 1}))
    torch.save({"foo": torch.zeros(2)}, d / "wrongkeys.pt")
    torch.save({"format": "lcs_sumo.policy", "format_version": 1, "config": {},
                "state_dict": {"x": torch.zeros(1)}}, d / "badstate.pt")
    for k in ("a", "b"):
        (d / k).mkdir()
        h = save_checkpoint(d / k / "model.pt",
                            DrivingPolicy(PolicyConfig(channels=(4, 4, 4, 4), hidden=8)), "x", {})
        z = torch.zeros(7, 30, 8)
        CentroidTable(delta=z, mu=z.clone(), mu_g=z[0].clone(), counts=(0,) * 7,
                      ckpt_sha256=h).save(d / k / "centroids.pt")
    for name in ("random", "empty", "foreign", "wrongkeys", "badstate"):  # table beside it is fine
        (d / f"ck_{name}").mkdir()
        (d / f"ck_{name}" / "model.pt").write_bytes((d / f"{name}.pt").read_bytes())
        (d / f"ck_{name}" / "centroids.pt").write_bytes((d / "a" / "centroids.pt").read_bytes())
    (d / "emptydata").mkdir()
    for name, text in (("corruptdata", "{bad json"), ("listdata", "[1, 2]"),
                       ("noshards", json.dumps({"version": 1, "shards": []})),
                       ("missingshard", json.dumps({"version": 1, "shards": [
                           {"file": "shard_00000.npz", "n": 3, "sha256": "0", "routes": ["r"]}]}))):
        (d / name).mkdir()
        (d / name / "manifest.json").write_text(text)
    (d / "run_empty").mkdir()
    return d


def _one_error(mod: str, argv: list[str], capsys) -> str:
    """Run the main of ``python -m mod`` (lcs_sumo.tools) through main_guard; assert the
    one-line error contract."""
    m = importlib.import_module(ENTRY_MODULES[mod])
    capsys.readouterr()
    rc = main_guard(m.main, argv)
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert rc == 2, err
    assert "Traceback" not in err
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    return lines[0]


CASES = [  # (module, argv with {g} for the fixture folder, substring of the message)
    ("lcs_sumo.routes", "summary --routes nosuch", "unknown route suite 'nosuch'"),
    ("lcs_sumo.routes", "summary --routes {g}/notxml.rou.xml", "malformed XML"),
    ("lcs_sumo.routes", "summary --routes {g}/noroute.rou.xml", "embedded <route"),
    ("lcs_sumo.routes", "summary --routes {g}/noparams.rou.xml", "missing param(s) town"),
    ("lcs_sumo.routes", "summary --routes {g}/badedges.rou.xml", "'nope1' is not in the network"),
    ("lcs_sumo.routes", "summary --routes {g}/missing.rou.xml", "missing path"),
    ("lcs_sumo.routes", "generate --net {g}/straight.net.xml --n 2 --out {g}/o.rou.xml",
     "expected junctions"),
    ("lcs_sumo.routes", "generate --net {g}/ped.net.xml --n 2 --out {g}/o.rou.xml",
     "passenger-drivable"),
    ("lcs_sumo.routes", "generate --net {g}/missing.net.xml --n 2 --out {g}/o.rou.xml",
     "existing --net"),
    ("lcs_sumo.routes", "generate --net {g}/notxml.rou.xml --n 2 --out {g}/o.rou.xml",
     "cannot read network"),
    ("lcs_sumo.routes", "generate --net {g}/straight.net.xml --n 0 --out {g}/o.rou.xml",
     "--n >= 1, got 0"),
    ("lcs_sumo.routes", "generate --net {g}/straight.net.xml --n -3 --out {g}/o.rou.xml",
     "--n >= 1, got -3"),
    ("lcs_sumo.towns", "build atlantis", "unknown town 'atlantis'"),
    ("lcs_sumo.collect", "--routes nosuch --out {g}/col", "unknown route suite"),
    ("lcs_sumo.collect", "--routes smoke --out {g}/col --limit 0", "--limit >= 1"),
    ("lcs_sumo.collect", "--routes smoke --out {g}/col --every 0", "--every >= 1"),
    ("lcs_sumo.collect", "--routes smoke --out {g}/col --perturb-prob 2", "prob in [0, 1]"),
    ("lcs_sumo.collect", "--routes smoke --out {g}/corruptdata --limit 1", "invalid JSON"),
    ("lcs_sumo.collect", "--routes smoke --out {g}/listdata --limit 1", "JSON object manifest"),
    ("lcs_sumo.collect", "--routes smoke --out {g}/straight.net.xml --limit 1",
     "expected --out to be a directory"),
    ("lcs_sumo.collect", "--routes {g}/badedges.rou.xml --out {g}/col2", "cannot be planned"),
    ("lcs_sumo.train", "--data {g}/missing --out {g}/t.pt", "manifest.json"),
    ("lcs_sumo.train", "--data {g}/emptydata --out {g}/t.pt", "manifest.json"),
    ("lcs_sumo.train", "--data {g}/corruptdata --out {g}/t.pt", "not valid JSON"),
    ("lcs_sumo.train", "--data {g}/listdata --out {g}/t.pt", "'shards' list"),
    ("lcs_sumo.train", "--data {g}/noshards --out {g}/t.pt", "at least one shard"),
    ("lcs_sumo.train", "--data {g}/missingshard --out {g}/t.pt", "not found"),
    ("lcs_sumo.train", "--data {g}/noshards --out {g}/t.pt --epochs 0", "epochs"),
    ("lcs_sumo.train", "--data {g}/noshards --out {g}/t.pt --hidden -4", "--hidden >= 1"),
    ("lcs_sumo.train", "--data {g}/noshards --out {g}/straight.net.xml/m.pt", "under the file"),
    ("lcs_sumo.centroids", "--ckpt {g}/random.pt --data {g}/noshards --out {g}/c.pt",
     "not a readable checkpoint"),
    ("lcs_sumo.centroids", "--ckpt {g}/empty.pt --data {g}/noshards --out {g}/c.pt",
     "not a readable checkpoint"),
    ("lcs_sumo.centroids", "--ckpt {g}/foreign.pt --data {g}/noshards --out {g}/c.pt",
     "not a readable checkpoint"),
    ("lcs_sumo.centroids", "--ckpt {g}/wrongkeys.pt --data {g}/noshards --out {g}/c.pt",
     "expected a 'lcs_sumo.policy' checkpoint"),
    ("lcs_sumo.centroids", "--ckpt {g}/badstate.pt --data {g}/noshards --out {g}/c.pt",
     "Missing key(s)"),
    ("lcs_sumo.centroids", "--ckpt {g}/a/model.pt --data {g}/noshards --out {g}/c.pt "
     "--batch-size 0", "--batch-size >= 1"),
    ("lcs_sumo.openloop", "--data {g}/noshards --ckpt {g}/a/model.pt --steering bogus",
     "unknown steering variant"),
    ("lcs_sumo.openloop", "--data {g}/noshards --ckpt {g}/a/model.pt --max-samples -1",
     "--max-samples >= 0"),
    ("lcs_sumo.latents", "--ckpt {g}/empty.pt --data {g}/noshards --out {g}/l.png",
     "not a readable checkpoint"),
    ("lcs_sumo.latents", "--ckpt {g}/a/model.pt --data {g}/noshards --out {g}/l.png "
     "--max-samples -5", "--max-samples >= 0"),
    ("lcs_sumo.run", "--steering bogus --routes smoke --ckpt {g}/a/model.pt --out {g}/r",
     "unknown steering variant 'bogus'"),
    ("lcs_sumo.run", "--steering nosuchmod:attr --routes smoke --ckpt {g}/a/model.pt "
     "--out {g}/r", "cannot import steering module"),
    ("lcs_sumo.run", "--steering lcs_sumo.steering.lcs:Nope --routes smoke --ckpt "
     "{g}/a/model.pt --out {g}/r", "no attribute 'Nope'"),
    ("lcs_sumo.run", "--routes {g}/notxml.rou.xml --ckpt {g}/a/model.pt --out {g}/r",
     "malformed XML"),
    ("lcs_sumo.run", "--routes {g}/badedges.rou.xml --ckpt {g}/a/model.pt --out {g}/r",
     "cannot be planned"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/ck_random/model.pt --out {g}/r",
     "not a readable checkpoint"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/ck_empty/model.pt --out {g}/r",
     "not a readable checkpoint"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/ck_foreign/model.pt --out {g}/r",
     "not a readable checkpoint"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/ck_wrongkeys/model.pt --out {g}/r",
     "checkpoint, got format None"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/ck_badstate/model.pt --out {g}/r",
     "does not fit the model"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/missing.pt --out {g}/r", "missing"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --table {g}/b/centroids.pt "
     "--out {g}/r", "was computed for checkpoint"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --table {g}/random.pt --out {g}/r",
     "not a readable centroid table"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --limit 0 --out {g}/r",
     "--limit >= 1"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --time-cap-s nan --out {g}/r",
     "--time-cap-s > 0"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --steering lcs --gamma nan "
     "--out {g}/r", "lcs: expected gamma to be finite, got nan"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --steering lcs:gama=0.2 "
     "--out {g}/r", "valid parameters: centroids, gamma; did you mean 'gamma'?"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --steering cfg_action:w=inf "
     "--out {g}/r", "cfg_action: expected w to be finite, got inf"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --steering cfg_latent:batched=2 "
     "--out {g}/r", "expected batched to be true/false, got '2'"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --steering lcs:gamma "
     "--out {g}/r", "expected KEY=VALUE after 'lcs:', got 'gamma'"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --steering gamma=1,lcs "
     "--out {g}/r", "expected a variant name before 'gamma=1'"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --executor rayy --out {g}/r",
     "unknown executor 'rayy'; did you mean 'ray'?"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --backend eagre --out {g}/r",
     "unknown model backend 'eagre'; did you mean 'eager'?"),
    ("lcs_sumo.run", "--routes {g}/badtag.rou.xml --ckpt {g}/a/model.pt --out {g}/r",
     "unknown scenario 'lead_brak' (did you mean 'lead_brake'?)"),
    ("lcs_sumo.routes", "summary --routes {g}/badtag.rou.xml",
     "unknown scenario 'lead_brak' (did you mean 'lead_brake'?)"),
    ("lcs_sumo.run", "--routes smoke --ckpt {g}/a/model.pt --out {g}/straight.net.xml",
     "expected --out to be a folder, got the existing file"),
    ("lcs_sumo.sweep", "--param bogus --values 1", "unknown sweep parameter"),
    ("lcs_sumo.sweep", "--param gamma --values a,b", "comma-separated numbers"),
    ("lcs_sumo.sweep", "--param gamma --values 0.1 --steering cfg_action --ckpt {g}/a/model.pt",
     "take 'gamma'"),
    ("lcs_sumo.sweep", "--param w --values 1,2 --steering cfg_action:w=3 --ckpt {g}/a/model.pt",
     "expected w only in --values"),
    ("lcs_sumo.sweep", "--param w --values 1,2 --steering cfg_action:batchd=true "
     "--ckpt {g}/a/model.pt", "did you mean 'batched'?"),
    ("lcs_sumo.sweep", "--param gama --values 1", "unknown sweep parameter 'gama'; did you "
     "mean 'gamma'?"),
    ("lcs_sumo.sweep", "--param gamma --values nan --ckpt {g}/a/model.pt",
     "lcs: expected gamma to be finite, got nan"),
    ("lcs_sumo.report", "--run {g}/missing", "expected a run folder"),
    ("lcs_sumo.report", "--run {g}/run_empty", "results.csv"),
]


@pytest.mark.parametrize("mod,argv,expect", CASES, ids=[f"{c[0]}:{c[1][:60]}" for c in CASES])
def test_bad_input_is_one_line_exit_2(g, capsys, mod, argv, expect):
    line = _one_error(mod, argv.format(g=g).split(), capsys)
    assert expect in line


def test_bad_input_writes_nothing(g, capsys):
    """Validation happens before the run folder or a dataset folder is created."""
    _one_error("lcs_sumo.run", f"--routes {g}/badedges.rou.xml --ckpt {g}/a/model.pt "
               f"--steering none --out {g}/never".split(), capsys)
    _one_error("lcs_sumo.collect", f"--routes {g}/badedges.rou.xml --out {g}/never2".split(),
               capsys)
    assert not (g / "never").exists() and not (g / "never2").exists()


@pytest.mark.parametrize("mod,argv", [
    ("lcs_sumo.towns", []), ("lcs_sumo.report", []), ("lcs_sumo.train", ["--data", "x"]),
    ("lcs_sumo.run", ["--workers", "two"]), ("lcs_sumo.sweep", ["--param", "gamma"]),
])
def test_argparse_errors_exit_2(capsys, mod, argv):
    m = importlib.import_module(ENTRY_MODULES[mod])
    with pytest.raises(SystemExit) as exc:
        main_guard(m.main, argv)
    err = capsys.readouterr().err
    assert exc.value.code == 2
    assert "Traceback" not in err and "usage" in err and "error:" in err


@pytest.mark.parametrize("argv,expect", [
    (["lcs_sumo.routes", "summary", "--routes", "{g}/notxml.rou.xml"], "malformed XML"),
    (["lcs_sumo.train", "--data", "{g}/corruptdata", "--out", "{g}/t.pt"], "not valid JSON"),
    (["lcs_sumo.run", "--routes", "smoke", "--ckpt", "{g}/ck_foreign/model.pt", "--out",
      "{g}/r"], "not a readable checkpoint"),
])
def test_entry_points_in_subprocess(g, argv, expect):
    proc = subprocess.run([sys.executable, "-m", *(a.format(g=g) for a in argv)],
                          capture_output=True, text=True, timeout=60)
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    assert len(lines) == 1 and lines[0].startswith("error: ") and expect in lines[0]


def test_openloop_parameter_syntax_errors_are_one_line(g, capsys):
    """openloop reads run's NAME:KEY=VALUE; a bad key, a twice-named variant and a malformed
    deprecated --set are one line each, before any data is read."""
    base = ["--data", str(g / "noshards"), "--ckpt", str(g / "a" / "model.pt")]
    line = _one_error("lcs_sumo.openloop", base + ["--steering", "cfg_action:ww=2"], capsys)
    assert "unknown parameter 'ww' for steering variant 'cfg_action'" in line
    line = _one_error("lcs_sumo.openloop", base + ["--steering", "lcs,lcs:gamma=0.2"], capsys)
    assert "each variant once" in line
    line = _one_error("lcs_sumo.openloop", base + ["--set", "w=2"], capsys)
    assert "--steering NAME:KEY=VALUE" in line
    line = _one_error("lcs_sumo.openloop", base + ["--steering", "none", "--set", "lcs.gamma=1"],
                      capsys)
    assert "expected --set for a variant in --steering (none), got 'lcs'" in line
    (g / "afile").write_text("x")
    line = _one_error("lcs_sumo.openloop", base + ["--out", str(g / "afile")], capsys)
    assert "expected --out to be a folder, got the existing file" in line


@pytest.mark.parametrize("mod,argv", [("lcs_sumo.study", ["--no-run"]),
                                      ("lcs_sumo.bench", ["--quick"]),
                                      ("lcs_sumo.sweep", ["--param", "gamma", "--values", "0.1"])])
def test_out_that_is_a_file_is_one_line_before_any_work(g, capsys, mod, argv):
    (g / "outfile").write_text("x")
    line = _one_error(mod, argv + ["--out", str(g / "outfile")], capsys)
    assert line == f"error: expected --out to be a folder, got the existing file '{g / 'outfile'}'"
    assert (g / "outfile").read_text() == "x"


def test_a_reader_that_closes_the_pipe_gets_no_traceback():
    """`python -m lcs_sumo.routes summary ... | head -1`: the tool's write into a pipe whose
    reader is gone ends quietly with 141 (the shell's SIGPIPE code), not a traceback."""
    proc = subprocess.Popen([sys.executable, "-m", "lcs_sumo.routes", "summary", "--routes",
                             "smoke", "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            cwd=Path(__file__).resolve().parents[2])
    proc.stdout.close()  # before the tool has written anything
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 141, err.decode()[-2000:]
    assert b"Traceback" not in err
