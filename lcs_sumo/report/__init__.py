"""Tables, plots, trajectory figures and BEV videos from a run folder."""

from lcs_sumo.report.build import build_report
from lcs_sumo.report.tables import build_tables, write_tables

__all__ = ["build_report", "build_tables", "write_tables"]
