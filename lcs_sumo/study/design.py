"""What the study runs: the steering settings of every table and figure, deduplicated.

Table I's settings are the paper's own (w = 3, gamma = 0.1), not tuned on ``town_all``:
tuning on the evaluation suite would make the verdicts circular. The sweeps include the
points that equal the conditional policy by definition (w = 1, gamma = 0), measured, not
assumed.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from lcs_sumo.policy.registry import DEFAULT_POLICY
from lcs_sumo.steering.spec import SteeringSpec

#: Table I's rows (the expert row is added by the run itself).
TABLE1 = (("none", {}), ("cfg_action", {"w": 3.0}), ("cfg_latent", {"w": 3.0}),
          ("lcs", {"gamma": 0.1}))
#: LCS with its shift from decision-window centroids (lcs_sumo.policy.models.centroid_table), beside
#: the paper's all-sample centroids.
DECISION_ROW = ("lcs", {"gamma": 0.1, "centroids": "decision"})
W_VALUES = (1.0, 1.5, 2.0, 3.0, 5.0)
GAMMA_VALUES = (0.0, 0.025, 0.05, 0.1, 0.2, 0.3)
#: Table III: lcs (conditional base) against lcs_uncond at these gammas (the paper's two).
BASE_GAMMAS = (0.1, 0.3)
#: The paper's best settings (Fig. 2 and Fig. 4) and headline numbers, for the claims.
PAPER_BEST = {"w": 3.0, "gamma": 0.1}


@dataclass(frozen=True)
class StudyDesign:
    """The study's parameters; ``asdict`` of it goes into study.json, so a resume with
    other values is refused rather than mixed."""

    suite: str = "town_all"
    #: the shipped policy family driven (models/<policy>/seed*/); ``default`` is the paper's
    policy: str = DEFAULT_POLICY
    seeds: tuple[int, ...] = (0, 1, 2)
    w_values: tuple[float, ...] = W_VALUES
    gamma_values: tuple[float, ...] = GAMMA_VALUES
    base_gammas: tuple[float, ...] = BASE_GAMMAS
    limit: int | None = None
    decision_every: int = 2
    extra: dict[str, Any] = field(default_factory=dict)

    def describe(self) -> dict[str, Any]:
        d = asdict(self)
        if self.policy == DEFAULT_POLICY:  # the studies made before --policy keep their identity
            del d["policy"]
        d["seeds"], d["w_values"] = list(self.seeds), list(self.w_values)
        d["gamma_values"], d["base_gammas"] = list(self.gamma_values), list(self.base_gammas)
        return d


def study_specs(design: StudyDesign, registry: Any) -> list[SteeringSpec]:
    """Every steering setting the study needs, once each (a setting shared by two tables,
    e.g. cfg_action at w = 3 in Table I and the w sweep, runs once)."""
    from lcs_sumo.steering.spec import build_spec

    wanted: list[tuple[str, dict[str, Any], tuple[str, ...]]] = [
        (name, params, tuple(params)) for name, params in TABLE1]
    wanted.append((DECISION_ROW[0], DECISION_ROW[1], ("gamma",)))
    wanted += [(v, {"w": w}, ("w",)) for v in ("cfg_action", "cfg_latent")
               for w in design.w_values]
    wanted += [("lcs", {"gamma": g}, ("gamma",)) for g in design.gamma_values]
    wanted += [(v, {"gamma": g}, ("gamma",)) for v in ("lcs", "lcs_uncond")
               for g in design.base_gammas]
    specs: dict[str, SteeringSpec] = {}
    for name, params, record in wanted:
        spec = build_spec(registry, name, params, record)
        specs.setdefault(str(spec), spec)
    return list(specs.values())
