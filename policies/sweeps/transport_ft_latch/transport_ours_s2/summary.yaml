episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1757.5
stopped_by: episodes
session:
  seconds: 1757.5
  env_steps_per_s: 232.1
  updates_per_s: 3.48
  env_seconds: 45.1
  update_seconds: 1577.8
  env_only_steps_per_s: 9055.2
  update_only_per_s: 3.88
