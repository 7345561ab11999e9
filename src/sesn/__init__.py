"""SESN: preference-conditioned navigation for factory UGVs, the ROS-free core.

Importing ``sesn`` registers the Gymnasium environment ``sesn/FactoryNav-v0``.
This package never imports rclpy: the ROS nodes in sesn_sim, sesn_policy and
sesn_curriculum are thin adapters over it.
"""

from sesn.preferences import PreferenceError, validate_preference

__version__ = "0.1.0"

__all__ = ["PreferenceError", "__version__", "validate_preference"]

import importlib.util as _importlib_util

if _importlib_util.find_spec("sesn.registration") is not None:  # provided by the world module
    import sesn.registration  # noqa: F401
