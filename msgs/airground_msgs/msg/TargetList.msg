# The targets found so far (the UAV republishes it whenever it changes).
std_msgs/Header header
Target[] targets
