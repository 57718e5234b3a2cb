episodes: 1280
env_steps: 256000
gradient_updates: 3746
wall_time_s: 3062.2
stopped_by: episodes
session:
  seconds: 3062.2
  env_steps_per_s: 83.6
  updates_per_s: 1.22
  env_seconds: 47.4
  update_seconds: 2974.5
  env_only_steps_per_s: 5395.3
  update_only_per_s: 1.26
