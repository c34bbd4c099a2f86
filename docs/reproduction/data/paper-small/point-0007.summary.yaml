coordination:
  Z:
    mean: 5.513196013289038
    stderr: 0.02258282224953414
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.862752573389243
    stderr: 0.01998682792694237
    samples: 301
  Z_s0_s0:
    mean: 3.076902129513644
    stderr: 0.015690727495893803
    samples: 301
  Z_s0_s1:
    mean: 1.7858504438756053
    stderr: 0.02287424250261035
    samples: 301
  Z_s1:
    mean: 7.289780334209354
    stderr: 0.04056451200135228
    samples: 301
  Z_s1_s0:
    mean: 4.877770615361727
    stderr: 0.062477408626532886
    samples: 301
  Z_s1_s1:
    mean: 2.412009718847622
    stderr: 0.025533165930112626
    samples: 301
  Z_sliding:
    mean: 5.513169435215949
    stderr: 0.022584848227408246
    samples: 301
  Z_sticking:
    mean: 2.6578073089700997e-05
    stderr: 1.876218700735092e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.222338870431896
    stderr: 0.00941562230136523
    samples: 301
  Z_without_rattlers:
    mean: 5.62653074858922
    stderr: 0.04435225585754939
    samples: 301
  contacts:
    mean: 1378.299003322259
    stderr: 5.645705562383537
    samples: 301
  rattler_fraction:
    mean: 0.11376744186046509
    stderr: 0.007516020995252144
    samples: 301
coordination_frictional:
  Z:
    mean: 5.513196013289038
    stderr: 0.02258282224953414
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.862752573389243
    stderr: 0.01998682792694237
    samples: 301
  Z_s0_s0:
    mean: 3.076902129513644
    stderr: 0.015690727495893803
    samples: 301
  Z_s0_s1:
    mean: 1.7858504438756053
    stderr: 0.02287424250261035
    samples: 301
  Z_s1:
    mean: 7.289780334209354
    stderr: 0.04056451200135228
    samples: 301
  Z_s1_s0:
    mean: 4.877770615361727
    stderr: 0.062477408626532886
    samples: 301
  Z_s1_s1:
    mean: 2.412009718847622
    stderr: 0.025533165930112626
    samples: 301
  Z_sliding:
    mean: 5.513169435215949
    stderr: 0.022584848227408246
    samples: 301
  Z_sticking:
    mean: 2.6578073089700997e-05
    stderr: 1.876218700735092e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.222338870431896
    stderr: 0.00941562230136523
    samples: 301
  Z_without_rattlers:
    mean: 5.67725814653556
    stderr: 0.021382892144028998
    samples: 301
  contacts:
    mean: 1378.299003322259
    stderr: 5.645705562383537
    samples: 301
  rattler_fraction:
    mean: 0.032584717607973476
    stderr: 0.0007121059325241021
    samples: 301
force_distribution:
  contacts:
    mean: 1375.5081967213114
    stderr: 5.108742263425422
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 31161.15290897291
    stderr: 3112.1498403929913
    samples: 61
  mean_tangential_force:
    mean: 3.116119137124261
    stderr: 0.31125340728227807
    samples: 61
  outside_fraction:
    mean: 0.00019276107752079906
    stderr: 7.653155054899964e-05
    samples: 61
  tangential_outside_fraction:
    mean: 5.928729480628443e-05
    stderr: 3.062554625756479e-05
    samples: 61
  theta_second_moment:
    mean: 1.5829341208299368
    stderr: 0.004763949245082291
    samples: 61
  theta_second_moment_run: 2.292710960987983
  underflow_fraction:
    mean: 0.00013347378271451462
    stderr: 6.22207655775504e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1375.5081967213114
    stderr: 5.108742263425422
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 31161.191371242603
    stderr: 3112.534072822781
    samples: 61
  mean_tangential_force:
    mean: 3.116119137124261
    stderr: 0.31125340728227807
    samples: 61
  outside_fraction:
    mean: 5.928729480628443e-05
    stderr: 3.062554625756479e-05
    samples: 61
  tangential_outside_fraction:
    mean: 5.928729480628443e-05
    stderr: 3.062554625756479e-05
    samples: 61
  theta_second_moment:
    mean: 1.582972366926287
    stderr: 0.0047677718291026915
    samples: 61
  theta_second_moment_run: 2.2928047556713946
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1556.327868852459
    stderr: 2.322207132027115
    samples: 61
  fraction_frictionless:
    mean: 0.1162970378223214
    stderr: 0.002473156614841416
    samples: 61
  fraction_sliding:
    mean: 0.8837029621776787
    stderr: 0.0024731566148414154
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 27842.49720171996
    stderr: 2835.115111424961
    samples: 61
  mean_tangential_force:
    mean: 2.784341936736787
    stderr: 0.28354556611901527
    samples: 61
  outside_fraction:
    mean: 0.06704004197204558
    stderr: 0.0018578599846090266
    samples: 61
  tangential_outside_fraction:
    mean: 0.0001580737614400978
    stderr: 5.0626442428180795e-05
    samples: 61
  theta_second_moment:
    mean: 1.7922872346951508
    stderr: 0.007085880399426506
    samples: 61
  theta_second_moment_run: 2.594409140188694
  underflow_fraction:
    mean: 0.06689263408088718
    stderr: 0.0018571995363855657
    samples: 61
