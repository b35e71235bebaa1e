"""The paper's study as one resumable command: ``python -m lcs_sumo.study``.

Data flow: :mod:`design` names every steering setting the study needs; :mod:`closed_loop`
runs them (reusing results already made) and turns the rows into Table I, Table III and the
sweeps; :mod:`offline` measures what needs no simulator (open-loop Table II, the
command-following gap, the steering scale, latency, the latent geometry); :mod:`claims`
compares each of the paper's claims with our numbers and writes the verdicts.
"""
