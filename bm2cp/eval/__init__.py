"""Evaluation: AP at several BEV IoU thresholds, communication volume, predictions files and result reports.

Modules: :mod:`.ap` (matching and VOC AP), :mod:`.comm_volume` (log2 volume), :mod:`.evaluator`
(``DetectionEvaluator`` / ``EvalResult``), :mod:`.predictions` (NPZ predictions files), :mod:`.report`
(YAML/JSON writer and printed table). None of them imports torch (tensors are accepted when torch is loaded).
"""
