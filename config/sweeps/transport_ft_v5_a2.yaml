# transport_ft_v5.yaml with the trigger anchored 4x as hard (bc_alpha_weight 2.0 against 0.5):
# the v5 students talk 0.44-0.46 x Full after the fine-tune, their teacher 0.29-0.39 x; issue 10
# asks <= 0.4 x. An A/B of the anchor's weight only; everything else as transport_ft_v5.yaml.
#
# The transport fine-tune of config/sweeps/transport_ft_v4.yaml for Ours from the
# transport_dagger_v5 students, anchored to their teacher: v4's gains with talk_push_stuck=true
# (a lone push on a stuck payload calls the partner; docs/method.md, "Where the partner's force
# does matter"). Everything else as transport_ft_v4.yaml, so the two are an A/B of the trigger
# through both stages; Full and Nocom are not rerun (their c_i does not depend on any alpha, so
# their teacher is v4's and transport_ft_v4's Full and Nocom stand). init_actor reads the
# exported DAgger students (./etcc sweep config/sweeps/transport_dagger_v5.yaml --export
# policies/sweeps/transport_dagger_v5).
#
#   ./etcc sweep config/sweeps/transport_ft_v5_a2.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_ft_v5_a2.yaml --export policies/sweeps/transport_ft_v5_a2
sweep_dir: runs/sweeps/transport_ft_v5_a2
grids:
  - trainer: train
    tasks: [transport]
    schemes: [ours]
    seeds: [0, 1, 2]
    preset: fast_guided_ego
    set: &set
      init_actor: policies/sweeps/transport_dagger_v5/transport_{scheme}_s{seed}/policy
      obs_layout: ego_trig
      hidden: 256
      guide: teacher
      bc_target: teacher
      bc_alpha_weight: 2.0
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
      teacher_set: follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true
