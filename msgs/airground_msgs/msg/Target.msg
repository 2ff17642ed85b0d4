# A target as fused from every observation of its marker.
int32 marker_id
geometry_msgs/Point position    # m, in the inertial frame I
uint32 observation_count
