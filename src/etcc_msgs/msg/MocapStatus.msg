# Tracking state of every body the mocap source (bridge or simulator) knows, published with each
# frame on /mocap/status. A body with tracked=false has no valid pose this frame: its pose topic
# is not published for that frame, so consumers see it go stale.

std_msgs/Header header          # stamp: the mocap frame time
uint32 frame
string[] bodies
bool[] tracked
float32 rate_hz                 # measured frame rate
uint32 bad_packets              # malformed packets counted since start
bool silent                     # the mocap server sent no frame for its silence timeout (bridge);
                                # then every body is untracked and no pose is published
float32 seconds_since_frame     # age of the newest frame when this status was sent (bridge)
