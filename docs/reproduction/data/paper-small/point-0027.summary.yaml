coordination:
  Z:
    mean: 2.596332225913622
    stderr: 0.02943103167771597
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.2379409255124085
    stderr: 0.0241409417917049
    samples: 301
  Z_s0_s0:
    mean: 1.4072762921409516
    stderr: 0.020036510265937862
    samples: 301
  Z_s0_s1:
    mean: 0.8306646333714577
    stderr: 0.015459324282137237
    samples: 301
  Z_s1:
    mean: 3.5752218971587237
    stderr: 0.05198942230448882
    samples: 301
  Z_s1_s0:
    mean: 2.268830267268309
    stderr: 0.04222472154673315
    samples: 301
  Z_s1_s1:
    mean: 1.3063916298904164
    stderr: 0.03631518529524327
    samples: 301
  Z_sliding:
    mean: 1.0693421926910314
    stderr: 0.00935736948833507
    samples: 301
  Z_sticking:
    mean: 1.526990033222593
    stderr: 0.028286202691209156
    samples: 301
  Z_within_gap_min:
    mean: 3.4807176079734217
    stderr: 0.02374451612015465
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 649.0830564784053
    stderr: 7.357757919428998
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.596332225913622
    stderr: 0.02943103167771597
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.2379409255124085
    stderr: 0.0241409417917049
    samples: 301
  Z_s0_s0:
    mean: 1.4072762921409516
    stderr: 0.020036510265937862
    samples: 301
  Z_s0_s1:
    mean: 0.8306646333714577
    stderr: 0.015459324282137237
    samples: 301
  Z_s1:
    mean: 3.5752218971587237
    stderr: 0.05198942230448882
    samples: 301
  Z_s1_s0:
    mean: 2.268830267268309
    stderr: 0.04222472154673315
    samples: 301
  Z_s1_s1:
    mean: 1.3063916298904164
    stderr: 0.03631518529524327
    samples: 301
  Z_sliding:
    mean: 1.0693421926910314
    stderr: 0.00935736948833507
    samples: 301
  Z_sticking:
    mean: 1.526990033222593
    stderr: 0.028286202691209156
    samples: 301
  Z_within_gap_min:
    mean: 3.4807176079734217
    stderr: 0.02374451612015465
    samples: 301
  Z_without_rattlers:
    mean: 3.131175655095965
    stderr: 0.030531673058917463
    samples: 301
  contacts:
    mean: 649.0830564784053
    stderr: 7.357757919428998
    samples: 301
  rattler_fraction:
    mean: 0.26495016611295685
    stderr: 0.0055367810624015945
    samples: 301
force_distribution:
  contacts:
    mean: 648.7704918032787
    stderr: 4.872487285051927
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.4113924445850079
    stderr: 0.0045203931652741626
    samples: 61
  fraction_sticking:
    mean: 0.5886075554149921
    stderr: 0.004520393165274166
    samples: 61
  mean_normal_force:
    mean: 135.95791190648097
    stderr: 5.083199170765205
    samples: 61
  mean_tangential_force:
    mean: 40.54201077182069
    stderr: 1.2430905189870576
    samples: 61
  outside_fraction:
    mean: 0.0031091639399804653
    stderr: 0.0003932022055097378
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012310865516067563
    stderr: 0.0002662302735815968
    samples: 61
  theta_second_moment:
    mean: 1.9579575023784286
    stderr: 0.02671482453214646
    samples: 61
  theta_second_moment_run: 2.0231426725832438
  underflow_fraction:
    mean: 0.0015348439233265855
    stderr: 0.00023863612754687467
    samples: 61
force_distribution_contact:
  contacts:
    mean: 648.7704918032787
    stderr: 4.872487285051927
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.4113924445850079
    stderr: 0.0045203931652741626
    samples: 61
  fraction_sticking:
    mean: 0.5886075554149921
    stderr: 0.004520393165274166
    samples: 61
  mean_normal_force:
    mean: 135.9403272974827
    stderr: 5.093356238526352
    samples: 61
  mean_tangential_force:
    mean: 40.54201077182069
    stderr: 1.2430905189870576
    samples: 61
  outside_fraction:
    mean: 0.0015999347707522406
    stderr: 0.00041549124494389496
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012310865516067563
    stderr: 0.0002662302735815968
    samples: 61
  theta_second_moment:
    mean: 1.956895146289397
    stderr: 0.026437839613101352
    samples: 61
  theta_second_moment_run: 2.022893834991903
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 870.327868852459
    stderr: 4.229728927925121
    samples: 61
  fraction_frictionless:
    mean: 0.2547714086555971
    stderr: 0.00316062995984423
    samples: 61
  fraction_sliding:
    mean: 0.30631462049731484
    stderr: 0.002310451786728832
    samples: 61
  fraction_sticking:
    mean: 0.438913970847088
    stderr: 0.004866251184817096
    samples: 61
  mean_normal_force:
    mean: 101.64790811532494
    stderr: 4.2492805674915415
    samples: 61
  mean_tangential_force:
    mean: 30.329950970299194
    stderr: 1.1740159448472829
    samples: 61
  outside_fraction:
    mean: 0.17126183686322535
    stderr: 0.00293561645635324
    samples: 61
  tangential_outside_fraction:
    mean: 0.006415511583021948
    stderr: 0.0004928479630811184
    samples: 61
  theta_second_moment:
    mean: 2.666163394014918
    stderr: 0.044467252150030674
    samples: 61
  theta_second_moment_run: 2.743155533548442
  underflow_fraction:
    mean: 0.16289951500810623
    stderr: 0.0024939115477061874
    samples: 61
