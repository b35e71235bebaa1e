"""The fast paths give the numbers of the plain ones: the traced policy vs the eager model,
the tracker's direct aim point vs resampling the whole path, reframed held waypoints."""

from __future__ import annotations

import numpy as np
import torch

from lcs_sumo.control.tracker import aim_point, resample_path
from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig
from lcs_sumo.policy.runtimes.traced import TracedPolicy


def test_traced_policy_matches_eager_at_batch_1_and_2():
    torch.manual_seed(0)
    model = DrivingPolicy(PolicyConfig()).eval()
    fast = TracedPolicy(model)
    for b in (1, 2, 1):
        bev = torch.randint(0, 2, (b, 8, 96, 96), dtype=torch.uint8) * 255
        speed = torch.rand(b) * 10
        cmd = torch.randint(0, 7, (b,))
        with torch.inference_mode():
            z_ref, z = model.encode(bev, speed, cmd), fast.encode(bev, speed, cmd)
            assert torch.allclose(z_ref, z, atol=1e-5)
            for a, c in zip(model.decode(z_ref), fast.decode(z)):
                assert torch.allclose(a, c, atol=1e-5)
    assert set(fast._enc) == {(1, 3), (2, 3)}  # one trace per batch size and input set
    assert fast.latent_shape == model.latent_shape


def test_aim_point_equals_resampled_index():
    rng = np.random.default_rng(0)
    for _ in range(500):
        path = np.cumsum(rng.normal(0.5, 0.6, (20, 2)), axis=0)
        if rng.random() < 0.2:
            path[4] = path[3]  # repeated point
        index = int(rng.integers(24, 106))
        full = resample_path(path, 0.1)
        k, aim = aim_point(path, index, 0.1)
        assert k == min(index, len(full) - 1)
        np.testing.assert_allclose(aim, full[k], atol=1e-9)


def test_reframed_waypoints_stay_put_in_the_world():
    from lcs_sumo.core.geometry import ego_to_world
    from lcs_sumo.core.driving import Waypoints
    from lcs_sumo.evaluate.episode import _reframe
    from lcs_sumo.core.snapshot import EgoState

    path = np.stack([np.arange(1, 21, dtype=float), np.zeros(20)], axis=1)
    spd = np.stack([np.arange(1, 11, dtype=float), np.zeros(10)], axis=1)
    wp = Waypoints(path, spd)
    pose = (10.0, 5.0, 0.3)
    now = EgoState(x_m=10.4, y_m=5.2, yaw_rad=0.35, speed_mps=8.0)
    moved = _reframe(wp, pose, now)
    np.testing.assert_allclose(ego_to_world(moved.path_m, now.x_m, now.y_m, now.yaw_rad),
                               ego_to_world(path, *pose), atol=1e-9)
    # the ego moved ~0.45 m forward: the first waypoint is now closer
    assert moved.path_m[0, 0] < path[0, 0]
