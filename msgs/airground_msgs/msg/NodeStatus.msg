# A node process announcing itself (transient local, so a late joiner sees every node
# already running) and, with STOPPED, its orderly end.
uint8 RUNNING=1
uint8 STOPPED=2
uint8 LOST=3                    # never sent: a reader reports it when the node's liveliness lease ran out

std_msgs/Header header
string node                     # the node's name: sim, uav, coordinator, gcs, ugv0, ...
string role                     # sim | uav | coordinator | ugv | gcs
uint32 pid
uint8 state
