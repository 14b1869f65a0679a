"""Value ranges declared on config fields (``bm2cp.config.ranged``) and checked by the strict loader.

The walk tests take the resolved config of every packaged experiment (its experiment sections and its model's
typed settings) and of every simulator preset, and try both ends of every ranged setting: the value just inside
passes the loader, the value just outside is refused with a ConfigError naming the key.
"""

from __future__ import annotations

import copy
import dataclasses
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import pytest

from bm2cp.config import Range, config_from_dict, config_to_dict, field_range, ranged, ranged_settings
from bm2cp.engine.experiment import ExperimentConfig, check_model_params, load_experiment
from bm2cp.errors import ConfigError

EXPERIMENTS = sorted(Path(str(resources.files("bm2cp") / "configs" / "experiments")).glob("*.yaml"))

#: Settings whose just-inside value may still be refused by a check relating several fields (``__post_init__``):
#: the relation named in the comment, with the other field at the experiment's value.
RELATED = {
    "head.pos_iou", "head.neg_iou",  # neg_iou <= pos_iou
    "camera.d_min", "camera.d_max",  # d_min < d_max
    "grid.pc_range", "grid.voxel_size",  # the BEV grid's cell count
    "pillars.max_points", "pillars.max_pillars_train", "pillars.max_pillars_test",  # pillar point slots
    "data.image_size", "data.resize_size",  # the resize is at least the crop
    "data.cooperative.pc_range",  # min < max per axis
    "data.augment.scale_range",  # low <= high
    "optim.warmup_epochs",  # warm-up shorter than the run
    "eval.iou_thresholds",  # run.best_metric must be one of them
    # simulator presets
    "agents.min_cavs", "agents.max_cavs", "lidar.fov_up", "lidar.fov_down", "lidar.max_range", "lidar.min_range",
    "rsu_lidar.fov_up", "rsu_lidar.fov_down", "rsu_lidar.max_range", "rsu_lidar.min_range",
    "sparse_lidar.fov_up", "sparse_lidar.fov_down", "sparse_lidar.max_range", "sparse_lidar.min_range",
    "world.block_size_min", "world.block_size_max", "world.building_height_min", "world.building_height_max",
    "traffic.speed_min", "traffic.speed_max", "render.sun_elevation_min", "render.sun_elevation_max",
    "agents.sparse_lidar_prob",  # > 0 needs a sparse_lidar
}


# ------------------------------------------------------------------------------------------- the mechanism
@dataclass
class Part:
    p: float = ranged(0.5, ge=0.0, le=1.0)
    n: int = ranged(4, gt=0, lt=10)
    sizes: list[int] = ranged(default_factory=lambda: [1, 2], ge=1, le=8)
    limit: float | None = ranged(None, gt=0.0, le=5.0)
    free: float = 0.0


@dataclass
class Whole:
    part: Part = dataclasses.field(default_factory=Part)


@pytest.mark.parametrize("override, key, interval", [
    ("part.p=1.5", "part.p", "[0, 1]"), ("part.p=-0.1", "part.p", "[0, 1]"), ("part.n=0", "part.n", "(0, 10)"),
    ("part.n=10", "part.n", "(0, 10)"), ("part.sizes=[1, 9]", r"part.sizes\[1\]", "[1, 8]"),
    ("part.limit=0", "part.limit", "(0, 5]"),
])
def test_out_of_range_names_the_key_the_file_and_the_range(override, key, interval):
    with pytest.raises(ConfigError, match=rf"^c\.yaml: {key}: .* is out of range, must be in {re.escape(interval)}$"):
        config_from_dict(Whole, {}, "c.yaml", [override])


def test_inside_passes_none_switches_off_and_unranged_fields_are_free():
    cfg = config_from_dict(Whole, {}, "c.yaml", ["part.p=1", "part.n=9", "part.sizes=[8]", "part.limit=null",
                                                  "part.free=-1e300"])
    assert (cfg.part.p, cfg.part.n, cfg.part.sizes, cfg.part.limit) == (1.0, 9, [8], None)
    assert field_range(Part, "p") == Range(low=0.0, high=1.0) and field_range(Part, "free") is None
    assert [k for k, _, _ in ranged_settings(cfg)] == ["part.p", "part.n", "part.sizes", "part.limit"]


def test_ranged_refuses_two_bounds_on_one_side():
    with pytest.raises(TypeError):
        ranged(1, ge=0, gt=0)


