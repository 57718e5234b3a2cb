episodes: 1280
env_steps: 256000
gradient_updates: 3746
wall_time_s: 3044.5
stopped_by: episodes
session:
  seconds: 3044.5
  env_steps_per_s: 84.1
  updates_per_s: 1.23
  env_seconds: 46.1
  update_seconds: 2959.4
  env_only_steps_per_s: 5555.5
  update_only_per_s: 1.27
