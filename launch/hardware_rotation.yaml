# Rotation with 5 TurtleBot3s on the hardware path: OptiTrack bridge + contact-wrench estimator +
# goal + 5 agents (scripted controller) + recorder, on the control PC (docs/bringup.md).
#   ./etcc launch launch/hardware_rotation.yaml        then   ./etcc analyze out/hardware_rotation_bag
# The simulator's counterpart is launch/sim_rotation5.yaml: the agents' parameters are the same
# except use_sim_time (wall clock here), the lockstep timeouts (the defaults here) and cmd_vel_type
# (per robot, from config/robots/lab_example.yaml). Swap `policy: scripted` for a policies/ name
# (e.g. rotation_ours) to run a trained policy; `policy: idle` never moves (bring-up).
# Before the first run: edit config/robots/lab_example.yaml (addresses, rigid-body names, ids), start
# turtlebot3_node on every robot with namespace:=tb3_i, and the cmd_vel watchdog (docs/safety.md).
# ROS_DOMAIN_ID: set the same one here (env:) and on the robots; remove out/hardware_rotation_bag
# before a second run (the recorder refuses to overwrite).
time_limit: 120
defaults:
  agent:     # every agent: a process names this block and gives its robot (launcher.py)
    run: [etcc_agent, agent_node]
    params: {task: rotation, policy: scripted, n_agents: 5, use_sim_time: false,
      cmd_vel_type: TwistStamped}
processes:
- name: estop    # `./etcc estop on|off` reaches every agent at once (docs/safety.md)
  run: [etcc_agent, estop_node]
- name: bridge
  run: [etcc_mocap_bridge, bridge_node]
  params: {robots: config/robots/lab_example.yaml}
- name: wrench
  run: [etcc_mocap_bridge, wrench_estimator]
  params: {robots: config/robots/lab_example.yaml, task: rotation}
- name: goal
  run: [etcc_mocap_bridge, goal_publisher]
  params:
    task: rotation
    goal: [2.0, 2.0, 0.0]
- {name: tb3_1, defaults: agent, params: {robot: tb3_1}}
- {name: tb3_2, defaults: agent, params: {robot: tb3_2}}
- {name: tb3_3, defaults: agent, params: {robot: tb3_3}}
- {name: tb3_4, defaults: agent, params: {robot: tb3_4}}
- {name: tb3_5, defaults: agent, params: {robot: tb3_5, cmd_vel_type: Twist}}
- name: recorder
  run: [etcc_tools, recorder]
  params: {output: out/hardware_rotation_bag, use_sim_time: false}
