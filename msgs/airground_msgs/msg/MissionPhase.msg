# The mission's phase (paper section III), announced by the UAV on every change;
# end_reason is set with DONE.
uint8 IDLE=0
uint8 TAKE_OFF=1
uint8 COVERAGE=2
uint8 TO_CENTROID=3
uint8 REACHING=4
uint8 LANDING=5
uint8 DONE=6

std_msgs/Header header
uint8 phase
string end_reason
