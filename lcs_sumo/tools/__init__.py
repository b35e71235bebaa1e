"""The command-line tools: one module per tool, holding its parser (``build_parser``) and its
``main``; the library logic a tool drives lives in its package. Every documented
``python -m lcs_sumo.X`` is a thin module that runs its tool through
``lcs_sumo.cli.run_tool`` (for a library module that is also a tool, e.g. lcs_sumo.towns, in
its last lines); ``lcs_sumo.cli.ENTRY_MODULES`` names every entry and its tool."""
