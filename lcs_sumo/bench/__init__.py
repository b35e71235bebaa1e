"""Performance benchmark: ``python -m lcs_sumo.bench [--quick] [--json]``.

Every figure is measured in one run on this machine and compared as ratios within that run
(machines here are shared and noisy). Parts: decision latency per steering variant, BEV
render time, SUMO step time by vehicle count, closed-loop throughput with 1 and 2 workers,
and the default main job's duration extrapolated from a measured sample.
"""
