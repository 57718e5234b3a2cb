episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1892.8
stopped_by: episodes
session:
  seconds: 1892.8
  env_steps_per_s: 215.6
  updates_per_s: 3.23
  env_seconds: 46.9
  update_seconds: 1681.2
  env_only_steps_per_s: 8705.2
  update_only_per_s: 3.64
