# A ground robot's task ended: normally it came within the reach radius of its target.
# The coordinator publishes ABANDONED (robot "coordinator") when no robot is left to try.
uint8 REACHED=0
uint8 GAVE_UP=1
uint8 ABANDONED=2

std_msgs/Header header
string robot
int32 target_id
uint8 outcome
geometry_msgs/Point position    # m, where the robot was, in I