# ------------------------------------------------------------------------------------ the issue's examples
@pytest.mark.parametrize("override, key", [
    ("model.params.head.score_threshold=2", "head.score_threshold"),
    ("model.params.head.nms_iou=-1", "head.nms_iou"),
    ("model.params.head.max_detections=0", "head.max_detections"),
    ("model.params.head.anchor_size=[0,0,0]", r"head.anchor_size\[0\]"),
    ("model.params.head.pos_iou=0.3", "head.pos_iou"),  # below neg_iou 0.45
    ("model.params.comm.threshold=1.5", "comm.threshold"),
    ("model.params.comm.threshold=-0.1", "comm.threshold"),
    ("model.params.pillars.max_points=0", "pillars.max_points"),
    ("eval.iou_thresholds=[0.5,2]", r"eval.iou_thresholds\[1\]"),
    ("data.image_size=[3000,4000]", r"data.image_size\[0\]"),
    ("data.num_workers=100000", "data.num_workers"),
    ("data.cooperative.noise_xy_std=1e308", "data.cooperative.noise_xy_std"),
])
def test_issue_examples_are_refused_at_load_naming_the_key(override, key):
    path = EXPERIMENTS[0].parent / "lite-where2comm.yaml"
    with pytest.raises(ConfigError, match=rf"lite-where2comm\.yaml.*{key}") as info:
        check_model_params(load_experiment(path, [override]), str(path))
    assert "\n" not in str(info.value)


def test_noise_std_flag_is_bounded():
    from bm2cp.engine.evaluate import noise_overrides

    with pytest.raises(ConfigError, match=r"--noise-std 1e\+308: must be in \[0, 100\]"):
        noise_overrides(1e308)
    assert noise_overrides(0.4) == ["data.cooperative.noise_xy_std=0.4", "data.cooperative.noise_yaw_std=0.4"]


