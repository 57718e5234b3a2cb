episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2136.7
stopped_by: episodes
session:
  seconds: 2136.7
  env_steps_per_s: 190.9
  updates_per_s: 2.86
  env_seconds: 53.2
  update_seconds: 1901.3
  env_only_steps_per_s: 7665.9
  update_only_per_s: 3.22
