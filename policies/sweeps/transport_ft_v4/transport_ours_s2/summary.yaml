episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1694.8
stopped_by: episodes
session:
  seconds: 1694.8
  env_steps_per_s: 240.7
  updates_per_s: 3.61
  env_seconds: 43.1
  update_seconds: 1524.8
  env_only_steps_per_s: 9469.5
  update_only_per_s: 4.01
