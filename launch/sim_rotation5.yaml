# Simulated rotation episode: simulator (lockstep) + 5 agents (scripted controller) + recorder.
#   ./etcc launch launch/sim_rotation5.yaml      then   ./etcc analyze out/launch_rotation_bag
# Swap `policy: scripted` for a policies/ name (e.g. rotation_ours) to run a trained policy.
# The recorder refuses to overwrite: remove out/launch_rotation_bag before a second run.
time_limit: 300
env:
  ROS_AUTOMATIC_DISCOVERY_RANGE: LOCALHOST
processes:
- name: estop    # `./etcc estop on|off` reaches every agent at once (docs/safety.md)
  run: [etcc_agent, estop_node]
- name: sim
  run:
  - etcc_sim
  - sim_node
  params:
    task: rotation
    robots:
    - tb3_1
    - tb3_2
    - tb3_3
    - tb3_4
    - tb3_5
    mode: lockstep
    episodes: 1
    seed: 7
    wait_for_recorder: true
  required: true
- name: tb3_1
  run:
  - etcc_agent
  - agent_node
  on_exit: ignore
  params:
    robot: tb3_1
    task: rotation
    policy: scripted
    use_sim_time: true
    n_agents: 5
    handshake_timeout: 1.0
    round_timeout: 1.0
    frame_wait: 1.0
- name: tb3_2
  run:
  - etcc_agent
  - agent_node
  on_exit: ignore
  params:
    robot: tb3_2
    task: rotation
    policy: scripted
    use_sim_time: true
    n_agents: 5
    handshake_timeout: 1.0
    round_timeout: 1.0
    frame_wait: 1.0
- name: tb3_3
  run:
  - etcc_agent
  - agent_node
  on_exit: ignore
  params:
    robot: tb3_3
    task: rotation
    policy: scripted
    use_sim_time: true
    n_agents: 5
    handshake_timeout: 1.0
    round_timeout: 1.0
    frame_wait: 1.0
- name: tb3_4
  run:
  - etcc_agent
  - agent_node
  on_exit: ignore
  params:
    robot: tb3_4
    task: rotation
    policy: scripted
    use_sim_time: true
    n_agents: 5
    handshake_timeout: 1.0
    round_timeout: 1.0
    frame_wait: 1.0
- name: tb3_5
  run:
  - etcc_agent
  - agent_node
  on_exit: ignore
  params:
    robot: tb3_5
    task: rotation
    policy: scripted
    use_sim_time: true
    n_agents: 5
    handshake_timeout: 1.0
    round_timeout: 1.0
    frame_wait: 1.0
- name: recorder
  run:
  - etcc_tools
  - recorder
  params:
    output: out/launch_rotation_bag
    use_sim_time: true
