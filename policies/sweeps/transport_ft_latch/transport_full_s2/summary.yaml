episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1706.0
stopped_by: episodes
session:
  seconds: 1706.0
  env_steps_per_s: 239.2
  updates_per_s: 3.59
  env_seconds: 46.0
  update_seconds: 1523.2
  env_only_steps_per_s: 8879.0
  update_only_per_s: 4.02
