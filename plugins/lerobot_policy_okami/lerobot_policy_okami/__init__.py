"""LeRobot imports installed distributions named ``lerobot_policy_*`` at start-up
(``lerobot.utils.import_utils.register_third_party_plugins``); importing this one registers okami's
policies with LeRobot's config registry, so ``lerobot-train --policy.type=act_dinov2`` finds them."""

import policies.act_dinov2  # noqa: F401  (registers act_dinov2)
