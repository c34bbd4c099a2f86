coordination:
  Z:
    mean: 5.37047176079734
    stderr: 0.018913750211194038
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.744222355354644
    stderr: 0.01699909401810791
    samples: 301
  Z_s0_s0:
    mean: 3.023146887424432
    stderr: 0.013161711789003779
    samples: 301
  Z_s0_s1:
    mean: 1.7210754679302143
    stderr: 0.01775483242297705
    samples: 301
  Z_s1:
    mean: 7.0809738682005205
    stderr: 0.03337289702302822
    samples: 301
  Z_s1_s0:
    mean: 4.700847919869094
    stderr: 0.048494542289624104
    samples: 301
  Z_s1_s1:
    mean: 2.3801259483314308
    stderr: 0.03520880252536446
    samples: 301
  Z_sliding:
    mean: 5.37041860465116
    stderr: 0.01891397722062403
    samples: 301
  Z_sticking:
    mean: 5.3156146179401995e-05
    stderr: 2.6444848826753836e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.09186710963455
    stderr: 0.010193380843176099
    samples: 301
  Z_without_rattlers:
    mean: 5.348951238709644
    stderr: 0.10835222201499026
    samples: 301
  contacts:
    mean: 1342.6179401993356
    stderr: 4.728437552798514
    samples: 301
  rattler_fraction:
    mean: 0.17463122923588048
    stderr: 0.017803712961107332
    samples: 301
coordination_frictional:
  Z:
    mean: 5.37047176079734
    stderr: 0.018913750211194038
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.744222355354644
    stderr: 0.01699909401810791
    samples: 301
  Z_s0_s0:
    mean: 3.023146887424432
    stderr: 0.013161711789003779
    samples: 301
  Z_s0_s1:
    mean: 1.7210754679302143
    stderr: 0.01775483242297705
    samples: 301
  Z_s1:
    mean: 7.0809738682005205
    stderr: 0.03337289702302822
    samples: 301
  Z_s1_s0:
    mean: 4.700847919869094
    stderr: 0.048494542289624104
    samples: 301
  Z_s1_s1:
    mean: 2.3801259483314308
    stderr: 0.03520880252536446
    samples: 301
  Z_sliding:
    mean: 5.37041860465116
    stderr: 0.01891397722062403
    samples: 301
  Z_sticking:
    mean: 5.3156146179401995e-05
    stderr: 2.6444848826753836e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.09186710963455
    stderr: 0.010193380843176099
    samples: 301
  Z_without_rattlers:
    mean: 5.532438848037622
    stderr: 0.016935178114125517
    samples: 301
  contacts:
    mean: 1342.6179401993356
    stderr: 4.728437552798514
    samples: 301
  rattler_fraction:
    mean: 0.034511627906976775
    stderr: 0.0008162115426820065
    samples: 301
force_distribution:
  contacts:
    mean: 1345.8032786885246
    stderr: 6.605706287895302
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999753942878408
    stderr: 1.7253327694344515e-05
    samples: 61
  fraction_sticking:
    mean: 2.4605712159295367e-05
    stderr: 1.725332769434475e-05
    samples: 61
  mean_normal_force:
    mean: 7744.27678609261
    stderr: 624.0203553837782
    samples: 61
  mean_tangential_force:
    mean: 0.7743973879344427
    stderr: 0.06240286809293214
    samples: 61
  outside_fraction:
    mean: 0.0002695188576118944
    stderr: 5.810560019485904e-05
    samples: 61
  tangential_outside_fraction:
    mean: 9.883504144461206e-05
    stderr: 5.4434072350847665e-05
    samples: 61
  theta_second_moment:
    mean: 1.5926994551822113
    stderr: 0.0077683068226343565
    samples: 61
  theta_second_moment_run: 2.0529462232163613
  underflow_fraction:
    mean: 0.00015783629060070638
    stderr: 4.2658533554554485e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1345.8032786885246
    stderr: 6.605706287895302
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999753942878408
    stderr: 1.7253327694344515e-05
    samples: 61
  fraction_sticking:
    mean: 2.4605712159295367e-05
    stderr: 1.725332769434475e-05
    samples: 61
  mean_normal_force:
    mean: 7744.0977184139765
    stderr: 624.0194083304066
    samples: 61
  mean_tangential_force:
    mean: 0.7743973879344427
    stderr: 0.06240286809293214
    samples: 61
  outside_fraction:
    mean: 9.883504144461206e-05
    stderr: 5.4434072350847665e-05
    samples: 61
  tangential_outside_fraction:
    mean: 9.883504144461206e-05
    stderr: 5.4434072350847665e-05
    samples: 61
  theta_second_moment:
    mean: 1.592727616463038
    stderr: 0.007763353307374968
    samples: 61
  theta_second_moment_run: 2.0530492204429547
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1525.7540983606557
    stderr: 3.544764491383401
    samples: 61
  fraction_frictionless:
    mean: 0.11811606827426381
    stderr: 0.0025785828284694058
    samples: 61
  fraction_sliding:
    mean: 0.8818623755043045
    stderr: 0.002580752401237089
    samples: 61
  fraction_sticking:
    mean: 2.1556221431629023e-05
    stderr: 1.5115025783586055e-05
    samples: 61
  mean_normal_force:
    mean: 6885.108961136256
    stderr: 572.5428241250423
    samples: 61
  mean_tangential_force:
    mean: 0.6884169903914421
    stderr: 0.05724698592151071
    samples: 61
  outside_fraction:
    mean: 0.07047651112977718
    stderr: 0.0016692987810497022
    samples: 61
  tangential_outside_fraction:
    mean: 0.00034579341016906576
    stderr: 8.590144439327845e-05
    samples: 61
  theta_second_moment:
    mean: 1.8070931243153072
    stderr: 0.011101995144472887
    samples: 61
  theta_second_moment_run: 2.3275001919069833
  underflow_fraction:
    mean: 0.0701307177196081
    stderr: 0.0016454159981455383
    samples: 61
