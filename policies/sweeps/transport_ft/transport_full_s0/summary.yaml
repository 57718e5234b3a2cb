episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1785.0
stopped_by: episodes
session:
  seconds: 1785.0
  env_steps_per_s: 228.6
  updates_per_s: 3.43
  env_seconds: 45.0
  update_seconds: 1588.2
  env_only_steps_per_s: 9059.5
  update_only_per_s: 3.85
