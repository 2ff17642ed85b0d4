# The quadrotor's inputs (paper eqs. 1-3): the total thrust along body z and the body torques.
std_msgs/Header header
float64 thrust                  # N
geometry_msgs/Vector3 torque    # N m, in the body frame B
