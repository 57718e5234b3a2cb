# transport_ft_v6.yaml (the anchored MADDPG fine-tune, the teacher silent on a stuck push within
# 0.1 m of the goal) from the transport_dagger_latch students: the ego_trig_latch layout, whose
# turn_latch memory the trainer feeds from the executed command and whose teacher labels keep a
# turn's direction (teacher.hold_turn). Everything else as v6, so the pair is an A/B of the
# memory through both stages. Ours seeds 0-2 (run 2026-12-25 by hand with these commands, then
# indexed and exported; s0 is the shipped transport_ours). Full and Nocom seeds 0-2 from their
# latch students (the last grid; run 2026-12-25, tenth session), so that the three schemes
# differ in the scheme alone.
#
#   ./etcc sweep config/sweeps/transport_ft_latch.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_ft_latch.yaml --export policies/sweeps/transport_ft_latch
sweep_dir: runs/sweeps/transport_ft_latch
grids:
  - trainer: train
    tasks: [transport]
    schemes: [ours]
    seeds: [0, 1, 2]
    preset: fast_guided_ego
    set: &set
      init_actor: policies/sweeps/transport_dagger_latch/transport_{scheme}_s{seed}/policy
      obs_layout: ego_trig_latch
      hidden: 256
      guide: teacher
      bc_target: teacher
      bc_alpha_weight: 1.0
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
      teacher_set: follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125 talk_push_stuck=true talk_push_min_dist=0.1
  - trainer: train
    tasks: [transport]
    schemes: [full, nocom]
    seeds: [0, 1, 2]
    preset: fast_guided_ego
    set: *set
