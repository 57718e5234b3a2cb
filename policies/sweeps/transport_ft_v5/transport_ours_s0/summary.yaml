episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2033.3
stopped_by: episodes
session:
  seconds: 2033.3
  env_steps_per_s: 200.7
  updates_per_s: 3.01
  env_seconds: 54.7
  update_seconds: 1816.7
  env_only_steps_per_s: 7460.5
  update_only_per_s: 3.37
