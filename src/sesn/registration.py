"""Registers ``sesn/FactoryNav-v0`` and ``sesn/FactoryNav-mo-v0`` with Gymnasium (imported by
``sesn/__init__.py``).

The entry points are strings, so registering does not import the simulator (or compile it), nor
mo_gymnasium. MO-Gymnasium's ``make`` is Gymnasium's ``make`` with the env checker off, so it
finds the multi-objective env in the same registry (import ``sesn`` before or after
``mo_gymnasium``).
"""

from __future__ import annotations

import gymnasium as gym

ENV_ID = "sesn/FactoryNav-v0"
"""Gymnasium id of sesn.env.FactoryNavEnv."""

MO_ENV_ID = "sesn/FactoryNav-mo-v0"
"""Gymnasium / MO-Gymnasium id of sesn.mo_env.MOFactoryNavEnv (vector reward)."""

if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="sesn.env:FactoryNavEnv")

if MO_ENV_ID not in gym.registry:
    # the passive env checker wants a scalar reward; mo_gymnasium.make turns it off as well
    gym.register(id=MO_ENV_ID, entry_point="sesn.mo_env:MOFactoryNavEnv",
                 disable_env_checker=True)
