"""The SUMO world: session, traffic, scenario actors, monitors.

Every SUMO call goes through the session's API object (:mod:`lcs_sumo.world.sumo_api`:
the libsumo module or a traci connection). Importing this package imports neither; a
session's ``reset()`` does.
"""
