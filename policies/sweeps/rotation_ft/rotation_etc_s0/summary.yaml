episodes: 1248
env_steps: 249600
gradient_updates: 3646
wall_time_s: 2832.2
stopped_by: SIGTERM
session:
  seconds: 374.7
  env_steps_per_s: 68.3
  updates_per_s: 1.07
  env_seconds: 4.7
  update_seconds: 362.6
  env_only_steps_per_s: 5435.6
  update_only_per_s: 1.1
