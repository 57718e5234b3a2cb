episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1743.4
stopped_by: episodes
session:
  seconds: 1743.4
  env_steps_per_s: 234.0
  updates_per_s: 3.51
  env_seconds: 44.1
  update_seconds: 1567.5
  env_only_steps_per_s: 9245.6
  update_only_per_s: 3.9
