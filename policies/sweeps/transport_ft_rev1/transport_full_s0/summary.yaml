episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2094.0
stopped_by: episodes
session:
  seconds: 2094.0
  env_steps_per_s: 194.8
  updates_per_s: 2.92
  env_seconds: 53.4
  update_seconds: 1861.2
  env_only_steps_per_s: 7638.9
  update_only_per_s: 3.29
