episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1698.5
stopped_by: episodes
session:
  seconds: 1698.5
  env_steps_per_s: 240.2
  updates_per_s: 3.6
  env_seconds: 43.0
  update_seconds: 1530.1
  env_only_steps_per_s: 9477.7
  update_only_per_s: 4.0
