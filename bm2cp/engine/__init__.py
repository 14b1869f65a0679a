"""Training and evaluation engine: experiment configs, the (DDP) training loop with exact resume, atomic
safetensors checkpoints, inference, scoring and BEV pictures. Entry points: :func:`bm2cp.engine.trainer.train`,
:func:`bm2cp.engine.evaluate.evaluate_checkpoint` (``bm2cp train`` / ``bm2cp eval``)."""
