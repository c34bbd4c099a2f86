coordination:
  Z:
    mean: 3.2314019933554805
    stderr: 0.013207191242337376
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.778497903164315
    stderr: 0.015786536416971957
    samples: 301
  Z_s0_s0:
    mean: 1.7307154657516841
    stderr: 0.015288493887413837
    samples: 301
  Z_s0_s1:
    mean: 1.0477824374126314
    stderr: 0.0037887750469024497
    samples: 301
  Z_s1:
    mean: 4.468438538205984
    stderr: 0.01656689031550786
    samples: 301
  Z_s1_s0:
    mean: 2.8618535230822655
    stderr: 0.010348445277360415
    samples: 301
  Z_s1_s1:
    mean: 1.6065850151237164
    stderr: 0.012281523051173443
    samples: 301
  Z_sliding:
    mean: 0.9847840531561458
    stderr: 0.011056782678238319
    samples: 301
  Z_sticking:
    mean: 2.2466179401993367
    stderr: 0.020932805874428567
    samples: 301
  Z_within_gap_min:
    mean: 4.530724252491689
    stderr: 0.00807498368618286
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 807.8504983388705
    stderr: 3.301797810584352
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.2314019933554805
    stderr: 0.013207191242337376
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.778497903164315
    stderr: 0.015786536416971957
    samples: 301
  Z_s0_s0:
    mean: 1.7307154657516841
    stderr: 0.015288493887413837
    samples: 301
  Z_s0_s1:
    mean: 1.0477824374126314
    stderr: 0.0037887750469024497
    samples: 301
  Z_s1:
    mean: 4.468438538205984
    stderr: 0.01656689031550786
    samples: 301
  Z_s1_s0:
    mean: 2.8618535230822655
    stderr: 0.010348445277360415
    samples: 301
  Z_s1_s1:
    mean: 1.6065850151237164
    stderr: 0.012281523051173443
    samples: 301
  Z_sliding:
    mean: 0.9847840531561458
    stderr: 0.011056782678238319
    samples: 301
  Z_sticking:
    mean: 2.2466179401993367
    stderr: 0.020932805874428567
    samples: 301
  Z_within_gap_min:
    mean: 4.530724252491689
    stderr: 0.00807498368618286
    samples: 301
  Z_without_rattlers:
    mean: 3.798645739433153
    stderr: 0.009229846982710939
    samples: 301
  contacts:
    mean: 807.8504983388705
    stderr: 3.301797810584352
    samples: 301
  rattler_fraction:
    mean: 0.1778205980066445
    stderr: 0.0027568522353643835
    samples: 301
force_distribution:
  contacts:
    mean: 804.8196721311475
    stderr: 3.698213140878556
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.30272185119061157
    stderr: 0.005529529357703731
    samples: 61
  fraction_sticking:
    mean: 0.6972781488093884
    stderr: 0.005529529357703731
    samples: 61
  mean_normal_force:
    mean: 3315.857424958109
    stderr: 183.5953222410694
    samples: 61
  mean_tangential_force:
    mean: 856.5222023515477
    stderr: 42.85267164042308
    samples: 61
  outside_fraction:
    mean: 0.0017227916703706659
    stderr: 0.00021713958875841142
    samples: 61
  tangential_outside_fraction:
    mean: 0.00018159345767915282
    stderr: 6.940924759335292e-05
    samples: 61
  theta_second_moment:
    mean: 1.6877634699927133
    stderr: 0.010723329982354198
    samples: 61
  theta_second_moment_run: 1.9681779678852782
  underflow_fraction:
    mean: 0.0012880612873739856
    stderr: 0.00017724490532066778
    samples: 61
force_distribution_contact:
  contacts:
    mean: 804.8196721311475
    stderr: 3.698213140878556
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.30272185119061157
    stderr: 0.005529529357703731
    samples: 61
  fraction_sticking:
    mean: 0.6972781488093884
    stderr: 0.005529529357703731
    samples: 61
  mean_normal_force:
    mean: 3315.8855440003913
    stderr: 183.65907592822458
    samples: 61
  mean_tangential_force:
    mean: 856.5222023515477
    stderr: 42.85267164042308
    samples: 61
  outside_fraction:
    mean: 0.00039491512579011885
    stderr: 0.00012345662452760187
    samples: 61
  tangential_outside_fraction:
    mean: 0.00018159345767915282
    stderr: 6.940924759335292e-05
    samples: 61
  theta_second_moment:
    mean: 1.6876092689129278
    stderr: 0.010704535404319048
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1133.9180327868853
    stderr: 1.7597961695753384
    samples: 61
  fraction_frictionless:
    mean: 0.2902634928457112
    stderr: 0.0029427171949420834
    samples: 61
  fraction_sliding:
    mean: 0.21434987000312267
    stderr: 0.003571134733500296
    samples: 61
  fraction_sticking:
    mean: 0.4953866371511662
    stderr: 0.005272650575562025
    samples: 61
  mean_normal_force:
    mean: 2372.3076267960782
    stderr: 138.19922593937008
    samples: 61
  mean_tangential_force:
    mean: 612.4825588464874
    stderr: 32.45402324944388
    samples: 61
  outside_fraction:
    mean: 0.16397706160609166
    stderr: 0.0020976931960442536
    samples: 61
  tangential_outside_fraction:
    mean: 0.003094103133873952
    stderr: 0.0003468303723710291
    samples: 61
  theta_second_moment:
    mean: 2.383043479825402
    stderr: 0.019704865584944557
    samples: 61
  theta_second_moment_run: 2.7742377852364735
  underflow_fraction:
    mean: 0.1604791784025974
    stderr: 0.0019576003083098406
    samples: 61
