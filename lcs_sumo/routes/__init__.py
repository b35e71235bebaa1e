"""Route suites, route plans (lanes, centreline, command events) and route generation.

Heavy imports (sumolib) happen inside functions, so ``import lcs_sumo.routes`` is cheap.
"""
