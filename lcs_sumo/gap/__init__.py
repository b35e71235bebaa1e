"""The command-following gap: log-like training data and the collapse meters."""
