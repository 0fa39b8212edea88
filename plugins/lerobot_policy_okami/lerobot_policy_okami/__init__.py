"""LeRobot imports installed distributions named ``lerobot_policy_*`` at start-up
(``lerobot.utils.import_utils.register_third_party_plugins``); importing this one registers okami's
policy (``--policy.type=act_dinov2``) and its env suite (``--env.type=okami``) with LeRobot's registries."""

import okami_envs.lerobot_env  # noqa: F401  (registers the okami env config)
import policies.act_dinov2  # noqa: F401  (registers act_dinov2)
