# The transport fine-tune of config/sweeps/transport_ft.yaml from the transport_dagger_v4
# students, anchored to their teacher: the gains of the joint search (teacher_set, the same
# fields as that sweep's --teacher-set; docs/method.md, "A joint search over the gains").
# Everything else as transport_ft.yaml, so the two are an A/B of the teacher through both
# stages. init_actor reads the exported DAgger students (./etcc sweep
# config/sweeps/transport_dagger_v4.yaml --export policies/sweeps/transport_dagger_v4); a grid
# is added here once its students are exported (the test of the sweep files asks that every
# init_actor is a committed policy). All nine runs finished on 2026-12-24 (seed 0 of every scheme
# in the fifth session, seeds 1-2 in the sixth: 27.6-31.3 min a run, two at once) and are in
# policies/sweeps/transport_ft_v4. Run dirs do not outlive a session; to run it again:
#
#   ./etcc sweep config/sweeps/transport_ft_v4.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_ft_v4.yaml --export policies/sweeps/transport_ft_v4
sweep_dir: runs/sweeps/transport_ft_v4
grids:
  - trainer: train
    tasks: [transport]
    schemes: [ours, full, nocom]
    seeds: [0, 1, 2]
    preset: fast_guided_ego
    set: &set
      init_actor: policies/sweeps/transport_dagger_v4/transport_{scheme}_s{seed}/policy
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
      teacher_set: follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125
