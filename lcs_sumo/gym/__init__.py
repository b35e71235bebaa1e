"""Gymnasium environments of the harness; importing this package registers them.

``lcs_sumo/CommandDrive-v0`` (:class:`lcs_sumo.gym.env.CommandDriveEnv`): ``import
lcs_sumo.gym`` then ``gymnasium.make("lcs_sumo/CommandDrive-v0", routes="smoke")``, or
without the import ``gymnasium.make("lcs_sumo.gym:lcs_sumo/CommandDrive-v0")`` (Gymnasium
1.x imports the module named before the colon; it has no plugin entry points).
"""

from __future__ import annotations

import gymnasium

ENV_ID = "lcs_sumo/CommandDrive-v0"


def register_envs() -> None:
    """Register the package's environments with Gymnasium (once; repeated calls do nothing)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="lcs_sumo.gym.env:CommandDriveEnv")


register_envs()
