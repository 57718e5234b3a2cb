# transport_ft_v4 with a looser anchor on randomised payloads: can the fine-tune get faster than
# its teacher under load? benchmarks/transport_horizon.md shows the shipped students' 15 s misses
# are mostly late arrivals, and in the heavy and grippy rows the teacher itself is at 89-91 %, so
# a student held to it by bc_weight 2.5 cannot reach the 90 % issue 10 asks there. Here the
# behaviour-cloning weight is 1.0 (the reward's -|e| per step, which pays for arriving sooner,
# weighs more against the teacher's labels) and every training world draws its payload from the
# task's randomisation (mass and moment x0.7..1.3, floor friction x0.6..1.3, contact friction
# x0.7..1.3). Everything else as transport_ft_v4.yaml, Ours only, an A/B against it on the
# validation seeds (benchmarks/transport_randomize.py). Seeds 0-1 ran 2026-12-24 (sixth session;
# benchmarks/transport_finetune_v4_free.md: +0.3-1.6 points, inside the noise); seed 2 not run:
#
#   ./etcc sweep config/sweeps/transport_ft_v4_free.yaml --max-concurrent 2
#   ./etcc sweep config/sweeps/transport_ft_v4_free.yaml --export policies/sweeps/transport_ft_v4_free
sweep_dir: runs/sweeps/transport_ft_v4_free
grids:
  - trainer: train
    tasks: [transport]
    schemes: [ours]
    seeds: [0, 1, 2]
    preset: fast_guided_ego
    set:
      randomization: true
      init_actor: policies/sweeps/transport_dagger_v4/transport_{scheme}_s{seed}/policy
      obs_layout: ego_trig
      hidden: 256
      guide: teacher
      bc_target: teacher
      bc_alpha_weight: 0.5
      bc_weight: 1.0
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
      max_minutes: 45
      teacher_set: follow_partner_edge=true k_heading=4.1361 turn_deg=106.6325 hold_deg=89.2318 cone_deg=19.8861 steer_gain=2.0492 steer_max=0.3275 turn_release_dist=0.134 lateral=0.083 turn_apex=0.816 turn_base=0.1115 margin=0.0342 standoff=0.0919 brake_acc=0.6413 stop_dist=0.0063 v_min_push=0.0998 edge_hyst_deg=42.1691 steer_vel_gain=-0.6606 stuck_speed=0.0986 partner_force=1.771 talk_stuck_range=0.0125
