episodes: 1280
env_steps: 256000
gradient_updates: 3746
wall_time_s: 2853.4
stopped_by: SIGTERM
session:
  seconds: 373.5
  env_steps_per_s: 68.5
  updates_per_s: 1.07
  env_seconds: 4.8
  update_seconds: 361.0
  env_only_steps_per_s: 5320.8
  update_only_per_s: 1.11
