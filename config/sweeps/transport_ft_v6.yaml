# transport_ft_v5.yaml with the teacher's stuck-push call silent within 0.1 m of the goal
# (talk_push_min_dist=0.1, docs/method.md "Where the partner's force does matter"): near the goal
# the payload slows under the brake and v5's teacher read that as a stuck push, 47 % of its talk.
# The teacher: the same success on the development seeds 1200..1399 (96.0 / 95.0 / 95.5 %
# nominal / mass x1.3 / friction x1.3) at C 229 -> 175; held-out 0..199
# benchmarks/teacher_transport_talk_min_dist.md. The v5 students talk 0.44-0.46 x Full after
# their fine-tune, over issue 10's 0.4 x. The trigger's anchor at 1.0 (v5: 0.5), so that the
# students' alpha, distilled from v5's teacher, follows the new one; 0.5 / 1.0 / 2.0 on v5's
# teacher gave the same C and success on seed 0 (transport_ft_v5_a1/a2.yaml). From the
# transport_dagger_v5 students; Full and Nocom are not rerun (their c_i does not depend on alpha).
#
#   ./etcc sweep config/sweeps/transport_ft_v6.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_ft_v6.yaml --export policies/sweeps/transport_ft_v6
sweep_dir: runs/sweeps/transport_ft_v6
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
