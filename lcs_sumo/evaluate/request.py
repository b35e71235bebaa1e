"""What a run is asked to do: one frozen :class:`RunRequest`, built from a command line by
``lcs_sumo.tools.run.request_from_args`` (run and sweep) or directly by the study, and taken
by ``lcs_sumo.evaluate.plan.plan``, which checks it and turns it into the tasks of a
RunConfig."""

from __future__ import annotations

from dataclasses import dataclass

from lcs_sumo.steering.spec import SteeringSpec

#: Policy decisions every 2nd 0.05 s step (10 Hz); control and simulation run at 20 Hz.
#: SimLingo decides every frame; at 20 Hz the default main job does not fit its 30-minute
#: budget on 2 cores. ``--decision-every 1`` restores it.
DEFAULT_DECISION_EVERY = 2


@dataclass(frozen=True)
class RunRequest:
    """suite: a suite name or route-file path; steering: the checked variants;
    steering_given: they were named (not the run's default list); policies: NAME or
    NAME:CHECKPOINT texts (None: the planner's default); seeds: training seeds of the
    shipped models (None: every shipped one); ckpt / table: the default policy's checkpoint
    and centroid table instead of the shipped ones; workers (None: one per CPU), executor,
    ray_address; out: the run folder (None: under the planner's default root); resume,
    retry_crashed; limit: the first K routes; decision_every, time_cap_s [s] (None: the
    route's); backend: the model runtime; media (failure videos and frame capture),
    report, progress."""

    steering: tuple[SteeringSpec, ...]
    suite: str = "town_all"
    steering_given: bool = True
    policies: tuple[str, ...] | None = None
    seeds: tuple[int, ...] | None = None
    ckpt: str | None = None
    table: str | None = None
    workers: int | None = None
    executor: str = "process"
    ray_address: str | None = None
    out: str | None = None
    resume: bool = False
    retry_crashed: bool = False
    limit: int | None = None
    decision_every: int = DEFAULT_DECISION_EVERY
    time_cap_s: float | None = None
    backend: str = "auto"
    media: bool = True
    report: bool = True
    progress: bool = True
