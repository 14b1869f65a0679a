"""Collaborative detectors as compositions of parts.

- :mod:`bm2cp.models.parts`: the values between parts (``AgentFeatures``, ``HeadOutput``, ``ModelOutput``,
  ``Detections`` ...; the grid ``BEVGridSpec`` is :mod:`bm2cp.geometry.grid`'s) and the part interfaces
  (LiDAR / camera encoder, modal fusion, BEV backbone, communication, collaborative fusion, head, auxiliary
  loss).
- :mod:`bm2cp.models.detector`: ``CollaborativeDetector`` (forward / loss / postprocess) for no, early,
  intermediate and late fusion.
- :mod:`bm2cp.models.zoo`: ``build_model(name, params)`` and the ``@register`` of named methods.
- Parts: ``lidar/pillars`` (PointPillars encoder), ``backbones/resnet_bev``, ``heads/`` (anchors, targets,
  losses, anchor head), ``comm/`` (messages, the shared sending path ``send``, dense, occupied, Where2comm,
  When2com, receive, raw/box exchange), ``fusion/`` (warp, max, concat, attention), and the BM2CP parts
  (``camera/``, ``depth/``, ``fusion/modal*``, ``comm/preference*``, ``bm2cp_*``).
- :mod:`bm2cp.models.robust`: BM2CP-robust, the training-free pose correction (local boxes, agent-object pose
  graph, corrected batch) behind ``bm2cp eval --pose-correction``.
"""
