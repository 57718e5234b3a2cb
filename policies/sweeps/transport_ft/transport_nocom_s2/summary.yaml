episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2191.9
stopped_by: episodes
session:
  seconds: 2191.9
  env_steps_per_s: 186.1
  updates_per_s: 2.79
  env_seconds: 55.6
  update_seconds: 1951.6
  env_only_steps_per_s: 7332.2
  update_only_per_s: 3.14
