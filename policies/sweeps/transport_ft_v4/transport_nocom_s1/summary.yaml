episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1650.9
stopped_by: episodes
session:
  seconds: 1650.9
  env_steps_per_s: 247.1
  updates_per_s: 3.71
  env_seconds: 41.5
  update_seconds: 1486.2
  env_only_steps_per_s: 9830.4
  update_only_per_s: 4.12
