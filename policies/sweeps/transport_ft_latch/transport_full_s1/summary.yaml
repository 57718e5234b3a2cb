episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1700.0
stopped_by: episodes
session:
  seconds: 1700.0
  env_steps_per_s: 240.0
  updates_per_s: 3.6
  env_seconds: 43.3
  update_seconds: 1526.2
  env_only_steps_per_s: 9422.7
  update_only_per_s: 4.01
