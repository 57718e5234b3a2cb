episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2024.7
stopped_by: episodes
session:
  seconds: 557.4
  env_steps_per_s: 172.2
  updates_per_s: 2.69
  env_seconds: 12.3
  update_seconds: 501.8
  env_only_steps_per_s: 7775.0
  update_only_per_s: 2.99
