"""Episode loop, executors, task records and resume."""
