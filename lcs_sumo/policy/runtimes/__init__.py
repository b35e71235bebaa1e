"""Where a model runs: ``backends`` (the BACKENDS registry and ``wrap_model``), ONNX Runtime
(``onnx_backend``), TorchScript (``traced``) and the float64 ``deterministic`` runtime; each
keeps ``encode``/``decode`` on torch tensors, so steering variants never see the difference."""
