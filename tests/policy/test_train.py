"""Stage I: overfitting a tiny set, command dropout rate, determinism, route split, CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from lcs_sumo.policy.models.checkpoint import load_checkpoint
from lcs_sumo.policy.training.data import load_expert_data, manifest_sha256, split_indices, split_routes
from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig
from lcs_sumo.policy.models.synthetic import write_synthetic_dataset
from lcs_sumo.policy.training.train_loop import (TrainConfig, apply_command_dropout, evaluate_loss,
                                        train_policy)
from lcs_sumo.tools.train import main as train_main


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    return write_synthetic_dataset(tmp_path_factory.mktemp("tiny"), n_routes=2,
                                   samples_per_route=16, seed=1)


def test_overfits_tiny_dataset(tiny):
    data = load_expert_data(tiny)
    cfg = TrainConfig(epochs=1000, batch_size=32, lr=3e-3, p_drop=0.0, val_frac=0.0,
                      seed=0, max_steps=200)
    torch.manual_seed(0)
    before = evaluate_loss(DrivingPolicy(), data, np.arange(len(data)), cfg)
    model, summary = train_policy(data, cfg, progress=False)
    after = evaluate_loss(model, data, np.arange(len(data)), cfg)
    assert summary["steps"] == 200
    assert before / after > 10.0, (before, after)


def test_dropout_rate_matches_p_drop():
    gen = torch.Generator().manual_seed(3)
    cmd = torch.randint(1, 7, (256,))
    n_null = sum(int((apply_command_dropout(cmd, 0.3, gen) == 0).sum()) for _ in range(200))
    rate = n_null / (256 * 200)
    assert abs(rate - 0.3) < 0.01
    kept = apply_command_dropout(cmd, 0.3, gen)
    assert torch.equal(kept[kept != 0], cmd[kept != 0])  # only ever replaced by the null token
    assert int((apply_command_dropout(cmd, 0.0, gen) == 0).sum()) == 0


def test_training_deterministic_by_seed(tiny):
    data = load_expert_data(tiny)
    cfg = TrainConfig(epochs=2, batch_size=8, p_drop=0.3, val_frac=0.5, seed=5, max_steps=6)
    small = PolicyConfig(hidden=16, n_heads=2, channels=(8, 8, 8, 8))
    a, sa = train_policy(data, cfg, small, progress=False)
    b, sb = train_policy(data, cfg, small, progress=False)
    c, _ = train_policy(data, TrainConfig(**{**cfg.__dict__, "seed": 6}), small, progress=False)
    for k, v in a.state_dict().items():
        assert torch.equal(v, b.state_dict()[k]), k
    assert any(not torch.equal(v, c.state_dict()[k]) for k, v in a.state_dict().items())
    assert sa["history"] == sb["history"] and sa["val_routes"] == sb["val_routes"]


def test_navigation_model_resumes_to_the_same_weights_and_stops_on_patience(tiny):
    """An interrupted run resumed from its saved state ends with the weights, history and
    best epoch of the uninterrupted one; patience stops a run whose val loss stalls."""
    from lcs_sumo.policy.models.nav_model import NavPolicy, NavPolicyConfig

    data = load_expert_data(tiny)
    small = NavPolicyConfig(conv_channels=(8, 8, 8), hidden=16, n_heads=2, layers=1)
    cfg = TrainConfig(epochs=3, batch_size=8, p_drop=0.3, val_frac=0.5, seed=2)
    full, s_full = train_policy(data, cfg, small, progress=False)
    assert isinstance(full, NavPolicy) and full.config.bev_channels == data.bev_channels
    states = []

    class Interrupt(Exception):
        pass

    def stop_after_first(model, summary, state):
        states.append(state)
        raise Interrupt

    with pytest.raises(Interrupt):
        train_policy(data, cfg, small, progress=False, on_epoch=stop_after_first)
    resumed, s_res = train_policy(data, cfg, small, progress=False, resume=states[0])
    for k, v in full.state_dict().items():
        assert torch.equal(v, resumed.state_dict()[k]), k
    assert s_full["history"] == s_res["history"]
    assert s_full["best_epoch"] == s_res["best_epoch"]
    with pytest.raises(ValueError, match="same training config"):
        train_policy(data, TrainConfig(**{**cfg.__dict__, "seed": 3}), small, progress=False,
                     resume=states[0])
    stalled = TrainConfig(epochs=40, batch_size=8, lr=1e-9, val_frac=0.5, seed=2, patience=2)
    _, s = train_policy(data, stalled, small, progress=False)
    assert s["epochs_run"] < 40


def test_min_delta_and_the_starting_checkpoint_decide_when_training_stalls(tiny):
    """An epoch counts as better only by min_delta of the best so far; a fine-tuning with
    patience compares its epochs with the checkpoint it started from, and records its loss."""
    from lcs_sumo.policy.models.nav_model import NavPolicyConfig
    from lcs_sumo.policy.training.train_loop import _stalled

    h = [{"val_loss": v} for v in (1.0, 0.996)]
    assert not _stalled(h, 1) and _stalled(h, 1, min_delta=0.005)
    assert not _stalled(h[:1], 1) and _stalled(h[:1], 1, start_val=0.9)
    assert not _stalled(h[:1], 1, start_val=1.1)
    with pytest.raises(ValueError, match="min_delta"):
        TrainConfig(min_delta=1.0)
    assert "min_delta" not in TrainConfig().to_dict()  # older runs still resume
    assert TrainConfig(min_delta=0.01).to_dict()["min_delta"] == 0.01
    data = load_expert_data(tiny)
    small = NavPolicyConfig(conv_channels=(8, 8, 8), hidden=16, n_heads=2, layers=1)
    start, s0 = train_policy(data, TrainConfig(epochs=2, batch_size=8, val_frac=0.5, seed=2),
                             small, progress=False)
    # a learning rate too small to move: the first epoch does not beat the start by 1%
    tune = TrainConfig(epochs=10, batch_size=8, lr=1e-9, val_frac=0.5, seed=2, patience=1,
                       min_delta=0.01)
    _, s = train_policy(data, tune, small, progress=False, init=(start.state_dict(), "ab" * 32))
    assert s["epochs_run"] == 1
    assert s["init_val_loss"] == pytest.approx(min(h["val_loss"] for h in s0["history"]))


def test_a_fine_tuning_that_no_epoch_improves_returns_the_start_weights(tiny):
    """With patience (early stopping), every epoch worse than the start checkpoint: the
    start's weights come back, and the summary says so; an epoch that improves on it
    replaces it."""
    from lcs_sumo.policy.models.nav_model import NavPolicyConfig

    data = load_expert_data(tiny)
    small = NavPolicyConfig(conv_channels=(8, 8, 8), hidden=16, n_heads=2, layers=1)
    start, _ = train_policy(data, TrainConfig(epochs=1, batch_size=8, lr=1e-6, val_frac=0.5,
                                              seed=2), small, progress=False)  # barely trained
    wild = TrainConfig(epochs=2, batch_size=8, lr=0.5, val_frac=0.5, seed=2,
                       patience=2)  # diverges
    tuned, s = train_policy(data, wild, small, progress=False,
                            init=(start.state_dict(), "ab" * 32))
    assert all(h["val_loss"] > s["init_val_loss"] for h in s["history"])
    assert s["kept_init"] is True
    for k, v in start.state_dict().items():
        assert torch.equal(tuned.state_dict()[k], v), k
    gentle = TrainConfig(epochs=3, batch_size=8, lr=3e-3, val_frac=0.5, seed=2, patience=3)
    better, s2 = train_policy(data, gentle, small, progress=False,
                              init=(start.state_dict(), "ab" * 32))
    assert min(h["val_loss"] for h in s2["history"]) < s2["init_val_loss"]
    assert s2["kept_init"] is False
    assert any(not torch.equal(better.state_dict()[k], v) for k, v in start.state_dict().items())


def test_rare_samples_are_braking_and_starting(tiny):
    from lcs_sumo.policy.training.train_loop import rare_samples

    data = load_expert_data(tiny)
    idx = np.arange(len(data))
    rare = set(rare_samples(data, idx).tolist())
    travel = np.hypot(*data.speed_wps[:, -1].T)
    for i in idx:
        brake = data.speed[i] > 2.0 and travel[i] < 0.75 * data.speed[i] * 2.5
        start = data.speed[i] < 0.5 and travel[i] > 2.0
        change = data.command[i] in (5, 6)
        assert (i in rare) == bool(brake or start or change)


def test_split_is_by_route_and_seeded(tmp_path):
    data = load_expert_data(write_synthetic_dataset(tmp_path, n_routes=10, samples_per_route=3))
    val = split_routes(data.route_id, 0.2, seed=0)
    assert len(val) == 2 and val == split_routes(data.route_id, 0.2, seed=0)
    tr, va = split_indices(data, val)
    assert set(data.route_id[tr]).isdisjoint(data.route_id[va])
    assert len(tr) + len(va) == len(data)
    assert any(split_routes(data.route_id, 0.2, seed=s) != val for s in range(1, 5))


def test_train_cli_writes_checkpoint(tiny, tmp_path, capsys):
    out = tmp_path / "m" / "model.pt"
    rc = train_main(["--data", str(tiny), "--out", str(out), "--epochs", "1", "--batch-size",
                     "16", "--seed", "0", "--quiet", "--threads", "1", "--hidden", "16"])
    assert rc == 0
    ck = load_checkpoint(out)
    assert ck.data_sha256 == manifest_sha256(tiny) and ck.config.hidden == 16
    assert ck.summary["epochs_run"] == 1 and ck.summary["n_train"] + ck.summary["n_val"] == 32
    assert json.loads((tmp_path / "m" / "model.pt.summary.json").read_text())["steps"] >= 1


def test_train_cli_bad_input_is_one_line_error(tmp_path, capsys):
    from lcs_sumo.cli import main_guard

    rc = main_guard(train_main, ["--data", str(tmp_path), "--out", str(tmp_path / "x.pt")])
    err = capsys.readouterr().err
    assert rc == 2 and err.startswith("error:") and "manifest.json" in err
    assert err.count("\n") == 1


def test_resuming_a_finished_run_leaves_it_byte_identical(tiny, tmp_path, capsys):
    """build.sh reruns every training step with --resume: a finished checkpoint must keep
    its bytes (a rewritten summary would change its sha256 and orphan its run records and
    centroid table); another epoch count is not this finished run and trains."""
    out = tmp_path / "m" / "model.pt"
    args = ["--data", str(tiny), "--out", str(out), "--epochs", "1", "--batch-size", "16",
            "--seed", "0", "--quiet", "--threads", "1", "--hidden", "16", "--resume"]
    assert train_main(args) == 0
    before = out.read_bytes(), (tmp_path / "m" / "model.pt.summary.json").read_bytes()
    capsys.readouterr()
    assert train_main(args) == 0
    assert "already trained" in capsys.readouterr().err
    assert (out.read_bytes(), (tmp_path / "m" / "model.pt.summary.json").read_bytes()) == before
    from lcs_sumo.core.errors import InputFileError

    with pytest.raises(InputFileError, match="same training config"):  # the state is another's
        train_main(args[:5] + ["2"] + args[6:])
    assert out.read_bytes() == before[0]


def test_fine_tuning_starts_from_the_init_checkpoint(tiny, tmp_path, capsys):
    """--init CKPT: the weights and model config start from CKPT (a fresh optimiser), the
    summary names CKPT's sha256, a rerun is left as it is, and resuming it from another
    start is refused."""
    from lcs_sumo.cli import main_guard

    base = tmp_path / "base" / "model.pt"
    common = ["--data", str(tiny), "--batch-size", "16", "--seed", "0", "--quiet",
              "--threads", "1"]
    assert train_main(common + ["--out", str(base), "--epochs", "1", "--hidden", "16"]) == 0
    start = load_checkpoint(base)
    tuned = tmp_path / "tuned" / "model.pt"
    # no --hidden: the config is the checkpoint's; a vanishing learning rate keeps its weights
    args = common + ["--out", str(tuned), "--epochs", "1", "--lr", "1e-12", "--init", str(base),
                     "--resume"]
    assert train_main(args) == 0
    ck = load_checkpoint(tuned)
    assert ck.config == start.config and ck.config.hidden == 16
    assert ck.summary["init_checkpoint_sha256"] == start.sha256
    for k, v in start.model.state_dict().items():
        assert torch.allclose(ck.model.state_dict()[k].float(), v.float(), atol=1e-6), k
    assert "init_checkpoint_sha256" not in start.summary  # runs from scratch: as they were
    capsys.readouterr()
    assert train_main(args) == 0 and "already trained" in capsys.readouterr().err
    other = tmp_path / "other" / "model.pt"
    assert train_main(common + ["--out", str(other), "--epochs", "1", "--hidden", "16",
                                "--seed", "1"]) == 0
    from lcs_sumo.core.errors import InputFileError

    (tmp_path / "tuned" / "model.pt.summary.json").unlink()  # not finished: resume the state
    with pytest.raises(InputFileError, match="same training config"):
        train_main(args[:args.index("--init") + 1] + [str(other), "--resume"])
    capsys.readouterr()
    rc = main_guard(train_main, common + ["--out", str(tmp_path / "x.pt"), "--init",
                                          str(tmp_path / "missing.pt")])
    err = capsys.readouterr().err
    assert rc != 0 and err.startswith("error:") and "missing.pt" in err and err.count("\n") == 1


def test_a_model_reads_the_navigation_input_its_data_recorded(tiny, tmp_path, capsys):
    """A data set without ``navigation`` (recorded with the first input) trains a model of
    that input; fine-tuning it on data of the current input gives a model of the current
    one; data sets of two inputs are refused in one line (their distances mean different
    things on a roundabout ring)."""
    import shutil

    from lcs_sumo.cli import main_guard
    from lcs_sumo.policy.models.shipped import model_observation

    v2 = tmp_path / "v2"
    shutil.copytree(tiny, v2)
    m = json.loads((v2 / "manifest.json").read_text())
    m["navigation"] = "command+distance/v2"
    (v2 / "manifest.json").write_text(json.dumps(m))
    common = ["--batch-size", "16", "--seed", "0", "--quiet", "--threads", "1", "--epochs", "1"]
    old = tmp_path / "old" / "model.pt"
    assert train_main(["--data", str(tiny), "--out", str(old), "--hidden", "16"] + common) == 0
    assert load_checkpoint(old).model.navigation == "command+distance"
    tuned = tmp_path / "tuned" / "model.pt"
    assert train_main(["--data", str(v2), "--out", str(tuned), "--init", str(old)] + common) == 0
    ck = load_checkpoint(tuned)
    assert ck.config.hidden == 16 and ck.model.navigation == "command+distance/v2"
    assert model_observation(ck.model).navigation == "command+distance/v2"
    capsys.readouterr()
    rc = main_guard(train_main, ["--data", str(tiny), str(v2), "--out",
                                 str(tmp_path / "mixed.pt")] + common)
    err = capsys.readouterr().err
    assert rc != 0 and err.count("\n") == 1 and "one navigation input" in err
    assert not (tmp_path / "mixed.pt").exists()


def test_trainable_freezes_every_other_parameter_and_p_drop_1_is_unconditional(tiny, tmp_path,
                                                                                capsys):
    """--trainable REGEX: only the matching parameters move (a navigation-token adapter on a
    frozen backbone); a pattern that matches nothing is a one-line error. --p-drop 1 keeps
    the epoch of the best null-command val loss."""
    from lcs_sumo.cli import main_guard

    common = ["--data", str(tiny), "--batch-size", "16", "--seed", "0", "--quiet",
              "--threads", "1"]
    base = tmp_path / "base" / "model.pt"
    assert train_main(common + ["--out", str(base), "--epochs", "2", "--p-drop", "1"]) == 0
    start = load_checkpoint(base)
    hist = start.summary["history"]
    assert all(h["val_loss"] == h["val_loss_null_command"] for h in hist)
    adapter = tmp_path / "adapter" / "model.pt"
    assert train_main(common + ["--out", str(adapter), "--epochs", "1", "--init", str(base),
                                "--lr", "1e-2", "--trainable", r"^(cmd_emb|dist_proj)\."]) == 0
    tuned = load_checkpoint(adapter)
    assert tuned.summary["train_config"]["trainable"] == r"^(cmd_emb|dist_proj)\."
    moved = {k for k, v in start.model.state_dict().items()
             if not torch.equal(v, tuned.model.state_dict()[k])}
    assert moved and all(k.startswith(("cmd_emb.", "dist_proj.")) for k in moved), moved
    capsys.readouterr()
    rc = main_guard(train_main, common + ["--out", str(tmp_path / "x" / "model.pt"),
                                          "--trainable", "^nothing_here"])
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.startswith("error:")]
    assert rc != 0 and len(err) == 1 and "--trainable" in err[0] and "cmd_emb" in err[0]
