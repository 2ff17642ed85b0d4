# The mission's phase (paper section III), announced by the UAV on every change;
# outcome and end_reason are set with DONE (the ground station ends the mission when the
# UAV is lost).
uint8 IDLE=0
uint8 TAKE_OFF=1
uint8 COVERAGE=2
uint8 TO_CENTROID=3
uint8 REACHING=4
uint8 LANDING=5
uint8 DONE=6

uint8 OUTCOME_NONE=0
uint8 OUTCOME_ALL_TARGETS_REACHED=1
uint8 OUTCOME_TARGETS_GIVEN_UP=2
uint8 OUTCOME_NO_TARGETS_FOUND=3
uint8 OUTCOME_TIME_LIMIT=4
uint8 OUTCOME_WALL_CLOCK_LIMIT=5
uint8 OUTCOME_INTERRUPTED=6
uint8 OUTCOME_FAILED=7
uint8 OUTCOME_UAV_LOST=8
uint8 OUTCOME_STOPPED=9

std_msgs/Header header
uint8 phase
string end_reason
uint8 outcome
