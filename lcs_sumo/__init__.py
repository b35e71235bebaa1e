"""lcs_sumo: closed-loop SUMO evaluation of command-conditioned driving policies.

The package is importable without SUMO running; modules that need libsumo import it lazily.
"""

__version__ = "0.1.0"
