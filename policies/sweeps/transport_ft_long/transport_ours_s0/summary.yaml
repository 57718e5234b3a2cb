episodes: 5440
env_steps: 816000
gradient_updates: 12496
wall_time_s: 4558.4
stopped_by: episodes
session:
  seconds: 2651.6
  env_steps_per_s: 153.9
  updates_per_s: 2.4
  env_seconds: 60.4
  update_seconds: 2391.8
  env_only_steps_per_s: 6753.4
  update_only_per_s: 2.67
