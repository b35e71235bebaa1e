"""The bottom layer: types, geometry and errors that every other part shares.

Nothing in ``lcs_sumo.core`` imports from another ``lcs_sumo`` package, so the world, the
controller, the expert, the policy and the metrics all read one definition of a command, an
ego state, a vehicle's size, a frame convention and an error.
"""
