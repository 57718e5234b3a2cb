episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1679.7
stopped_by: episodes
session:
  seconds: 1679.7
  env_steps_per_s: 242.9
  updates_per_s: 3.64
  env_seconds: 43.0
  update_seconds: 1510.6
  env_only_steps_per_s: 9480.3
  update_only_per_s: 4.05
