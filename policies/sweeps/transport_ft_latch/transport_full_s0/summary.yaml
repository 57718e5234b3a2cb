episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1679.0
stopped_by: episodes
session:
  seconds: 1679.0
  env_steps_per_s: 243.0
  updates_per_s: 3.65
  env_seconds: 43.5
  update_seconds: 1506.2
  env_only_steps_per_s: 9377.6
  update_only_per_s: 4.06
