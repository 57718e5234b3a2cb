episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1709.8
stopped_by: episodes
session:
  seconds: 1709.8
  env_steps_per_s: 238.6
  updates_per_s: 3.58
  env_seconds: 44.4
  update_seconds: 1531.4
  env_only_steps_per_s: 9184.7
  update_only_per_s: 4.0
