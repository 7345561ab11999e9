"""ROS 2 simulator node: a thin adapter over the sesn core world (LiDAR, FCL, people)."""
