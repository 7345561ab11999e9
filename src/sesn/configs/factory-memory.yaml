# factory-geodesic.yaml plus a memory: the networks read HISTORY (sesn.observation: where the
# robot was 2, 6 and 18 s ago, in its own frame), so that a policy can tell a wall or loop it has
# just driven along from a new one (docs/learning.md, What was tried 9).
extends: factory-geodesic
td3:
  network:
    use_history: true              # departure: the networks read HISTORY
ddpg:
  network:
    use_history: true
