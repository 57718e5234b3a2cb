episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1901.4
stopped_by: episodes
session:
  seconds: 1588.8
  env_steps_per_s: 202.4
  updates_per_s: 3.16
  env_seconds: 37.7
  update_seconds: 1424.0
  env_only_steps_per_s: 8528.3
  update_only_per_s: 3.53