def test_bad_model_setting_in_train_exits_2_before_a_run_folder_exists(tmp_path, capsys):
    from bm2cp.cli import main

    out = tmp_path / "run"
    assert main(["train", "lite-attention", "model.params.head.score_threshold=2", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "head.score_threshold" in err and "lite-attention.yaml" in err and err.count("\n") == 1
    assert not out.exists()


def test_lidar_only_model_refuses_a_camera_only_sensor_setting():
    from bm2cp.data.sensors import SensorSetting, check_setting_fits_model

    with pytest.raises(ConfigError, match=r"--sensors ego=camera: model 'attention' has no camera branch"):
        check_setting_fits_model(SensorSetting.parse("ego=camera"), "lidar", model="attention", where="--sensors")
    with pytest.raises(ConfigError, match=r"nearby=lidar,id:3=lidar: .* has no lidar branch"):
        check_setting_fits_model(SensorSetting.parse("nearby=lidar,id:3=lidar"), "camera", model="cam",
                                 where="--sensors")
    for text, modalities in (("ego=lidar", "lidar"), ("ego=camera", "both"), ("", "camera")):
        check_setting_fits_model(SensorSetting.parse(text), modalities, model="m", where="--sensors")


def test_eval_of_a_lidar_only_model_with_camera_ego_exits_2(tmp_path, capsys):
    from bm2cp.cli import main

    weights = Path(str(resources.files("bm2cp") / "pretrained" / "lite-attention.safetensors"))
    code = main(["eval", str(weights), "--sensors", "ego=camera", "--out", str(tmp_path / "r.yaml"),
                 f"data.root={tmp_path / 'none'}", "--device", "cpu"])
    err = capsys.readouterr().err
    assert code == 2 and "has no camera branch" in err, err
    assert not (tmp_path / "r.yaml").exists()


# ------------------------------------------------------------------------------------------------ the walks
def _nudge(value: float, toward_inside: bool, bound: float, is_low: bool, is_int: bool) -> float:
    step = 1 if is_int else max(abs(bound), 1.0) * 1e-9
    direction = (1 if is_low else -1) * (1 if toward_inside else -1)
    return value + direction * step


def _probes(rng: Range, is_int: bool) -> list[tuple[float, bool]]:
    """(value, admitted) just inside and just outside each finite end of ``rng``."""
    out = []
    for bound, is_open, is_low in ((rng.low, rng.low_open, True), (rng.high, rng.high_open, False)):
        if bound is None:
            continue
        inside = _nudge(bound, True, bound, is_low, is_int) if is_open else bound
        outside = bound if is_open else _nudge(bound, False, bound, is_low, is_int)
        out += [(int(inside) if is_int else float(inside), True), (int(outside) if is_int else float(outside), False)]
    return out


def _set(data: dict, key: str, value) -> None:
    """Set dotted ``key`` (``a.b[2].c``, ``a.b[1]``) in nested plain data."""
    node = data
    parts = key.replace("]", "").replace("[", ".").split(".")
    for part in parts[:-1]:
        node = node[int(part)] if isinstance(node, list) else node[part]
    last = parts[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


def _cases(cfg) -> list[tuple[str, str, float, bool]]:
    """(base key, key with item index, probe value, admitted) of every ranged setting of ``cfg``."""
    cases = []
    for key, rng, value in ranged_settings(cfg):
        if value is None:
            continue
        if isinstance(value, dict):
            items = [(f"{key}.{k}", v) for k, v in value.items()]
        elif isinstance(value, (list, tuple)):
            items = [(f"{key}[{i}]", v) for i, v in enumerate(value)]
        else:
            items = [(key, value)]
        for item_key, item in items:
            for probe, admitted in _probes(rng, is_int=isinstance(item, int) and not isinstance(item, bool)):
                cases.append((key, item_key, probe, admitted))
    return cases


def _walk(cfg, load, *, base_key=lambda key: key, skip: str = "-") -> set[str]:
    """Try every probe of ``cfg`` through ``load(data)``; returns the keys whose inside value a relation refused."""
    data = config_to_dict(cfg)
    related = set()
    for key, item_key, probe, admitted in _cases(cfg):
        if key.startswith(skip):
            continue
        trial = copy.deepcopy(data)
        _set(trial, item_key, probe)
        name = base_key(item_key)
        if admitted:
            try:
                load(trial)
            except ConfigError as exc:
                assert "out of range" not in str(exc) or name not in str(exc), (item_key, probe, str(exc))
                related.add(base_key(key))
        else:
            with pytest.raises(ConfigError) as info:
                load(trial)
            assert f"{name}: " in str(info.value) and "out of range" in str(info.value), (item_key, probe,
                                                                                           str(info.value))
    return related


def _model_config(name: str, params: dict):
    if name.startswith("bm2cp"):
        from bm2cp.models.bm2cp_config import bm2cp_config

        return bm2cp_config(params)
    from bm2cp.models.config import detector_config

    return detector_config(params)


def test_every_packaged_experiment_loads_and_the_bounds_of_every_setting_hold():
    import yaml

    from bm2cp.engine.experiment import resolved_yaml
    from bm2cp.models.bm2cp_config import BM2CPSections
    from bm2cp.models.config import DetectorConfig

    assert len(EXPERIMENTS) > 40
    seen_experiment, seen_model, related = set(), set(), set()
    for path in EXPERIMENTS:
        cfg = load_experiment(path)
        check_model_params(cfg, str(path))
        resolved = yaml.safe_load(resolved_yaml(cfg))
        for key, rng, value in ranged_settings(cfg):  # the packaged values lie inside their ranges
            rng.check(value, key)
        plain = config_to_dict(cfg)
        plain["model"] = {}
        fingerprint = repr(plain)
        if fingerprint not in seen_experiment:
            seen_experiment.add(fingerprint)
            related |= _walk(cfg, lambda d: config_from_dict(ExperimentConfig, d, str(path)))
        name, params = cfg.model.name, resolved["model"]["params"]
        typed = _model_config(name, params)
        fingerprint = repr((name.startswith("bm2cp"), params))
        if fingerprint in seen_model:
            continue
        seen_model.add(fingerprint)
        if name.startswith("bm2cp"):
            # the typed config nests detector.* / bm2cp.*; the params (and the messages) are flat
            def load(d):
                # the resolved params are complete: the typed sections load them as the presets would
                config_from_dict(DetectorConfig, d["detector"], name)
                config_from_dict(BM2CPSections, d["bm2cp"], name)

            def flat(key: str) -> str:
                return key.split(".", 1)[1]
            flat_related = _walk(typed, load, base_key=flat, skip="detector.comm.")
        else:
            flat_related = _walk(typed, lambda d: config_from_dict(DetectorConfig, d, name))
        related |= flat_related
    assert len(seen_experiment) > 3 and len(seen_model) > 3
    assert related <= RELATED, related - RELATED


def test_every_simulator_preset_and_the_bounds_of_every_setting_hold():
    from bm2cp.sim.config import SimConfig, load_sim_config, preset_names

    related = set()
    for name in preset_names():
        cfg = load_sim_config(name)
        related |= _walk(cfg, lambda d: config_from_dict(SimConfig, d, name),
                         base_key=lambda key: key)
    relations = {k.split("[")[0] if "[" in k.split(".")[0] else k for k in related}
    relations = {".".join(p.split("[")[0] for p in k.split(".")) for k in relations}
    assert relations <= RELATED | {"cameras.width", "rsu_cameras.width"}, relations - RELATED



def _numeric(tp) -> bool:
    import typing

    if tp in (int, float):
        return True
    return any(_numeric(arg) for arg in typing.get_args(tp) if arg is not Ellipsis)


def _unranged(cls, prefix: str = "") -> list[str]:
    import typing

    out = []
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        tp = hints[f.name]
        nested = [a for a in (tp, *typing.get_args(tp)) if dataclasses.is_dataclass(a)]
        if nested:
            for inner in nested:
                out += _unranged(inner, f"{prefix}{f.name}.")
        elif _numeric(tp) and "range" not in f.metadata:
            out.append(f"{prefix}{f.name}")
    return out


def test_every_numeric_setting_declares_a_range():
    from bm2cp.models.bm2cp_config import BM2CPSections
    from bm2cp.models.config import DetectorConfig
    from bm2cp.sim.config import SimConfig

    for cls in (ExperimentConfig, DetectorConfig, BM2CPSections, SimConfig):
        assert _unranged(cls) == [], cls.__name__
