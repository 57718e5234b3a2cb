episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1903.8
stopped_by: episodes
session:
  seconds: 1903.8
  env_steps_per_s: 214.3
  updates_per_s: 3.21
  env_seconds: 48.4
  update_seconds: 1691.0
  env_only_steps_per_s: 8434.6
  update_only_per_s: 3.62
