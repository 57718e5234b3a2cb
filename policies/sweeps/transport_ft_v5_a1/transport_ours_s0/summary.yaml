episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1675.1
stopped_by: episodes
session:
  seconds: 1675.1
  env_steps_per_s: 243.6
  updates_per_s: 3.65
  env_seconds: 43.6
  update_seconds: 1502.1
  env_only_steps_per_s: 9359.2
  update_only_per_s: 4.07
