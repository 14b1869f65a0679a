"""The synthetic V2X world behind ``bm2cp simulate``: it writes OPV2V / DAIR-V2X-C datasets.

Modules, in the order data flows:
- ``config``: preset dataclasses (``SimConfig``; YAML presets in ``bm2cp/configs/sim``), ``load_sim_config``.
- ``roads``: grid road network, lane graph, signals, lane-marking texture.
- ``meshes`` / ``vehicles`` / ``world``: triangle soups with materials and ids; car / SUV / van / truck / bus
  models from parts; buildings, walls, trees, poles, parked vehicles.
- ``traffic``: lane following, IDM car-following, red lights; ``VehicleSnapshot`` per step (10 Hz).
- ``agents``: connected vehicles near each other (each with its LiDAR model) and roadside units at
  intersections; sensors mounted above each carrier's roof.
- ``scene``: one Embree scene per frame, batched casts, own-body exclusion.
- ``materials`` / ``lidar`` / ``camera``: surface properties, LiDAR sweeps, shaded RGB + GT depth.
- ``scenario``: one scenario over time -> ``SimFrame`` (a ``ScenarioFrame`` plus ``FrameTruth``).
- ``runner``: processes, shards, resume, the format writers. ``stats``: realism statistics;
  ``camera_value``: GT boxes the ego cameras see but its LiDAR barely hits, read from a written dataset.
"""
