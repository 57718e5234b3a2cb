episodes: 5440
env_steps: 816000
gradient_updates: 12496
wall_time_s: 4574.4
stopped_by: episodes
session:
  seconds: 2671.7
  env_steps_per_s: 152.7
  updates_per_s: 2.39
  env_seconds: 60.9
  update_seconds: 2411.4
  env_only_steps_per_s: 6704.9
  update_only_per_s: 2.64
