# The transport fine-tune of config/sweeps/transport_ft.yaml from the transport_dagger_rev1
# students, anchored to their teacher: the teacher with the partner-edge fix and drift
# steering (teacher_set, the same fields as that sweep's --teacher-set; docs/method.md, "The
# partner's edge"). Everything else as transport_ft.yaml, so the two are an A/B of the teacher
# through both stages. Ours and Full, seeds 0-1: their DAgger students are the ones exported;
# add seed 2 and nocom here once their students are in policies/sweeps/transport_dagger_rev1.
#
#   ./etcc sweep config/sweeps/transport_ft_rev1.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_ft_rev1.yaml --export policies/sweeps/transport_ft_rev1
sweep_dir: runs/sweeps/transport_ft_rev1
grids:
  - trainer: train
    tasks: [transport]
    schemes: [ours, full]
    seeds: [0]
    preset: fast_guided_ego
    set: &set
      init_actor: policies/sweeps/transport_dagger_rev1/transport_{scheme}_s{seed}/policy
      obs_layout: ego_trig
      hidden: 256
      guide: teacher
      bc_target: teacher
      bc_alpha_weight: 0.5
      bc_weight: 2.5
      guide_episodes: 10000000
      guide_all_episodes: 64
      bc_pretrain_steps: 0
      n_envs: 32
      batch_size: 2048
      update_every: 4
      updates_per_round: 2
      learning_starts: 16384
      lr_actor: 1.0e-4
      critic_warmup: 2000
      episodes: 2720
      max_minutes: 40
      teacher_set: follow_partner_edge=true stuck_speed=0.1 steer_vel_gain=-0.5
  - trainer: train
    tasks: [transport]
    schemes: [ours, full]
    seeds: [1]
    preset: fast_guided_ego
    set: *set
