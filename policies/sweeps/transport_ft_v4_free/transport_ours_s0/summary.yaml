episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1711.4
stopped_by: episodes
session:
  seconds: 1711.4
  env_steps_per_s: 238.4
  updates_per_s: 3.58
  env_seconds: 43.6
  update_seconds: 1537.2
  env_only_steps_per_s: 9367.4
  update_only_per_s: 3.98
