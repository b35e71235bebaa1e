"""The command-line tools: one module per tool, holding its parser (``build_parser``) and its
``main``; the library logic a tool drives lives in its package. Every documented
``python -m lcs_sumo.X`` is a thin module that runs ``lcs_sumo.tools.<X>.main`` (for a
library module that is also a tool, e.g. lcs_sumo.towns, its last lines)."""

#: Every ``python -m`` entry module -> the tool module it runs (its ``build_parser``, ``main``).
ENTRY_MODULES: dict[str, str] = {
    "lcs_sumo.run": "lcs_sumo.tools.run",
    "lcs_sumo.sweep": "lcs_sumo.tools.sweep",
    "lcs_sumo.study": "lcs_sumo.tools.study",
    "lcs_sumo.bench": "lcs_sumo.tools.bench",
    "lcs_sumo.regression": "lcs_sumo.tools.regression",
    "lcs_sumo.gap": "lcs_sumo.tools.gap",
    "lcs_sumo.report": "lcs_sumo.tools.report",
    "lcs_sumo.routes": "lcs_sumo.tools.routes",
    "lcs_sumo.towns": "lcs_sumo.tools.towns",
    "lcs_sumo.collect": "lcs_sumo.tools.collect",
    "lcs_sumo.train": "lcs_sumo.tools.train",
    "lcs_sumo.centroids": "lcs_sumo.tools.centroids",
    "lcs_sumo.openloop": "lcs_sumo.tools.openloop",
    "lcs_sumo.latents": "lcs_sumo.tools.latents",
    "lcs_sumo.observe.benchmark": "lcs_sumo.tools.observe_benchmark",
}
