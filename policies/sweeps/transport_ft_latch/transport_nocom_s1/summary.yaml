episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1663.7
stopped_by: episodes
session:
  seconds: 1663.7
  env_steps_per_s: 245.2
  updates_per_s: 3.68
  env_seconds: 42.6
  update_seconds: 1494.6
  env_only_steps_per_s: 9577.4
  update_only_per_s: 4.09
