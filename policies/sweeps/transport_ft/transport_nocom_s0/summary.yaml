episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1776.0
stopped_by: episodes
session:
  seconds: 1776.0
  env_steps_per_s: 229.7
  updates_per_s: 3.45
  env_seconds: 42.7
  update_seconds: 1585.4
  env_only_steps_per_s: 9561.8
  update_only_per_s: 3.86
