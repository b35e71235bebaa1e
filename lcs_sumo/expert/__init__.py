"""The privileged expert driver and its pieces (IDM, label geometry, hazards, plan view).

Data collection is :mod:`lcs_sumo.collect`.
"""

from lcs_sumo.expert.expert_driver import ExpertConfig, ExpertDriver
from lcs_sumo.expert.idm import IdmParams, Obstacle, idm_accel, rollout
from lcs_sumo.expert.planview import JunctionSpan, PlanView, ProfileParams

__all__ = ["ExpertConfig", "ExpertDriver", "IdmParams", "Obstacle", "idm_accel", "rollout",
           "JunctionSpan", "PlanView", "ProfileParams"]
