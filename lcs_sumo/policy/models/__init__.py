"""The harness's own models: the navigation model (``nav_model``, the shipped one), the FiLM
model (``model``), hand-written ones (``synthetic``), their checkpoints (``checkpoint``),
centroid tables (``centroid_table``) and ``shipped``, the harness's models behind the
lcs_sumo.policy.base.Policy interface (the registry's ``default`` and ``imbalanced``)."""
