# The task one allocation round gives one ground robot. target_id -1 means no task: stop
# where you are, or with park, drive to goal and stop there. round increases with every
# allocation, so a robot ignores stale ones.
std_msgs/Header header
uint32 round
string robot
int32 target_id
geometry_msgs/Point goal        # m, in the inertial frame I
bool park
