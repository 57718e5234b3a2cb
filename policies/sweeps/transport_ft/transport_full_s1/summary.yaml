episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2209.1
stopped_by: episodes
session:
  seconds: 2209.1
  env_steps_per_s: 184.7
  updates_per_s: 2.77
  env_seconds: 56.2
  update_seconds: 1964.7
  env_only_steps_per_s: 7259.8
  update_only_per_s: 3.12
