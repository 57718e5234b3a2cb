episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1874.2
stopped_by: episodes
session:
  seconds: 1874.2
  env_steps_per_s: 217.7
  updates_per_s: 3.27
  env_seconds: 49.7
  update_seconds: 1677.8
  env_only_steps_per_s: 8211.2
  update_only_per_s: 3.65
