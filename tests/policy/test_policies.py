"""Policies: the contract over every installed learned policy, the registry and --policy.

The example plugin (examples/example_policy, installed by the README's test command as the
distribution lcs-example-policy) shows the third-party path end to end: listed by
--list-policies, driven through a real smoke route, refused for latent variants.
"""

from __future__ import annotations

import subprocess
import sys

import pandas as pd
import pytest
import torch

from lcs_sumo.core.driving import ObservationSpec
from lcs_sumo.core.errors import PolicyCheckError, PolicyError, UnknownNameError
from lcs_sumo.policy.base import ActionPolicy, Policy
from lcs_sumo.policy.checker import check_policy
from lcs_sumo.policy.models.shipped import ShippedPolicy, family_checkpoints
from lcs_sumo.policy.registry import PolicyRegistry, check_compatible
from lcs_sumo.steering.registry import SteeringRegistry

EXAMPLE = "example_lane_keeper"


def _shipped_checkpoint(family: str = "default") -> str:
    rows = family_checkpoints(family, existing_only=True)
    if not rows:
        pytest.skip(f"no shipped checkpoints in models/{family}")
    return str(rows[0][1])


def _learned_policies() -> list[str]:
    reg = PolicyRegistry()
    return [n for n in reg.names() if issubclass(reg.get(n), Policy)]


@pytest.mark.parametrize("name", _learned_policies())
def test_every_installed_learned_policy_passes_the_contract(name):
    cls = PolicyRegistry().get(name)
    shipped = issubclass(cls, ShippedPolicy)  # a family of checkpoints under models/
    checkpoint = _shipped_checkpoint(cls.family) if shipped else None
    policy = check_policy(cls, checkpoint)
    assert isinstance(policy, Policy)


def test_the_example_plugin_is_installed_as_a_distribution():
    rows = {n: (d, v) for n, d, v in PolicyRegistry().describe()}
    assert rows.get(EXAMPLE) == ("lcs-example-policy", "0.1.0"), (
        "examples/example_policy is not installed (pip install -e examples/example_policy)")
    assert {"default", "expert"} <= set(rows)


class _WrongShape(ActionPolicy):
    def act(self, bev, speed, command):
        b = bev.shape[0]
        return torch.zeros(b, 20, 2), torch.zeros(b, 9, 2)  # one speed point short


class _BatchLeak(ActionPolicy):
    def act(self, bev, speed, command):  # each row depends on the batch mean: not per row
        b = bev.shape[0]
        s = speed.mean().expand(b)
        return torch.zeros(b, 20, 2) + s[:, None, None], torch.zeros(b, 10, 2)


def test_check_policy_names_the_broken_rule():
    with pytest.raises(PolicyCheckError, match=r"z of shape \(1, 30, 2\)"):
        check_policy(_WrongShape)
    with pytest.raises(PolicyCheckError, match="independently"):
        check_policy(_BatchLeak)
    with pytest.raises(PolicyCheckError, match="expected a Policy subclass"):
        check_policy(dict)


class _OddRaster(_BatchLeak):
    observation = ObservationSpec(("drivable", "radar"), (96, 96), 0.5)


class _V1Raster(ActionPolicy):
    observation = ObservationSpec(("drivable", "lane_lines", "vehicles", "pedestrians",
                                   "tl_red", "tl_yellow", "tl_green", "ego"), (96, 96), 0.5)

    def act(self, bev, speed, command):
        b = bev.shape[0]
        return torch.zeros(b, 20, 2) + bev.float().mean(dim=(1, 2, 3))[:, None, None], \
            torch.zeros(b, 10, 2)


def test_any_raster_of_known_channels_is_rendered_and_others_refused():
    """The harness renders whatever ordered set of its channels a policy declares (the old
    8-channel raster here); a channel it does not draw is refused with the reason."""
    check_policy(_V1Raster)
    with pytest.raises(PolicyCheckError, match="radar"):
        check_policy(_OddRaster)
    from lcs_sumo.steering.none import NoSteering

    with pytest.raises(PolicyError, match="cannot render"):
        check_compatible("odd", _OddRaster, NoSteering)


def test_registry_parses_names_checkpoints_and_module_targets():
    reg = PolicyRegistry()
    assert reg.parse("expert") == ("expert", None)
    assert reg.parse("default:models/x.pt") == ("default", "models/x.pt")
    assert reg.parse("my_pkg.mod:Cls:ck.pt") == ("my_pkg.mod:Cls", "ck.pt")
    with pytest.raises(UnknownNameError, match="did you mean 'expert'"):
        reg.parse("exprt")
    # an unregistered class by module:attr (here the example plugin's, by its module path)
    assert issubclass(reg.get("lcs_example_policy:LaneKeeper"), ActionPolicy)
    with pytest.raises(PolicyError, match="Policy subclass"):
        reg.get("lcs_sumo.policy.registry:GROUP")  # a string, not a policy class


