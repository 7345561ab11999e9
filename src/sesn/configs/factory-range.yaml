# factory-detour.yaml plus a longer LiDAR and open sectors, aimed at the doorway halls and
# aisles (docs/learning.md, What was tried 15): with the paper's 3.5 m range a doorway more than
# ~3 m along the wall is beyond every beam, and the min-pooled 8-degree sectors hide a 1.2 m
# opening seen from more than ~4 m. A 10 m range (the class of factory safety LiDARs) and the
# max-pooled scan beside the min-pooled one (network.scan_open) let the policy see where a wall
# has its door.
extends: factory-detour
env:
  lidar_range: 10.0                # departure: 10 m LiDAR (paper: 3.5 m)
td3:
  network:
    scan_open: true                # departure: and max-pooled sectors (the farthest return)
