"""ROS 2 policy node: runs the preference-conditioned SESN actor on /scan, /odom, /goal_pose."""
