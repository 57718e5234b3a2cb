episodes: 2720
env_steps: 408000
gradient_updates: 6120
wall_time_s: 2037.7
stopped_by: episodes
session:
  seconds: 564.9
  env_steps_per_s: 169.9
  updates_per_s: 2.66
  env_seconds: 12.6
  update_seconds: 509.3
  env_only_steps_per_s: 7646.1
  update_only_per_s: 2.95