def test_latent_variants_refuse_a_policy_without_latent():
    steer = SteeringRegistry()
    for variant in ("none", "cfg_action"):
        check_compatible("p", _WrongShape, steer.get(variant))
    for variant in ("cfg_latent", "lcs", "lcs_uncond"):
        with pytest.raises(PolicyError, match="needs the policy's latent"):
            check_compatible("p", _WrongShape, steer.get(variant))
    with pytest.raises(PolicyError, match="steering does not apply"):
        check_compatible("expert", PolicyRegistry().get("expert"), steer.get("lcs"))


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "lcs_sumo.run", *args], capture_output=True,
                          text=True, timeout=600)


def test_list_policies_shows_distribution_version_and_observation():
    proc = _run("--list-policies")
    assert proc.returncode == 0, proc.stderr
    lines = {ln.split()[0]: ln for ln in proc.stdout.splitlines()}
    assert "lcs-example-policy 0.1.0" in lines[EXAMPLE] and "no latent" in lines[EXAMPLE]
    from lcs_sumo.policy.models.shipped import ShippedPolicy

    shipped = ShippedPolicy.observation_spec()  # what the shipped checkpoint records
    assert shipped.describe() in lines["default"] and "privileged" in lines["expert"]


def test_example_plugin_drives_smoke_and_refuses_lcs(tmp_path):
    out = tmp_path / "run"
    proc = _run("--routes", "smoke", "--limit", "1", "--policy", EXAMPLE, "--steering",
                "none,cfg_action", "--no-media", "--no-progress", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    df = pd.read_csv(out / "results.csv")
    assert list(df["policy"]) == [EXAMPLE, EXAMPLE]
    assert sorted(df["variant"]) == ["cfg_action", "none"]
    assert not df["status"].str.startswith("Crashed").any(), df["status"].tolist()
    assert (df["steps"] > 20).all()  # it really drove the route for a while
    main = (out / "tables" / "main.md").read_text()
    assert f"| {EXAMPLE} |" in main and f"| {EXAMPLE}/cfg_action |" in main
    bad = _run("--routes", "smoke", "--limit", "1", "--policy", EXAMPLE, "--steering", "lcs",
               "--out", str(tmp_path / "bad"))
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1
    assert "latent" in bad.stderr and "Traceback" not in bad.stderr


def test_a_policy_of_the_first_signature_is_adapted_and_an_old_variant_is_refused():
    """encode(bev, speed, command) and act(bev, speed, command) get navigation.command (the
    one adapter, lcs_sumo.policy.base.legacy_command_adapter); a steering variant with the
    old predict(model, bev, speed, command, table) is a one-line error naming the new one."""
    from lcs_sumo.core.errors import SteeringError
    from lcs_sumo.policy.navigation import Navigation
    from lcs_sumo.steering.none import NoSteering

    class Old(Policy):
        latent_shape = (30, 2)

        def encode(self, bev, speed, command):
            return command.float()[:, None, None].expand(-1, 30, 2)

        def decode(self, z):
            return z[:, :20], z[:, 20:]

    class New(Policy):
        latent_shape = (30, 2)

        def encode(self, bev, speed, navigation):
            return navigation.command.float()[:, None, None].expand(-1, 30, 2)

        def decode(self, z):
            return z[:, :20], z[:, 20:]

    nav = Navigation(torch.tensor([3, 5]), torch.tensor([10.0, 20.0]))
    bev, speed = torch.zeros(2, 10, 96, 96, dtype=torch.uint8), torch.zeros(2)
    assert Old.encode.legacy_command and not hasattr(New.encode, "legacy_command")
    assert torch.equal(Old().encode(bev, speed, nav), New().encode(bev, speed, nav))
    check_policy(Old)
    check_policy(_Lane)

    class OldVariant(NoSteering):
        name = "old_variant"

        def predict(self, model, bev, speed, command, table=None):
            return model.decode(model.encode(bev, speed, command))

    with pytest.raises(SteeringError, match=r"expected predict\(model, bev, speed, navigation"
                       ) as exc:
        OldVariant()
    assert "\n" not in str(exc.value)


class _Lane(ActionPolicy):
    def act(self, bev, speed, command):  # the first signature, adapted
        b = bev.shape[0]
        return torch.zeros(b, 20, 2) + command[:, None, None], torch.zeros(b, 10, 2)
