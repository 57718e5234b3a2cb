episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1738.6
stopped_by: episodes
session:
  seconds: 1426.6
  env_steps_per_s: 225.4
  updates_per_s: 3.52
  env_seconds: 32.8
  update_seconds: 1277.1
  env_only_steps_per_s: 9798.8
  update_only_per_s: 3.93
