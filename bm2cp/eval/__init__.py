"""Evaluation: AP at several BEV IoU thresholds, communication volume, predictions files and result reports.

Modules: :mod:`.ap` (matching and VOC AP), :mod:`.comm_volume` (log2 volume), :mod:`.evaluator`
(``DetectionEvaluator`` / ``EvalResult``), :mod:`.predictions` (NPZ predictions files), :mod:`.scenes` (the scene
of each frame), :mod:`.bootstrap` (bootstrap intervals of AP over scenes, paired differences), :mod:`.pairing`
(two predictions files on the same frames), :mod:`.report` (YAML/JSON writer and printed table). None of them
imports torch (tensors are accepted when torch is loaded).
"""
