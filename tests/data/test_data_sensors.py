import itertools

import pytest
from data_fakes import agent, frame

from bm2cp.data.cooperative import CooperativeConfig, CooperativeSampleBuilder
from bm2cp.data.sensors import SensorSetting
from bm2cp.errors import ConfigError


def test_parse_and_round_trip():
    s = SensorSetting.parse("ego=camera, nearby=lidar,id:-1=both")
    assert (s.ego, s.nearby, s.per_id) == ("camera", "lidar", {-1: "both"})
    assert SensorSetting.parse(str(s)) == s
    assert SensorSetting.parse("") == SensorSetting() and SensorSetting().is_full
    assert SensorSetting.parse("NEARBY=Camera").nearby == "camera"
    assert not s.is_full


@pytest.mark.parametrize("text, match", [
    ("ego=radar", "'radar' is not one of"),
    ("ego", "not KEY=VALUE"),
    ("ego=lidar=camera", "not KEY=VALUE"),
    ("front=lidar", "unknown key 'front'"),
    ("id:x=lidar", "'x' .* is not an integer"),
    ("ego=lidar,ego=camera", "given twice"),
])
def test_bad_text_is_a_config_error(text, match):
    with pytest.raises(ConfigError, match=match):
        SensorSetting.parse(text)


@pytest.mark.parametrize("ego_mode, nearby_mode", list(itertools.product(["lidar", "camera", "both"], repeat=2)))
def test_every_combination_removes_the_right_modality(ego_mode, nearby_mode):
    f = frame([agent(0, 0, 0), agent(1, 10, 0), agent(-1, 5, 5, infra=True)])
    cfg = CooperativeConfig(sensors=f"ego={ego_mode},nearby={nearby_mode}")
    s = CooperativeSampleBuilder(config=cfg).build(f)
    assert s.num_agents == 3  # every agent had both sensors: nobody is left without one
    for k, a in enumerate(s.agents):
        mode = ego_mode if k == 0 else nearby_mode
        assert a.has_lidar == (mode in ("lidar", "both"))
        assert a.has_camera == (mode in ("camera", "both"))
        assert (a.points is None) == (mode == "camera") and (a.cameras is None) == (mode == "lidar")
    # The input frame is not modified, and GT does not depend on the setting.
    assert all(a.points is not None and a.cameras is not None for a in f.agents.values())
    full = CooperativeSampleBuilder(config=CooperativeConfig()).build(f)
    assert (s.gt_ids == full.gt_ids).all()


def test_id_override_and_agents_left_without_sensor_are_dropped():
    f = frame([agent(0, 0, 0), agent(1, 10, 0, n_cameras=0), agent(-1, 5, 5, infra=True), agent(3, 20, 0)])
    b = CooperativeSampleBuilder(config=CooperativeConfig(sensors="nearby=camera,id:-1=lidar"))
    s = b.build(f)
    ids = [a.agent_id for a in s.agents]
    assert 1 not in ids  # camera-only setting on an agent without camera: no sensor left
    assert ids == [0, -1, 3]
    infra = s.agents[1]
    assert infra.has_lidar and not infra.has_camera  # the id override wins over "nearby"
    assert s.agents[2].has_camera and not s.agents[2].has_lidar
    assert s.to_ego.shape == (3, 4, 4)


def test_ego_is_kept_even_without_sensor_and_random_ego_avoids_it():
    f = frame([agent(0, 0, 0, n_cameras=0), agent(1, 10, 0)])
    b = CooperativeSampleBuilder(config=CooperativeConfig(sensors="ego=camera"))
    s = b.build(f)
    assert s.ego_id == 0 and not s.agents[0].has_lidar and not s.agents[0].has_camera
    assert s.num_agents == 2
    import numpy as np
    assert {b.choose_ego(f, rng=np.random.default_rng(i)) for i in range(20)} == {1}
