episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1752.2
stopped_by: episodes
session:
  seconds: 1752.2
  env_steps_per_s: 232.9
  updates_per_s: 3.49
  env_seconds: 46.4
  update_seconds: 1566.0
  env_only_steps_per_s: 8792.4
  update_only_per_s: 3.91
