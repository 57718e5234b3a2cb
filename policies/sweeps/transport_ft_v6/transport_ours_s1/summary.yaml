episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1671.7
stopped_by: episodes
session:
  seconds: 1671.7
  env_steps_per_s: 244.1
  updates_per_s: 3.66
  env_seconds: 42.3
  update_seconds: 1504.5
  env_only_steps_per_s: 9638.6
  update_only_per_s: 4.07
