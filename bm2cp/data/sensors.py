"""Per-agent sensor availability: which modality each agent of a cooperative sample keeps.

A setting is written as comma-separated ``KEY=VALUE`` items, e.g. ``ego=camera,nearby=lidar,id:-1=both``:

- ``ego``: the ego agent; ``nearby``: every collaborator; ``id:<int>``: the agent with that dataset id
  (takes precedence over its role, so it follows the agent when the ego is drawn at random).
- values: ``lidar`` (the camera is removed), ``camera`` (the LiDAR is removed) or ``both`` (nothing removed).

The empty string means ``ego=both,nearby=both``. A setting only *removes* sensors (sets them to ``None``, the
project's convention for a missing sensor); it never invents one an agent does not have. This is the value of
``bm2cp eval --sensors ...`` and of the ``sensors`` key of :class:`~bm2cp.data.cooperative.CooperativeConfig`,
and reproduces the paper's missing-sensor table (ego / nearby equipped with camera, LiDAR or both).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Literal

from bm2cp.config import ranged
from bm2cp.data.types import AgentFrame
from bm2cp.errors import ConfigError

Modality = Literal["lidar", "camera", "both"]
MODALITIES: tuple[str, ...] = ("lidar", "camera", "both")


def _check_modality(value: str, where: str) -> str:
    if value not in MODALITIES:
        raise ConfigError(f"sensor setting {where}: {value!r} is not one of {list(MODALITIES)}")
    return value


@dataclass(frozen=True, kw_only=True)
class SensorSetting:
    """Which modality each agent keeps.

    Attributes:
        ego: modality kept by the ego agent.
        nearby: modality kept by every collaborator.
        per_id: dataset agent id -> modality, overriding ``ego`` / ``nearby`` for that agent.
    """

    ego: str = "both"
    nearby: str = "both"
    per_id: dict[int, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        _check_modality(self.ego, "ego")
        _check_modality(self.nearby, "nearby")
        for agent_id, value in self.per_id.items():
            if not isinstance(agent_id, int) or isinstance(agent_id, bool):
                raise ConfigError(f"sensor setting: agent id {agent_id!r} is not an integer")
            _check_modality(value, f"id:{agent_id}")

    @classmethod
    def parse(cls, text: str | None) -> "SensorSetting":
        """Parse ``ego=camera,nearby=lidar,id:-1=lidar``; raises :class:`ConfigError` naming the bad item."""
        ego, nearby, per_id = "both", "both", {}
        seen: set[str] = set()
        for raw in (text or "").split(","):
            item = raw.strip()
            if not item:
                continue
            if item.count("=") != 1:
                raise ConfigError(f"sensor setting {text!r}: item {item!r} is not KEY=VALUE "
                                  "(keys: ego, nearby, id:<agent id>; values: lidar, camera, both)")
            key, value = (s.strip().lower() for s in item.split("="))
            if key in seen:
                raise ConfigError(f"sensor setting {text!r}: {key!r} is given twice")
            seen.add(key)
            _check_modality(value, f"{text!r}, item {item!r}")
            if key == "ego":
                ego = value
            elif key == "nearby":
                nearby = value
            elif key.startswith("id:"):
                try:
                    agent_id = int(key[3:])
                except ValueError:
                    raise ConfigError(f"sensor setting {text!r}: {key[3:]!r} in {item!r} is not an integer "
                                      "agent id") from None
                per_id[agent_id] = value
            else:
                raise ConfigError(f"sensor setting {text!r}: unknown key {key!r} in {item!r} "
                                  "(keys: ego, nearby, id:<agent id>)")
        return cls(ego=ego, nearby=nearby, per_id=per_id)

    def __str__(self) -> str:
        items = [f"ego={self.ego}", f"nearby={self.nearby}"]
        items += [f"id:{k}={v}" for k, v in sorted(self.per_id.items())]
        return ",".join(items)

    @property
    def is_full(self) -> bool:
        """True when the setting removes nothing."""
        return self.ego == "both" and self.nearby == "both" and all(v == "both" for v in self.per_id.values())

    def modality_for(self, agent_id: int, *, is_ego: bool) -> str:
        """The modality an agent keeps: its id override, else its role's."""
        if agent_id in self.per_id:
            return self.per_id[agent_id]
        return self.ego if is_ego else self.nearby

    def apply(self, agent: AgentFrame, *, is_ego: bool) -> AgentFrame:
        """A copy of ``agent`` with the removed modality set to ``None`` (the input is not changed)."""
        keep = self.modality_for(agent.agent_id, is_ego=is_ego)
        if keep == "both":
            return agent
        if keep == "lidar":
            return dataclasses.replace(agent, cameras=None)
        return dataclasses.replace(agent, points=None)


