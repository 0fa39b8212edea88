"""An Okami env config for LeRobot's env registry (``--env.type=okami``), so that ``lerobot-eval`` (and
``lerobot-train``'s periodic evaluation) run policies in the Okami suite::

    lerobot-eval --policy.path=runs/x/checkpoints/last/pretrained_model --env.type=okami \\
        --env.task=OkamiDrawer-v0 --eval.n_episodes=10 --eval.batch_size=1

Observations are gym-aloha's ``pixels_agent_pos`` layout (``pixels/robotview``, ``agent_pos``), which
LeRobot maps to ``observation.images.robotview`` and ``observation.state``. Registered on import; the
``lerobot_policy_okami`` plugin imports it at LeRobot's start-up.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from lerobot.configs.types import FeatureType, PolicyFeature
from lerobot.envs.configs import EnvConfig

from okami_envs.robot import ACTION_DIM


@EnvConfig.register_subclass("okami")
@dataclass
class OkamiEnvConfig(EnvConfig):
    """``task`` is a Gymnasium id of the suite (``OkamiSalt-v0``, ``OkamiDrawer-v0``, …); the head
    camera renders ``observation_height`` × ``observation_width`` (match the training dataset's)."""

    task: str | None = "OkamiDrawer-v0"
    fps: int = 20
    episode_length: int | None = None
    """Control steps per episode; None: the task's own limit."""
    obs_type: str = "pixels_agent_pos"
    observation_height: int = 224
    observation_width: int = 224
    render_mode: str = "rgb_array"
    features: dict[str, PolicyFeature] = field(
        default_factory=lambda: {"action": PolicyFeature(type=FeatureType.ACTION, shape=(ACTION_DIM,))}
    )
    features_map: dict[str, str] = field(
        default_factory=lambda: {
            "action": "action",
            "agent_pos": "observation.state",
            "pixels/robotview": "observation.images.robotview",
        }
    )

    def __post_init__(self) -> None:
        self.features["agent_pos"] = PolicyFeature(type=FeatureType.STATE, shape=(ACTION_DIM,))
        self.features["pixels/robotview"] = PolicyFeature(
            type=FeatureType.VISUAL, shape=(self.observation_height, self.observation_width, 3)
        )

    @property
    def package_name(self) -> str:
        return "okami_envs"

    @property
    def gym_id(self) -> str:
        return str(self.task)

    @property
    def gym_kwargs(self) -> dict:
        kw: dict = {
            "obs_type": self.obs_type,
            "render_mode": self.render_mode,
            "width": self.observation_width,
            "height": self.observation_height,
        }
        if self.episode_length is not None:
            kw["max_episode_steps"] = self.episode_length
        return kw
