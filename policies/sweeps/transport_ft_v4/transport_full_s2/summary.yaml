episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1843.5
stopped_by: episodes
session:
  seconds: 1843.5
  env_steps_per_s: 221.3
  updates_per_s: 3.32
  env_seconds: 49.0
  update_seconds: 1650.7
  env_only_steps_per_s: 8318.6
  update_only_per_s: 3.71
