# Robots file of the simulated lab: the NatNet emulator streams the simulator's bodies under these
# names and ids on 127.0.0.1, and the bridge reads them back (launch/sim_natnet_rotation.yaml).
format: etcc-robots-1
mocap:
  server_address: 127.0.0.1
  local_address: 127.0.0.1
  multicast: false
  command_port: 1510
  data_port: 1511
  up_axis: y                      # the emulator streams Motive's default Y-up: the bridge converts
payload: {rigid_body: Payload, id: 1}
robots:
  - {name: tb3_1, rigid_body: TB3_1, id: 2}
  - {name: tb3_2, rigid_body: TB3_2, id: 3}
  - {name: tb3_3, rigid_body: TB3_3, id: 4}
  - {name: tb3_4, rigid_body: TB3_4, id: 5}
  - {name: tb3_5, rigid_body: TB3_5, id: 6}
