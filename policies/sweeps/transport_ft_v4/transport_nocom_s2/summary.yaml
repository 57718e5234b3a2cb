episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1654.3
stopped_by: episodes
session:
  seconds: 1654.3
  env_steps_per_s: 246.6
  updates_per_s: 3.7
  env_seconds: 42.0
  update_seconds: 1487.7
  env_only_steps_per_s: 9719.3
  update_only_per_s: 4.11
