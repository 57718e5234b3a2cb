episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1914.2
stopped_by: episodes
session:
  seconds: 1609.1
  env_steps_per_s: 199.9
  updates_per_s: 3.12
  env_seconds: 37.3
  update_seconds: 1443.8
  env_only_steps_per_s: 8628.4
  update_only_per_s: 3.48