mobilization:
  contacts:
    mean: 1375.5081967213114
    stderr: 5.108742263425422
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sliding_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sticking_fraction:
    mean: 0
    stderr: 0
    samples: 61
physics:
  box: 8.43551 x 8.43551 x 8.43551 (Lees-Edwards offset 1.33469e-05)
  contact_stiffness: 3e+08
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3e+08 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000113204 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 2387 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00988355 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.64"
rheology:
  N1:
    mean: 392.7359006706292
    stderr: 194.45802606356105
    samples: 301
  N2:
    mean: -785.5811117937967
    stderr: 191.41377701004447
    samples: 301
  eta_s:
    mean: 4847.878757887141
    stderr: 527.9075055823153
    samples: 301
  eta_s_contact:
    mean: 4836.502751135878
    stderr: 527.9254583113977
    samples: 301
  eta_s_kinetic:
    mean: -0.049413106265353474
    stderr: 0.004191914840932584
    samples: 301
  eta_s_lubrication:
    mean: 8.825419857528933
    stderr: 0.48943038169656056
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.6000000000000083
    stderr: 4.999702984597266e-15
    samples: 301
  max_overlap:
    mean: 0.0005530233457845048
    stderr: 6.571318601734591e-05
    samples: 301
  mean_overlap:
    mean: 0.00011158989991632735
    stderr: 1.3046583291649464e-05
    samples: 301
  particle_pressure:
    mean: 30333.886711205854
    stderr: 3655.263142570183
    samples: 301
  shear_stress:
    mean: 4847.878757887141
    stderr: 527.9075055823153
    samples: 301
  stress_contact:
    xx:
      mean: -30332.94796234628
      stderr: 3672.346719919601
      samples: 301
    xy:
      mean: 4836.502751135878
      stderr: 527.9254583113977
      samples: 301
    xz:
      mean: 45.163525137998676
      stderr: 124.25680301701819
      samples: 301
    yy:
      mean: -30725.363538669782
      stderr: 3664.2651960869953
      samples: 301
    yz:
      mean: -140.67349115443798
      stderr: 68.02257463314406
      samples: 301
    zz:
      mean: -29940.98646301713
      stderr: 3636.711952419341
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.4161752455201938
      stderr: 0.029712102127801697
      samples: 301
    xy:
      mean: -0.049413106265353474
      stderr: 0.004191914840932584
      samples: 301
    xz:
      mean: -0.0005279488600090352
      stderr: 0.002988266688387338
      samples: 301
    yy:
      mean: -0.39963703035689535
      stderr: 0.02760041358423381
      samples: 301
    yz:
      mean: -0.002255325524130609
      stderr: 0.002391097084199537
      samples: 301
    zz:
      mean: -0.39434117395829954
      stderr: 0.042163367603544194
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5590104315841806
      stderr: 0.8430003499026708
      samples: 301
    xy:
      mean: 8.825419857528933
      stderr: 0.48943038169656056
      samples: 301
    xz:
      mean: -0.011762490540330003
      stderr: 0.4153493868439061
      samples: 301
    yy:
      mean: -0.8958729938670486
      stderr: 0.7518322593774189
      samples: 301
    yz:
      mean: 0.047989896724172025
      stderr: 0.46175607134844415
      samples: 301
    zz:
      mean: 0.30286729088186265
      stderr: 0.9495102835147844
      samples: 301
  stress_solvent:
    xx:
      mean: 0
      stderr: 0
      samples: 301
    xy:
      mean: 1
      stderr: 0
      samples: 301
    xz:
      mean: 0
      stderr: 0
      samples: 301
    yy:
      mean: 0
      stderr: 0
      samples: 301
    yz:
      mean: 0
      stderr: 0
      samples: 301
    zz:
      mean: 0
      stderr: 0
      samples: 301
  stress_stresslet:
    xx:
      mean: 0
      stderr: 0
      samples: 301
    xy:
      mean: 1.6000000000000083
      stderr: 4.999702984597266e-15
      samples: 301
    xz:
      mean: 0
      stderr: 0
      samples: 301
    yy:
      mean: 0
      stderr: 0
      samples: 301
    yz:
      mean: 0
      stderr: 0
      samples: 301
    zz:
      mean: 0
      stderr: 0
      samples: 301
  stress_total:
    xx:
      mean: -30333.923148023405
      stderr: 3672.2911651373734
      samples: 301
    xy:
      mean: 4847.878757887141
      stderr: 527.9075055823153
      samples: 301
    xz:
      mean: 45.15123469859847
      stderr: 124.20522575197053
      samples: 301
    yy:
      mean: -30726.65904869399
      stderr: 3664.021028267857
      samples: 301
    yz:
      mean: -140.6277565832379
      stderr: 67.91645195066516
      samples: 301
    zz:
      mean: -29941.077936900205
      stderr: 3636.1302862097696
      samples: 301
run:
  dt: 1.8561093322772359e-06
  events: 301
  final_strain: 7.000001582216457
  output: results/point-0007.h5
  particle_steps_per_second: 1994542.2094226563
  particles: 500
  seed: 1
  status: complete
  steps: 3655322
  wall_seconds: 916.331071544

