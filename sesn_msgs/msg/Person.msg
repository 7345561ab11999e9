# One tracked person, in the frame of the People message that holds it.

# Centre of the person's body, m (z ignored).
geometry_msgs/Point position
# Ground velocity, m/s (z ignored).
geometry_msgs/Vector3 velocity
# Radius of the body's disc, m (>= 0).
float64 radius
