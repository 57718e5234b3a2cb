# Robots file of a lab: which Motive rigid body is the payload and which is which TurtleBot3, and
# how the bridge reaches Motive. Read by bridge_node, wrench_estimator and natnet_emulator
# (etcc_mocap_bridge.robots.load_robots validates it; docs/bringup.md explains every key).
# Copy it for your lab and change the addresses, names and ids to what Motive shows.
format: etcc-robots-1

mocap:                            # bridge_node defaults; its ROS parameters override them
  server_address: 192.168.1.10    # the Motive PC (Streaming pane: "Local Interface")
  local_address: 192.168.1.20     # this control PC's address on that network
  multicast: true                 # Motive "Transmission Type": Multicast (or false: Unicast)
  multicast_group: 239.255.42.99  # Motive's default
  command_port: 1510              # Motive's defaults
  data_port: 1511
  up_axis: z                      # set Motive's streaming "Up Axis" to Z; 'y' if left at Y

payload:                          # ROS name is always "payload"
  rigid_body: payload_bar         # the rigid body's name in Motive (from its model definitions)
  id: 100                         # its Streaming ID in Motive (Properties pane); optional

robots:                           # order = MocapStatus order; names are ROS names (/mocap/<name>/pose)
  - name: tb3_1
    rigid_body: tb3_1
    id: 1
    namespace: /tb3_1             # turtlebot3_node launched with namespace:=tb3_1
    cmd_vel_type: TwistStamped    # ROBOTIS jazzy burger.yaml: enable_stamped_cmd_vel: true
  - name: tb3_2
    rigid_body: tb3_2
    id: 2
    namespace: /tb3_2
    cmd_vel_type: TwistStamped
  - name: tb3_3
    rigid_body: tb3_3
    id: 3
    namespace: /tb3_3
    cmd_vel_type: TwistStamped
  - name: tb3_4
    rigid_body: tb3_4
    id: 4
    namespace: /tb3_4
    cmd_vel_type: TwistStamped
  - name: tb3_5                   # e.g. a robot still on a Humble image, or the fake node
    rigid_body: tb3_5
    id: 5
    namespace: /tb3_5
    cmd_vel_type: Twist
