episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 1675.3
stopped_by: episodes
session:
  seconds: 1675.3
  env_steps_per_s: 243.5
  updates_per_s: 3.65
  env_seconds: 43.3
  update_seconds: 1503.3
  env_only_steps_per_s: 9415.2
  update_only_per_s: 4.07
