episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1586.6
stopped_by: episodes
session:
  seconds: 1586.6
  env_steps_per_s: 257.2
  updates_per_s: 3.86
  env_seconds: 38.3
  update_seconds: 1431.6
  env_only_steps_per_s: 10664.8
  update_only_per_s: 4.27
