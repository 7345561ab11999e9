"""Registers ``sesn/FactoryNav-v0`` with Gymnasium (imported by ``sesn/__init__.py``).

The entry point is a string, so registering does not import the simulator (or compile it).
"""

from __future__ import annotations

import gymnasium as gym

ENV_ID = "sesn/FactoryNav-v0"
"""Gymnasium id of sesn.env.FactoryNavEnv."""

if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="sesn.env:FactoryNavEnv")
