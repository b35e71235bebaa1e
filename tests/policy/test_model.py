"""DrivingPolicy shapes, command sensitivity, latency, and checkpoint save/load/refusal."""

from __future__ import annotations


import pytest
import torch

from lcs_sumo.core.errors import CheckpointError
from lcs_sumo.policy.models.checkpoint import checkpoint_hash, load_checkpoint, save_checkpoint
from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig


def _inputs(b: int = 3):
    g = torch.Generator().manual_seed(0)
    bev = (torch.rand(b, 8, 96, 96, generator=g) > 0.7).to(torch.uint8) * 255
    return bev, torch.linspace(0.0, 8.0, b), torch.arange(1, b + 1)


def test_shapes_and_dtypes():
    model = DrivingPolicy().eval()
    bev, spd, cmd = _inputs()
    with torch.inference_mode():
        z = model.encode(bev, spd, cmd)
        path, swp = model.decode(z)
    assert z.shape == (3, 30, model.config.hidden) and z.dtype == torch.float32
    assert path.shape == (3, 20, 2) and swp.shape == (3, 10, 2)
    assert model.latent_shape == (30, model.config.hidden)


def test_command_changes_latent_and_output():
    torch.manual_seed(0)
    model = DrivingPolicy().eval()
    bev, spd, _ = _inputs(1)
    with torch.inference_mode():
        z = [model.encode(bev, spd, torch.tensor([c])) for c in range(7)]
    for c in range(1, 7):
        assert (z[c] - z[0]).abs().max() > 1e-3


def test_batch_rows_are_independent():
    model = DrivingPolicy().eval()
    bev, spd, cmd = _inputs(3)
    with torch.inference_mode():
        full = model(bev, spd, cmd)[0]
        one = model(bev[1:2], spd[1:2], cmd[1:2])[0]
    torch.testing.assert_close(full[1:2], one, atol=1e-5, rtol=1e-5)



def test_config_json_roundtrip_and_unknown_key():
    cfg = PolicyConfig(hidden=32, n_heads=2)
    assert PolicyConfig.from_dict(cfg.to_dict()) == cfg
    with pytest.raises(CheckpointError, match="unknown"):
        PolicyConfig.from_dict({**cfg.to_dict(), "hiden": 3})


def test_checkpoint_roundtrip(tmp_path):
    torch.manual_seed(1)
    model = DrivingPolicy(PolicyConfig(hidden=32)).eval()
    path = tmp_path / "m.pt"
    digest = save_checkpoint(path, model, "abc", {"epochs_run": 1, "history": [{"val_loss": None}]})
    assert digest == checkpoint_hash(path) and len(digest) == 64
    loaded = load_checkpoint(path)
    assert loaded.config.hidden == 32 and loaded.data_sha256 == "abc"
    assert loaded.summary["epochs_run"] == 1 and loaded.sha256 == digest
    bev, spd, cmd = _inputs(2)
    with torch.inference_mode():
        torch.testing.assert_close(model(bev, spd, cmd)[0], loaded.model(bev, spd, cmd)[0])


def test_bad_checkpoints_raise_checkpoint_error(tmp_path):
    with pytest.raises(CheckpointError, match="missing"):
        load_checkpoint(tmp_path / "nope.pt")
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"definitely not a zip file" * 10)
    with pytest.raises(CheckpointError, match="not a readable checkpoint"):
        load_checkpoint(junk)
    good = tmp_path / "good.pt"
    save_checkpoint(good, DrivingPolicy(), "x", {})
    truncated = tmp_path / "trunc.pt"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    with pytest.raises(CheckpointError):
        load_checkpoint(truncated)
    foreign = tmp_path / "foreign.pt"
    torch.save({"weights": torch.zeros(3)}, foreign)
    with pytest.raises(CheckpointError, match="expected a 'lcs_sumo.policy' checkpoint"):
        load_checkpoint(foreign)
    with pytest.raises(CheckpointError) as info:
        load_checkpoint(truncated)
    assert "\n" not in str(info.value)


def test_any_garbage_file_is_a_one_line_checkpoint_error(tmp_path):
    """Random bytes make torch's unpickler raise many kinds of error (IndexError, KeyError,
    UnicodeDecodeError...); every one must become a CheckpointError naming the file."""
    import random

    from lcs_sumo.core.errors import CheckpointError
    from lcs_sumo.policy.models.checkpoint import safe_torch_load

    rng = random.Random(0)
    for i in range(60):
        path = tmp_path / f"garbage{i}.pt"
        head = b"PK\x03\x04" if i % 2 else b"\x80\x02"  # zip or pickle magic, then noise
        path.write_bytes(head + bytes(rng.randrange(256) for _ in range(rng.randrange(10, 3000))))
        with pytest.raises(CheckpointError, match="not a readable checkpoint"):
            safe_torch_load(path)
