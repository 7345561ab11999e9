"""SESN: preference-conditioned navigation for factory UGVs, the ROS-free core.

Importing ``sesn`` registers the Gymnasium environment ``sesn/FactoryNav-v0``.
This package never imports rclpy: the ROS nodes in sesn_sim, sesn_policy and
sesn_curriculum are thin adapters over it.
"""

from sesn.preferences import PreferenceError, validate_preference

__version__ = "0.1.0"

__all__ = ["PreferenceError", "__version__", "validate_preference"]

try:  # registration needs the env module, which the world issue provides
    from sesn import registration as _registration  # noqa: F401
except ModuleNotFoundError as exc:  # pragma: no cover - only while the env is absent
    if exc.name != "sesn.registration":
        raise