mobilization:
  contacts:
    mean: 648.7704918032787
    stderr: 4.872487285051927
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.411418843043338
    stderr: 0.004512532650409102
    samples: 61
  sliding_fraction:
    mean: 0.4113924445850079
    stderr: 0.0045203931652741626
    samples: 61
  sticking_fraction:
    mean: 0.5886075554149921
    stderr: 0.004520393165274166
    samples: 61
physics:
  box: 9.09875 x 9.09875 x 9.09875 (Lees-Edwards offset 6.65e-05)
  contact_stiffness: 1007369.9427932862
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.00737e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00014468 d_s (1.4468 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 276 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.71863e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.51"
rheology:
  N1:
    mean: -2.0235619573608408
    stderr: 1.1578993154169048
    samples: 301
  N2:
    mean: -14.347429659592656
    stderr: 0.8916454791665919
    samples: 301
  eta_s:
    mean: 39.06048223242358
    stderr: 1.610967730910092
    samples: 301
  eta_s_contact:
    mean: 32.931804037566806
    stderr: 1.607810506804658
    samples: 301
  eta_s_kinetic:
    mean: 0.0010060228810898721
    stderr: 9.52414905973352e-05
    samples: 301
  eta_s_lubrication:
    mean: 3.852672171975692
    stderr: 0.03513869277901082
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.274999999999995
    stderr: 2.8203452733625605e-15
    samples: 301
  max_overlap:
    mean: 0.0008306051063381813
    stderr: 4.415154496142259e-05
    samples: 301
  mean_overlap:
    mean: 0.0001344161927179906
    stderr: 7.134028410782404e-06
    samples: 301
  particle_pressure:
    mean: 46.10226270402634
    stderr: 3.0017480468185824
    samples: 301
  shear_stress:
    mean: 39.06048223242358
    stderr: 1.610967730910092
    samples: 301
  stress_contact:
    xx:
      mean: -51.57606750608878
      stderr: 3.3251686757528307
      samples: 301
    xy:
      mean: 32.931804037566806
      stderr: 1.607810506804658
      samples: 301
    xz:
      mean: -0.12300627179678676
      stderr: 0.5205736330417319
      samples: 301
    yy:
      mean: -50.444349415564446
      stderr: 2.836260142592727
      samples: 301
    yz:
      mean: 0.018400549591760403
      stderr: 0.42539486781792885
      samples: 301
    zz:
      mean: -36.21771537733475
      stderr: 2.9500205694984225
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.005235509806507833
      stderr: 0.0001835970907991821
      samples: 301
    xy:
      mean: 0.0010060228810898721
      stderr: 9.52414905973352e-05
      samples: 301
    xz:
      mean: -0.00015071952761975854
      stderr: 5.8198486087806576e-05
      samples: 301
    yy:
      mean: -0.005133439521051353
      stderr: 0.00011714355223014772
      samples: 301
    yz:
      mean: -9.812289002357095e-08
      stderr: 4.275147547621301e-05
      samples: 301
    zz:
      mean: -0.003467931034407846
      stderr: 0.00013887689999140282
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6524775462358225
      stderr: 0.05300874215302176
      samples: 301
    xy:
      mean: 3.852672171975692
      stderr: 0.03513869277901082
      samples: 301
    xz:
      mean: 0.00575022021291599
      stderr: 0.044044278946485674
      samples: 301
    yy:
      mean: 0.23926425031520754
      stderr: 0.09124388004649388
      samples: 301
    yz:
      mean: 0.0007636684012765519
      stderr: 0.030869024642760937
      samples: 301
    zz:
      mean: 0.3583943631915205
      stderr: 0.06697605330170792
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
      mean: 1.274999999999995
      stderr: 2.8203452733625605e-15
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
      mean: -52.23378056213111
      stderr: 3.3175584928130464
      samples: 301
    xy:
      mean: 39.06048223242358
      stderr: 1.610967730910092
      samples: 301
    xz:
      mean: -0.11740677111149071
      stderr: 0.5344458839244313
      samples: 301
    yy:
      mean: -50.21021860477029
      stderr: 2.861530815841015
      samples: 301
    yz:
      mean: 0.01916411987014686
      stderr: 0.4305395859608947
      samples: 301
    zz:
      mean: -35.86278894517762
      stderr: 2.958288697504138
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0027.h5
  particle_steps_per_second: 2594888.0041854857
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 63.211976677

