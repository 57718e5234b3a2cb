episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2029.3
stopped_by: episodes
session:
  seconds: 2029.3
  env_steps_per_s: 201.1
  updates_per_s: 3.02
  env_seconds: 53.3
  update_seconds: 1817.2
  env_only_steps_per_s: 7656.2
  update_only_per_s: 3.37
