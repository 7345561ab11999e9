# An operator's driving-style preference w = [safety, efficiency, smoothness].
#
# Rule: every component is finite and non-negative, and the three sum to 1
# (within 1e-3). The policy node rejects any other message with a log line and
# keeps the preference it had. Published on /preference with transient-local
# durability, so a node that starts late still receives the last one.

# Weight of the safety objective r_s (clearance from obstacles, speed limits).
float32 safety
# Weight of the efficiency objective r_e (progress to the goal, time, not idling).
float32 efficiency
# Weight of the smoothness objective r_m (small changes of linear and angular velocity).
float32 smoothness