def check_setting_fits_model(setting: SensorSetting, modalities: str, *, model: str, where: str) -> None:
    """ConfigError (naming ``where``, the flag or key the setting came from) when ``setting`` leaves an agent
    only the sensor that a model reading ``modalities`` (``lidar``, ``camera`` or ``both``) has no branch for:
    that agent would reach the model with no input at all."""
    lacking = {"lidar": "camera", "camera": "lidar"}.get(modalities)
    if lacking is None:
        return
    roles = [("ego", setting.ego), ("nearby", setting.nearby)]
    roles += [(f"id:{k}", v) for k, v in sorted(setting.per_id.items())]
    bad = [f"{role}={value}" for role, value in roles if value == lacking]
    if bad:
        raise ConfigError(f"{where} {','.join(bad)}: model {model!r} has no {lacking} branch (it reads "
                          f"{modalities} only), so these agents would have no input")


def has_any_sensor(agent: AgentFrame) -> bool:
    """True when the agent still has a LiDAR or at least one camera."""
    return agent.has_lidar or agent.has_camera


@dataclass(kw_only=True)
class SensorDropoutConfig:
    """Random sensor drop-out in training (issue 12's optional ``data.sensor_dropout``; the paper trains without
    it and claims robustness, so its Table 2 is reported with and without).

    Per training sample, each agent that has both a LiDAR and a camera loses its LiDAR with probability
    ``lidar_prob`` or else its cameras with probability ``camera_prob`` (one uniform draw per agent, so never
    both: an agent never ends without a sensor). ``include_ego``: the ego is dropped like the collaborators;
    default True, because the paper's missing-sensor table has rows where the ego has only a camera or only a
    LiDAR, which training must then have seen.
    """

    lidar_prob: float = ranged(0.0, ge=0.0, le=1.0)
    camera_prob: float = ranged(0.0, ge=0.0, le=1.0)
    include_ego: bool = True

    def __post_init__(self) -> None:
        for name in ("lidar_prob", "camera_prob"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ConfigError(f"sensor_dropout.{name}: {value} is not in [0, 1]")
        if self.lidar_prob + self.camera_prob > 1.0:
            raise ConfigError(f"sensor_dropout: lidar_prob + camera_prob = {self.lidar_prob + self.camera_prob} "
                              "exceeds 1 (one sensor at most is dropped per agent)")


def drop_sensors(agents: list[AgentFrame], config: SensorDropoutConfig, draws: list[float]) -> list[AgentFrame]:
    """``agents`` (ego first) with sensors dropped per :class:`SensorDropoutConfig`; ``draws``: one uniform [0, 1)
    number per agent, in the same order. Agents are copied when changed, never modified."""
    if len(draws) != len(agents):
        raise ValueError(f"need one draw per agent: {len(draws)} draws for {len(agents)} agents")
    out = []
    for k, (agent, u) in enumerate(zip(agents, draws)):
        if (k == 0 and not config.include_ego) or not (agent.has_lidar and agent.has_camera):
            out.append(agent)
        elif u < config.lidar_prob:
            out.append(dataclasses.replace(agent, points=None))
        elif u < config.lidar_prob + config.camera_prob:
            out.append(dataclasses.replace(agent, cameras=None))
        else:
            out.append(agent)
    return out
