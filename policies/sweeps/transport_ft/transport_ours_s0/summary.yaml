episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1907.8
stopped_by: episodes
session:
  seconds: 1907.8
  env_steps_per_s: 213.9
  updates_per_s: 3.21
  env_seconds: 48.7
  update_seconds: 1696.7
  env_only_steps_per_s: 8385.1
  update_only_per_s: 3.61
