# One motion-capture frame: every tracked body's pose and velocity in one message, on /mocap/frame,
# published by the simulator and the mocap bridge beside the per-body /mocap/<body>/pose and
# /twist topics (same frame, same stamp, same values). An agent reads this one topic instead of
# one pose topic per body and the payload's twist: at N = 8 one message a period instead of ten
# (docs/ros_graph.md, benchmarks/graph_bench.md).
std_msgs/Header header    # stamp: the frame time (as the per-body topics); frame_id: world
uint32 frame              # frame number (simulator: its frame counter; bridge: NatNet's)
string[] bodies           # the bodies tracked in this frame; an untracked one is left out, as its
                          # per-body topics then publish nothing
# Flat arrays, one row per entry of bodies, not geometry_msgs/Pose[]: rclpy makes one array.array
# of a float64[] but three Python objects per body of a Pose[] (and as many per Twist)
float64[] poses           # 7 per body, world frame: x y z qx qy qz qw
float64[] twists          # 6 per body, world frame: vx vy vz wx wy wz; NaN where the velocity is
                          # not known (the bridge's first frames of a body)
