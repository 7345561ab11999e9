"""The differential-drive robot: action limits, time step, footprint and kinematics (pure)."""

from __future__ import annotations

import math

import numpy as np

V_MAX = 1.0
"""Robot's own top linear speed in m/s; commands are clipped to v in [0, V_MAX]."""
PHI_MAX = 1.0
"""Largest |angular velocity| in rad/s; commands are clipped to phi in [-PHI_MAX, PHI_MAX]."""
DT = 0.1
"""Simulation time step in seconds."""

FOOTPRINT_LENGTH = 0.5
"""Footprint extent along the robot's heading (x axis of base_link), metres."""
FOOTPRINT_WIDTH = 0.4
"""Footprint extent across the heading (y axis of base_link), metres."""
FOOTPRINT_HALF = (FOOTPRINT_LENGTH / 2.0, FOOTPRINT_WIDTH / 2.0)
"""Half extents (hx, hy) of the rectangular footprint centred on the LiDAR."""
CIRCUMRADIUS = math.hypot(*FOOTPRINT_HALF)
"""Radius of the circle that contains the footprint (0.32 m): the collision pre-check radius."""
INRADIUS = min(FOOTPRINT_HALF)
"""Distance from the centre to the nearest footprint edge (0.2 m)."""


def clip_command(v: np.ndarray | float, phi: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
    """Clip (v, phi) to the robot's limits v in [0, V_MAX], phi in [-PHI_MAX, PHI_MAX]."""
    return np.clip(v, 0.0, V_MAX), np.clip(phi, -PHI_MAX, PHI_MAX)


def wrap_angle(a: np.ndarray | float) -> np.ndarray | float:
    """Wrap an angle (or array of angles) to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def unicycle_step(
    x: np.ndarray | float,
    y: np.ndarray | float,
    yaw: np.ndarray | float,
    v: np.ndarray | float,
    phi: np.ndarray | float,
    dt: float = DT,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One step of differential-drive kinematics, midpoint rule (heading at t + dt/2).

    x' = x + v dt cos(yaw + phi dt / 2), y' = y + v dt sin(yaw + phi dt / 2), yaw' = yaw + phi dt.
    Works elementwise on arrays; the compiled batch kernel uses the same formula.
    """
    mid = np.asarray(yaw) + 0.5 * np.asarray(phi) * dt
    nx = np.asarray(x) + np.asarray(v) * dt * np.cos(mid)
    ny = np.asarray(y) + np.asarray(v) * dt * np.sin(mid)
    nyaw = wrap_angle(np.asarray(yaw) + np.asarray(phi) * dt)
    return nx, ny, np.asarray(nyaw)
