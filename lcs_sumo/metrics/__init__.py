"""Route scores and suite aggregation (pure functions; definitions in docs/METRICS.md)."""

from lcs_sumo.metrics.adherence import adherence_counts, confusion_matrix
from lcs_sumo.metrics.aggregate import (
    ABILITIES,
    RESULT_COLUMNS,
    complete_frame,
    row_from_result,
    summarize,
)
from lcs_sumo.metrics.comfort import COMFORT_MODES, route_comfort, savgol
from lcs_sumo.metrics.efficiency import route_efficiency
from lcs_sumo.metrics.route import (
    PENALTY_FACTORS,
    MetricInputError,
    driving_score,
    is_success,
    penalty,
)
from lcs_sumo.metrics.stats import bootstrap_ci, paired_difference

__all__ = [
    "ABILITIES", "COMFORT_MODES", "PENALTY_FACTORS", "RESULT_COLUMNS", "MetricInputError",
    "adherence_counts", "bootstrap_ci", "complete_frame", "confusion_matrix", "driving_score",
    "is_success", "paired_difference", "penalty", "route_comfort", "route_efficiency",
    "row_from_result", "savgol", "summarize",
]
