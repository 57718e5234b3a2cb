episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1799.5
stopped_by: episodes
session:
  seconds: 1.5
  env_steps_per_s: 0.0
  updates_per_s: 0.0
  env_seconds: 0.0
  update_seconds: 0.0
  env_only_steps_per_s: 0.0
  update_only_per_s: 0.0
