"""ROS 2 curriculum node: serves next goals from the sesn automatic curriculum."""
