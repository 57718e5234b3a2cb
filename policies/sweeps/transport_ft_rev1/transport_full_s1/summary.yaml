episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2111.5
stopped_by: episodes
session:
  seconds: 2111.5
  env_steps_per_s: 193.2
  updates_per_s: 2.9
  env_seconds: 53.9
  update_seconds: 1874.0
  env_only_steps_per_s: 7570.6
  update_only_per_s: 3.27