mobilization:
  contacts:
    mean: 804.8196721311475
    stderr: 3.698213140878556
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.30272185119061157
    stderr: 0.005529529357703731
    samples: 61
  sliding_fraction:
    mean: 0.30272185119061157
    stderr: 0.005529529357703731
    samples: 61
  sticking_fraction:
    mean: 0.6972781488093884
    stderr: 0.005529529357703731
    samples: 61
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 2.72115e-07)
  contact_stiffness: 328803277.3854005
  contact_stiffness_jammed: 0
  contact_stiffness_response: 0.7554516946237189
  contact_stiffness_rule: "auto: k_n 3.28803e+08 holds the mean overlap at 1e-05 d_s (within 25%), set from 100000 in 9 changes over 10 windows of strain 0.1 until strain 1; the last window measured 1.94649e-05 d_s (1.94649 x the target; k_n was rescaled from it for the rest of the run); overlap ~ k_n^-0.755452 since the first window (hard spheres: k_n^-1)"
  contact_time: 1.77295e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 505 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.00098e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "7.09179e-07"
  timestep_changes: 0 changes
  timestep_limit: 1.77295e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 2 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: 7.255060568295787
    stderr: 16.23192281966593
    samples: 301
  N2:
    mean: -277.52496617472923
    stderr: 18.64659614599491
    samples: 301
  eta_s:
    mean: 755.3300328709286
    stderr: 37.25133747436222
    samples: 301
  eta_s_contact:
    mean: 747.1140155706182
    stderr: 37.284376459026284
    samples: 301
  eta_s_kinetic:
    mean: -0.0022629128484897456
    stderr: 0.00026637343701639435
    samples: 301
  eta_s_lubrication:
    mean: 5.780780213158389
    stderr: 0.09677014740612423
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4374999999999998
    stderr: 3.8459253727671276e-16
    samples: 301
  max_overlap:
    mean: 5.540574347359892e-05
    stderr: 2.5251849496552604e-06
    samples: 301
  mean_overlap:
    mean: 1.0442269925162502e-05
    stderr: 5.520530493544312e-07
    samples: 301
  particle_pressure:
    mean: 1637.4260145898086
    stderr: 91.00493573086189
    samples: 301
  shear_stress:
    mean: 755.3300328709286
    stderr: 37.25133747436222
    samples: 301
  stress_contact:
    xx:
      mean: -1724.3170672861124
      stderr: 98.00120858873763
      samples: 301
    xy:
      mean: 747.1140155706182
      stderr: 37.284376459026284
      samples: 301
    xz:
      mean: 6.630891508040822
      stderr: 14.226755047944454
      samples: 301
    yy:
      mean: -1732.467357360228
      stderr: 94.20261832405897
      samples: 301
    yz:
      mean: 18.13167174401652
      stderr: 10.398562552643835
      samples: 301
    zz:
      mean: -1455.1032477214032
      stderr: 82.17341197913791
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.02388884089061242
      stderr: 0.0006664839027988201
      samples: 301
    xy:
      mean: -0.0022629128484897456
      stderr: 0.00026637343701639435
      samples: 301
    xz:
      mean: 0.0002848109780115448
      stderr: 0.0001743742664279481
      samples: 301
    yy:
      mean: -0.023316575206679777
      stderr: 0.0007588573923351222
      samples: 301
    yz:
      mean: 1.6783367688267503e-05
      stderr: 0.00013333935420999074
      samples: 301
    zz:
      mean: -0.02001744118610148
      stderr: 0.0007943092504896391
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7566734755193001
      stderr: 0.14896369015308417
      samples: 301
    xy:
      mean: 5.780780213158389
      stderr: 0.09677014740612423
      samples: 301
    xz:
      mean: -0.08318365775700799
      stderr: 0.08293596150298067
      samples: 301
    yy:
      mean: 0.1379837646184981
      stderr: 0.14147759597114426
      samples: 301
    yz:
      mean: -0.07138744570577739
      stderr: 0.08738117238618728
      samples: 301
    zz:
      mean: 0.2955411665019117
      stderr: 0.13974461593999565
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
      mean: 1.4374999999999998
      stderr: 3.8459253727671276e-16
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
      mean: -1725.0976296025194
      stderr: 97.97790037137761
      samples: 301
    xy:
      mean: 755.3300328709286
      stderr: 37.25133747436222
      samples: 301
    xz:
      mean: 6.547992661261815
      stderr: 14.231106340621658
      samples: 301
    yy:
      mean: -1732.3526901708165
      stderr: 94.24432672983254
      samples: 301
    yz:
      mean: 18.06030108167842
      stderr: 10.42014250217106
      samples: 301
    zz:
      mean: -1454.8277239960892
      stderr: 82.15970575310247
      samples: 301
run:
  dt: 7.09179387342883e-07
  events: 301
  final_strain: 7.000000031304372
  output: /work/runs/hs-work/presets/point-0005.h5
  particle_steps_per_second: 1219619.2966239098
  particles: 500
  seed: 1
  status: complete
  steps: 9398252
  wall_seconds: 3852.944941924

