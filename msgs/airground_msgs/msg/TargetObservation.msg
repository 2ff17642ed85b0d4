# One marker seen in one camera frame, its position already in I (paper eq. 8).
std_msgs/Header header
string robot                    # the observer
int32 marker_id
geometry_msgs/Point position    # m, the translation of ITM
float64 reprojection_error_px
