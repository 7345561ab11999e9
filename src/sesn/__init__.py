"""SESN: preference-conditioned navigation for factory UGVs, the ROS-free core.

Importing ``sesn`` registers the Gymnasium environment ``sesn/FactoryNav-v0`` and its
multi-objective twin ``sesn/FactoryNav-mo-v0`` (vector reward, for ``mo_gymnasium.make``).
The library never imports rclpy and knows nothing of nodes: the ROS nodes in
sesn_sim, sesn_policy and sesn_curriculum are thin adapters over it, and the
commands that drive the graph (``sesn up / record / demo / view``, ``sesn train
--backend ros``) are registered by sesn_bringup and sesn_policy as entry points
(groups ``sesn.commands`` and ``sesn.training_backends``). A test checks that
importing every core module leaves rclpy unimported.
"""

import sesn.registration  # noqa: F401  (registers sesn/FactoryNav-v0 and -mo-v0)
from sesn.preferences import PreferenceError, validate_preference

__version__ = "0.1.0"

__all__ = ["PreferenceError", "__version__", "validate_preference"]
