# The people a tracker sees; the simulator publishes every walking person's true state on
# /people once per step, with the stamp of that step's /scan and /odom.
#
# Rule: header.frame_id is the frame of the odometry ("odom"; "map" or "" read as the same
# frame, as the simulator uses them), every value is finite and no radius is negative. The
# policy node rejects any other message with a log line and keeps the people it had. Policies
# that read people (networks with use_people) see the nearest three the scan does not hide.

std_msgs/Header header
sesn_msgs/Person[] people
