episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2213.3
stopped_by: episodes
session:
  seconds: 2213.3
  env_steps_per_s: 184.3
  updates_per_s: 2.77
  env_seconds: 56.1
  update_seconds: 1969.3
  env_only_steps_per_s: 7275.5
  update_only_per_s: 3.11