mobilization:
  contacts:
    mean: 1345.8032786885246
    stderr: 6.605706287895302
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999753942878408
    stderr: 1.7253327694344515e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999753942878408
    stderr: 1.7253327694344515e-05
    samples: 61
  sticking_fraction:
    mean: 2.4605712159295367e-05
    stderr: 1.725332769434475e-05
    samples: 61
physics:
  box: 8.4576 x 8.4576 x 8.4576 (Lees-Edwards offset 3.68534e-05)
  contact_stiffness: 49788312.01948984
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.97883e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000135674 d_s (1.35674 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 1355 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00994516 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.635"
rheology:
  N1:
    mean: 116.04665744165108
    stderr: 40.29803992881045
    samples: 301
  N2:
    mean: -316.3504209708491
    stderr: 44.541280461453375
    samples: 301
  eta_s:
    mean: 1280.7186558430142
    stderr: 67.32994870479166
    samples: 301
  eta_s_contact:
    mean: 1268.6031488675083
    stderr: 67.36926101168406
    samples: 301
  eta_s_kinetic:
    mean: -0.01297034552896501
    stderr: 0.0010770436373074264
    samples: 301
  eta_s_lubrication:
    mean: 9.54097732103424
    stderr: 0.24887402976570003
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5874999999999917
    stderr: 4.4869129348949825e-15
    samples: 301
  max_overlap:
    mean: 0.000767464615813625
    stderr: 4.3256007205060286e-05
    samples: 301
  mean_overlap:
    mean: 0.00015491028754938582
    stderr: 8.9010265309962e-06
    samples: 301
  particle_pressure:
    mean: 6732.882273035413
    stderr: 407.32805690177616
    samples: 301
  shear_stress:
    mean: 1280.7186558430142
    stderr: 67.32994870479166
    samples: 301
  stress_contact:
    xx:
      mean: -6760.99362721907
      stderr: 404.8336150739365
      samples: 301
    xy:
      mean: 1268.6031488675083
      stderr: 67.36926101168406
      samples: 301
    xz:
      mean: -42.210781864671134
      stderr: 21.91467629793846
      samples: 301
    yy:
      mean: -6876.687978097379
      stderr: 418.98832976340475
      samples: 301
    yz:
      mean: 13.952238941351085
      stderr: 20.690319663711303
      samples: 301
    zz:
      mean: -6560.36862527868
      stderr: 399.7490854158146
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.12986854186637822
      stderr: 0.006392108466068349
      samples: 301
    xy:
      mean: -0.01297034552896501
      stderr: 0.0010770436373074264
      samples: 301
    xz:
      mean: -0.001289442710808298
      stderr: 0.0006019150696310753
      samples: 301
    yy:
      mean: -0.12673415377699593
      stderr: 0.006279332684998845
      samples: 301
    yz:
      mean: -0.0019441373117886007
      stderr: 0.0006943577291947426
      samples: 301
    zz:
      mean: -0.12152190951456361
      stderr: 0.0063204952708699235
      samples: 301
  stress_lubrication:
    xx:
      mean: 0.15552069634275772
      stderr: 0.3681003081030407
      samples: 301
    xy:
      mean: 9.54097732103424
      stderr: 0.24887402976570003
      samples: 301
    xz:
      mean: -0.24864112130163107
      stderr: 0.22625933221788475
      samples: 301
    yy:
      mean: -0.19992025509132516
      stderr: 0.38787903078445274
      samples: 301
    yz:
      mean: 0.21738992790828066
      stderr: 0.2355109389553165
      samples: 301
    zz:
      mean: -0.17406434720224176
      stderr: 0.3734502435887154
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
      mean: 1.5874999999999917
      stderr: 4.4869129348949825e-15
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
      mean: -6760.967975064599
      stderr: 404.7578105546261
      samples: 301
    xy:
      mean: 1280.7186558430142
      stderr: 67.32994870479166
      samples: 301
    xz:
      mean: -42.46071242868355
      stderr: 21.950176989601797
      samples: 301
    yy:
      mean: -6877.0146325062515
      stderr: 418.97150250926245
      samples: 301
    yz:
      mean: 14.167684731947585
      stderr: 20.716752827342653
      samples: 301
    zz:
      mean: -6560.664211535402
      stderr: 399.8972414794004
      samples: 301
run:
  dt: 4.5561758777913365e-06
  events: 301
  final_strain: 7.000004357402445
  output: results/point-0006.h5
  particle_steps_per_second: 1456799.3109880846
  particles: 500
  seed: 1
  status: complete
  steps: 1507001
  wall_seconds: 517.230132055

