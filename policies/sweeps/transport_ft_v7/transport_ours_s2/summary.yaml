episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1706.1
stopped_by: episodes
session:
  seconds: 1706.1
  env_steps_per_s: 239.1
  updates_per_s: 3.59
  env_seconds: 44.5
  update_seconds: 1529.4
  env_only_steps_per_s: 9167.5
  update_only_per_s: 4.0
