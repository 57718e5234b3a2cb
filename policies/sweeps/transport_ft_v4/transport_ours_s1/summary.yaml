episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1719.8
stopped_by: episodes
session:
  seconds: 1719.8
  env_steps_per_s: 237.2
  updates_per_s: 3.56
  env_seconds: 43.8
  update_seconds: 1546.5
  env_only_steps_per_s: 9312.2
  update_only_per_s: 3.96
