# Simulated rotation episode through the hardware path: the simulator publishes its truth under
# /sim/truth, the NatNet emulator streams it as Motive would (NatNet 4.1, Y-up, unicast on
# 127.0.0.1:1510), bridge_node and wrench_estimator publish what the agents read (exactly what they
# read on the robots), 5 agents (scripted) close the loop through cmd_vel.
#   ./etcc launch launch/sim_natnet_rotation.yaml   then   ./etcc analyze out/launch_natnet_rotation_bag
# Compare with launch/sim_rotation5.yaml (the simulator publishing the mocap topics itself).
time_limit: 300
# one host: link topics best effort, as in launch/sim_rotation5.yaml (docs/ros_graph.md)
env: {ROS_AUTOMATIC_DISCOVERY_RANGE: LOCALHOST, ETCC_LINK_QOS: best_effort}
defaults:
  agent:     # every agent: a process names this block and gives its robot (launcher.py)
    run: [etcc_agent, agent_node]
    on_exit: ignore
    params: {task: rotation, policy: scripted, n_agents: 5, use_sim_time: true,
      handshake_timeout: 0.3, round_timeout: 0.3, frame_wait: 0.3}
processes:
- name: estop    # `./etcc estop on|off` reaches every agent at once (docs/safety.md)
  run: [etcc_agent, estop_node]
- name: sim
  run: [etcc_sim, sim_node]
  params:
    task: rotation
    robots: [tb3_1, tb3_2, tb3_3, tb3_4, tb3_5]
    mode: lockstep
    episodes: 1
    seed: 7
    wait_for_recorder: true
    lockstep_timeout: 4.0
    truth_prefix: /sim/truth
  required: true
- name: natnet
  run: [etcc_mocap_bridge, natnet_emulator]
  params: {robots: config/robots/sim_tb3x5.yaml, source_prefix: /sim/truth, version: '4.1',
    rate_hz: 10.0, use_sim_time: true}
- name: bridge
  run: [etcc_mocap_bridge, bridge_node]
  params: {robots: config/robots/sim_tb3x5.yaml, stamp_source: server, clock_offset: 0.0,
    silence_timeout: 2.0, use_sim_time: true}
- name: wrench
  run: [etcc_mocap_bridge, wrench_estimator]
  params: {robots: config/robots/sim_tb3x5.yaml, task: rotation, use_sim_time: true}
- {name: tb3_1, defaults: agent, params: {robot: tb3_1}}
- {name: tb3_2, defaults: agent, params: {robot: tb3_2}}
- {name: tb3_3, defaults: agent, params: {robot: tb3_3}}
- {name: tb3_4, defaults: agent, params: {robot: tb3_4}}
- {name: tb3_5, defaults: agent, params: {robot: tb3_5}}
- name: recorder
  run: [etcc_tools, recorder]
  params: {output: out/launch_natnet_rotation_bag, use_sim_time: true}
