"""The libsumo world: session, traffic, scenario actors, monitors.

Importing this package does not import libsumo; :mod:`lcs_sumo.world.session` does.
"""
