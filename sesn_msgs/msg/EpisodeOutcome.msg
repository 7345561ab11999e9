# How one navigation episode ended, published by the sim node on /episode.
# All lengths in metres, times in seconds of simulated time (REP 103).

uint8 SUCCESS=0    # the goal was reached without collision
uint8 COLLISION=1  # the robot's footprint touched an obstacle, a wall or a person
uint8 TIMEOUT=2    # the step limit was reached without collision or arrival
uint8 ABORTED=3    # ended from outside (reset service, goal change, shutdown)

# stamp: sim time at which the episode ended; frame_id: the map frame ("map").
std_msgs/Header header
# One of the constants above.
uint8 status
# Index of this episode since the sim node started (0, 1, 2, ...).
uint32 episode
# Number of world steps (dt = 0.1 s each) the episode lasted.
uint32 steps
# Simulated duration of the episode [s].
float64 time
# Length of the path the robot drove [m].
float64 path_length
# Average absolute curvature of the driven path [1/m] (formula in the README).
float64 average_curvature
# The goal of the episode in the map frame [m]; z is 0.
geometry_msgs/Point goal
# The preference in force at the end of the episode.
Preference preference
# Undiscounted sum of the vector reward over the episode: [safety, efficiency, smoothness].
float64[3] vector_return
# Name of the scenario (map) the episode ran on, e.g. "difficult".
string scenario
# Seed of the episode's random draws; -1 when the episode was not seeded.
int64 seed
# Driving style over the episode (sesn.metrics.STYLE_KEYS); NaN where not measured. Bags
# recorded before these fields existed read back with NaN.
# Smallest distance between the robot footprint and any person [m]; NaN when no person.
float64 clearance_people
# Smallest distance between the robot footprint and a static obstacle or wall [m].
float64 clearance_obstacles
# Fraction of steps with a person within the comfort distance d_s.
float64 comfort_time
# Mean linear speed [m/s].
float64 speed
# Fraction of steps driven above the limit of the speed zone the robot was in.
float64 zone_violations
# Mean |dv| [m/s] + |dphi| [rad/s] of the command per step.
float64 jerk
