episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1684.0
stopped_by: episodes
session:
  seconds: 1684.0
  env_steps_per_s: 242.3
  updates_per_s: 3.63
  env_seconds: 43.8
  update_seconds: 1507.2
  env_only_steps_per_s: 9304.8
  update_only_per_s: 4.06
