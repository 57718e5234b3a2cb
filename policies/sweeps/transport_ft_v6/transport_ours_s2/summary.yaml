episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1650.1
stopped_by: episodes
session:
  seconds: 1650.1
  env_steps_per_s: 247.3
  updates_per_s: 3.71
  env_seconds: 41.0
  update_seconds: 1484.3
  env_only_steps_per_s: 9955.9
  update_only_per_s: 4.12
