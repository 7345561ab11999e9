"""SESN: preference-conditioned navigation for factory UGVs, the ROS-free core.

Importing ``sesn`` registers the Gymnasium environment ``sesn/FactoryNav-v0``.
The library never imports rclpy: the ROS nodes in sesn_sim, sesn_policy and
sesn_curriculum are thin adapters over it. Only the command modules that drive
the ROS graph (``sesn record``, ``sesn up``, ``sesn demo``, ``sesn train
--backend ros``) import rclpy, lazily, when they run.
"""

import sesn.registration  # noqa: F401  (registers sesn/FactoryNav-v0)
from sesn.preferences import PreferenceError, validate_preference

__version__ = "0.1.0"

__all__ = ["PreferenceError", "__version__", "validate_preference"]
