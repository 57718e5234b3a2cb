# Simulated rotation episode: simulator (lockstep) + 5 agents (scripted controller) + recorder.
#   ./etcc launch launch/sim_rotation5.yaml      then   ./etcc analyze out/launch_rotation_bag
# Swap `policy: scripted` for a policies/ name (e.g. rotation_ours) to run a trained policy.
# The recorder refuses to overwrite: remove out/launch_rotation_bag before a second run.
time_limit: 300
env:
  ROS_AUTOMATIC_DISCOVERY_RANGE: LOCALHOST
  # one host: link topics best effort (shared memory loses nothing; docs/ros_graph.md). The
  # same for every process of the team: a reliable reader does not match a best-effort writer
  ETCC_LINK_QOS: best_effort
defaults:
  agent:     # every agent: a process names this block and gives its robot (launcher.py)
    run: [etcc_agent, agent_node]
    on_exit: ignore
    params:
      task: rotation
      policy: scripted
      use_sim_time: true
      n_agents: 5
      handshake_timeout: 0.3   # lockstep on one host: generous, yet a dead partner (waited for until it
                               # counts as quiet, quiet_after = 3 steps) stalls the others < 2 s
      round_timeout: 0.3
      frame_wait: 0.3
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
- {name: tb3_1, defaults: agent, params: {robot: tb3_1}}
- {name: tb3_2, defaults: agent, params: {robot: tb3_2}}
- {name: tb3_3, defaults: agent, params: {robot: tb3_3}}
- {name: tb3_4, defaults: agent, params: {robot: tb3_4}}
- {name: tb3_5, defaults: agent, params: {robot: tb3_5}}
- name: recorder
  run:
  - etcc_tools
  - recorder
  params:
    output: out/launch_rotation_bag
    use_sim_time: true
