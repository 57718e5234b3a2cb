episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1895.6
stopped_by: episodes
session:
  seconds: 1895.6
  env_steps_per_s: 215.2
  updates_per_s: 3.23
  env_seconds: 46.7
  update_seconds: 1681.3
  env_only_steps_per_s: 8731.3
  update_only_per_s: 3.64
