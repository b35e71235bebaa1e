"""The one object the world talks to SUMO through: the libsumo module or a traci connection.

libsumo runs SUMO inside this process (the fastest path) but holds one simulation per
process; traci runs each simulation in its own ``sumo`` process behind a socket, as many as
wanted, through the same API (``conn.vehicle.getPosition``, ``conn.simulationStep()``...).
Every world call goes through the object :func:`open_sumo` returns, never through a module,
so a session on either backend runs the same code and gets the same numbers.

``sumo``: ``"libsumo"`` (refuse when libsumo is busy: the runner's and collector's choice,
so a leaked session is an error, not a slower run), ``"traci"`` (always a labelled
connection), ``"auto"`` (libsumo when it is free in this process, else traci: what several
Gymnasium envs in one process need).
"""

from __future__ import annotations

import itertools
import os
import subprocess
import time
from typing import Any

from lcs_sumo.core.errors import SimulationError, UnknownNameError

SUMO_BACKENDS = ("auto", "libsumo", "traci")
_LABELS = itertools.count()


def check_backend(sumo: Any) -> str:
    """``sumo`` if it names a backend, else an UnknownNameError naming the nearest."""
    if sumo not in SUMO_BACKENDS:
        raise UnknownNameError("SUMO backend", str(sumo), SUMO_BACKENDS)
    return sumo


def libsumo_free() -> bool:
    """Whether libsumo can start a simulation in this process now (importable, none loaded)."""
    try:
        import libsumo
    except ImportError:
        return False
    return not libsumo.simulation.isLoaded()


def resolve_backend(sumo: str) -> str:
    """The backend a session asking for ``sumo`` gets now: "libsumo" or "traci"."""
    if check_backend(sumo) == "auto":
        return "libsumo" if libsumo_free() else "traci"
    return sumo


def open_sumo(cmd: list[str], sumo: str = "libsumo") -> tuple[Any, str]:
    """Start SUMO with ``cmd`` on the backend ``sumo`` resolves to; returns (api, backend).

    ``api`` has the traci/libsumo API; pass it to :func:`close_sumo` when done. A traci
    connection gets a label unique in this process, so it never takes another's place
    (``traci.getConnection(label)``) and never becomes traci's module-level default.
    """
    backend = resolve_backend(sumo)
    if backend == "libsumo":
        import libsumo

        if libsumo.simulation.isLoaded():
            raise SimulationError(
                "expected no running SUMO simulation in this process, got one already loaded "
                "(libsumo holds one per process; close the other WorldSession first, or use "
                "sumo='auto' or 'traci')")
        libsumo.start(cmd)
        return libsumo, backend
    return _start_traci(cmd), backend


def _start_traci(cmd: list[str], attempts: int = 5, timeout_s: float = 60.0) -> Any:
    """A ``sumo`` process on a free port and a labelled traci connection to it.

    traci.start would print "Retrying in 1 seconds" on every start and poll once a second;
    this polls quietly every 20 ms. A sumo that exits before accepting (its port was taken
    meanwhile) is retried on another port; one that never accepts is killed.
    """
    import traci
    from sumolib.miscutils import getFreeSocketPort

    label = f"lcs_sumo_{os.getpid()}_{next(_LABELS)}"
    last = ""
    for _ in range(attempts):
        port = getFreeSocketPort()
        # stderr stays this process's, as libsumo's does (a pipe nobody reads could fill)
        proc = subprocess.Popen([*cmd, "--remote-port", str(port)], stdout=subprocess.DEVNULL)
        deadline = time.monotonic() + timeout_s
        while proc.poll() is None and time.monotonic() < deadline:
            try:  # numRetries=0: one silent try (traci prints only between retries)
                conn = traci.connect(port, numRetries=0, proc=proc, label=label)
            except traci.exceptions.FatalTraCIError:
                time.sleep(0.02)
                continue
            except traci.exceptions.TraCIException:  # the server finished meanwhile
                break
            except Exception:  # whatever traci raises for a sumo that is gone: try anew
                if proc.poll() is None:
                    raise
                break
            try:
                conn.getVersion()
            except Exception:  # not sumo's answer (e.g. a socket that met itself): try anew
                _close_quietly(conn)
                if proc.poll() is None:
                    time.sleep(0.02)
                    continue
                break
            return conn
        if proc.poll() is None:
            proc.kill()
        last = f"sumo exit code {proc.wait()}"
    raise SimulationError(f"expected sumo to accept a traci connection, got none after "
                          f"{attempts} tries ({last})")


def _close_quietly(conn: Any) -> None:
    """Close a traci connection that failed its first exchange, ignoring how it fails."""
    try:
        conn.close()
    except Exception:
        pass


def close_sumo(api: Any, backend: str) -> None:
    """End the simulation behind ``api``: libsumo's if loaded; a traci connection and its
    sumo process (killed when the connection is already broken)."""
    if backend == "libsumo":
        if api.simulation.isLoaded():
            api.close()
        return
    try:
        api.close()
    except Exception:
        proc = getattr(api, "_process", None)
        if proc is not None and proc.poll() is None:
            proc.kill()
            proc.wait()


def is_sumo_error(e: BaseException) -> bool:
    """Whether ``e`` comes from SUMO (libsumo's or traci's exceptions), not from our code."""
    module = type(e).__module__ or ""
    return module.startswith("libsumo") or module.startswith("traci")
