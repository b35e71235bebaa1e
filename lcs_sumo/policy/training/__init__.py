"""Training the harness's models: the expert data sets (``data``), the loop (``train_loop``)
and the open-loop metrics on held-out samples (``openloop_metrics``)."""
