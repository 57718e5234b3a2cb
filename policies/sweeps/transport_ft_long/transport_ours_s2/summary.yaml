episodes: 5440
env_steps: 816000
gradient_updates: 12496
wall_time_s: 3740.1
stopped_by: episodes
session:
  seconds: 1617.0
  env_steps_per_s: 213.7
  updates_per_s: 3.34
  env_seconds: 36.7
  update_seconds: 1457.2
  env_only_steps_per_s: 9429.2
  update_only_per_s: 3.71
