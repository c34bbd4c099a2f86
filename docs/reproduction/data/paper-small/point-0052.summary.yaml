coordination:
  Z:
    mean: 3.0846112956810625
    stderr: 0.020059999189427028
    samples: 301
  Z_frictionless:
    mean: 0.057262458471760716
    stderr: 0.0024653007223209007
    samples: 301
  Z_s0:
    mean: 2.6805729535428364
    stderr: 0.01866675877628385
    samples: 301
  Z_s0_s0:
    mean: 1.6682461013379803
    stderr: 0.01495601751222568
    samples: 301
  Z_s0_s1:
    mean: 1.0123268522048545
    stderr: 0.008288726437843412
    samples: 301
  Z_s1:
    mean: 4.188178707789956
    stderr: 0.030582819180070758
    samples: 301
  Z_s1_s0:
    mean: 2.7650121485595283
    stderr: 0.022639357285452893
    samples: 301
  Z_s1_s1:
    mean: 1.4231665592304268
    stderr: 0.029370509755921082
    samples: 301
  Z_sliding:
    mean: 1.0072026578073094
    stderr: 0.013522377185586564
    samples: 301
  Z_sticking:
    mean: 2.0201461794019946
    stderr: 0.02337317115150649
    samples: 301
  Z_within_gap_min:
    mean: 3.9518405315614613
    stderr: 0.01833226127550848
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 771.1528239202657
    stderr: 5.014999797356759
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.0846112956810625
    stderr: 0.020059999189427028
    samples: 301
  Z_frictionless:
    mean: 0.057262458471760716
    stderr: 0.0024653007223209007
    samples: 301
  Z_s0:
    mean: 2.6805729535428364
    stderr: 0.01866675877628385
    samples: 301
  Z_s0_s0:
    mean: 1.6682461013379803
    stderr: 0.01495601751222568
    samples: 301
  Z_s0_s1:
    mean: 1.0123268522048545
    stderr: 0.008288726437843412
    samples: 301
  Z_s1:
    mean: 4.188178707789956
    stderr: 0.030582819180070758
    samples: 301
  Z_s1_s0:
    mean: 2.7650121485595283
    stderr: 0.022639357285452893
    samples: 301
  Z_s1_s1:
    mean: 1.4231665592304268
    stderr: 0.029370509755921082
    samples: 301
  Z_sliding:
    mean: 1.0072026578073094
    stderr: 0.013522377185586564
    samples: 301
  Z_sticking:
    mean: 2.0201461794019946
    stderr: 0.02337317115150649
    samples: 301
  Z_within_gap_min:
    mean: 3.9518405315614613
    stderr: 0.01833226127550848
    samples: 301
  Z_without_rattlers:
    mean: 3.5184631833118507
    stderr: 0.014403401886966921
    samples: 301
  contacts:
    mean: 771.1528239202657
    stderr: 5.014999797356759
    samples: 301
  rattler_fraction:
    mean: 0.17725581395348822
    stderr: 0.0037799268922286827
    samples: 301
force_distribution:
  contacts:
    mean: 772.9344262295082
    stderr: 4.437661228004326
    samples: 61
  fraction_frictionless:
    mean: 0.019375493580979012
    stderr: 0.000881336084132356
    samples: 61
  fraction_sliding:
    mean: 0.3274855049633193
    stderr: 0.004019746783945879
    samples: 61
  fraction_sticking:
    mean: 0.6531390014557016
    stderr: 0.00450312661803537
    samples: 61
  mean_normal_force:
    mean: 379.8815559996337
    stderr: 16.503814654064815
    samples: 61
  mean_tangential_force:
    mean: 105.56153561209376
    stderr: 4.114803730458668
    samples: 61
  outside_fraction:
    mean: 0.0018288384981320007
    stderr: 0.00021127528614324107
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012141655719324254
    stderr: 0.00024606380324933405
    samples: 61
  theta_second_moment:
    mean: 1.8923886939635663
    stderr: 0.010296680048540185
    samples: 61
  theta_second_moment_run: 2.0445855940543787
  underflow_fraction:
    mean: 0.000637152084876659
    stderr: 0.0001154191095126595
    samples: 61
force_distribution_contact:
  contacts:
    mean: 772.9344262295082
    stderr: 4.437661228004326
    samples: 61
  fraction_frictionless:
    mean: 0.019375493580979012
    stderr: 0.000881336084132356
    samples: 61
  fraction_sliding:
    mean: 0.3274855049633193
    stderr: 0.004019746783945879
    samples: 61
  fraction_sticking:
    mean: 0.6531390014557016
    stderr: 0.00450312661803537
    samples: 61
  mean_normal_force:
    mean: 379.9577819708341
    stderr: 16.498051204985952
    samples: 61
  mean_tangential_force:
    mean: 105.56153561209376
    stderr: 4.114803730458668
    samples: 61
  outside_fraction:
    mean: 0.0011487009251955466
    stderr: 0.000180776426508798
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012141655719324254
    stderr: 0.00024606380324933405
    samples: 61
  theta_second_moment:
    mean: 1.8922869098043062
    stderr: 0.010294508097348953
    samples: 61
  theta_second_moment_run: 2.044401743527237
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 987.4754098360655
    stderr: 3.9095876712913626
    samples: 61
  fraction_frictionless:
    mean: 0.23245299382660362
    stderr: 0.0031179085334410305
    samples: 61
  fraction_sliding:
    mean: 0.25615126681316475
    stderr: 0.0029542260422825805
    samples: 61
  fraction_sticking:
    mean: 0.5113957393602317
    stderr: 0.004581076945640668
    samples: 61
  mean_normal_force:
    mean: 298.53521597091964
    stderr: 13.733003004026486
    samples: 61
  mean_tangential_force:
    mean: 82.9076353640697
    stderr: 3.4469568327934383
    samples: 61
  outside_fraction:
    mean: 0.14184139198187995
    stderr: 0.0019483779375495764
    samples: 61
  tangential_outside_fraction:
    mean: 0.0038128049690263096
    stderr: 0.00035135331879207796
    samples: 61
  theta_second_moment:
    mean: 2.4273323192583685
    stderr: 0.01687546633969251
    samples: 61
  theta_second_moment_run: 2.618668753406867
  underflow_fraction:
    mean: 0.13641015003382445
    stderr: 0.0018457127312875858
    samples: 61
mobilization:
  contacts:
    mean: 772.9344262295082
    stderr: 4.437661228004326
    samples: 61
  frictional_fraction:
    mean: 0.9806245064190209
    stderr: 0.0008813360841323557
    samples: 61
  mobilized_fraction:
    mean: 0.3274855049633193
    stderr: 0.004019746783945879
    samples: 61
  sliding_fraction:
    mean: 0.3274855049633193
    stderr: 0.004019746783945879
    samples: 61
  sticking_fraction:
    mean: 0.6531390014557016
    stderr: 0.00450312661803537
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 7.18576e-05)
  contact_stiffness: 3367354.417251216
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.36735e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 9.73457e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 334 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.64998e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.54"
rheology:
  N1:
    mean: -9.934985367887334
    stderr: 2.2084228660272065
    samples: 301
  N2:
    mean: -34.7822900037574
    stderr: 1.6386794292126343
    samples: 301
  eta_s:
    mean: 102.93441452321964
    stderr: 4.097810710100799
    samples: 301
  eta_s_contact:
    mean: 95.93852920344949
    stderr: 4.102582350137726
    samples: 301
  eta_s_kinetic:
    mean: 0.0006696097692298719
    stderr: 0.00012073671638920695
    samples: 301
  eta_s_lubrication:
    mean: 4.645215710000973
    stderr: 0.051827744840106736
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3500000000000059
    stderr: 3.589530347915986e-15
    samples: 301
  max_overlap:
    mean: 0.0006909043942732719
    stderr: 3.350420166919248e-05
    samples: 301
  mean_overlap:
    mean: 0.00011306574057495233
    stderr: 5.051277761367671e-06
    samples: 301
  particle_pressure:
    mean: 162.4506382653902
    stderr: 8.2766489975098
    samples: 301
  shear_stress:
    mean: 102.93441452321964
    stderr: 4.097810710100799
    samples: 301
  stress_contact:
    xx:
      mean: -179.97235734666407
      stderr: 8.886386753604931
      samples: 301
    xy:
      mean: 95.93852920344949
      stderr: 4.102582350137726
      samples: 301
    xz:
      mean: -0.5724772994168142
      stderr: 0.907362231372374
      samples: 301
    yy:
      mean: -170.9494024174793
      stderr: 8.282478281445671
      samples: 301
    yz:
      mean: -1.677629149092876
      stderr: 1.3984994011225045
      samples: 301
    zz:
      mean: -136.42701276105873
      stderr: 7.818605528185793
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.009076289172782994
      stderr: 0.00041097140732822827
      samples: 301
    xy:
      mean: 0.0006696097692298719
      stderr: 0.00012073671638920695
      samples: 301
    xz:
      mean: -0.0001323703136294728
      stderr: 0.00010899287878598145
      samples: 301
    yy:
      mean: -0.009233656864020475
      stderr: 0.00029996525219023876
      samples: 301
    yz:
      mean: 0.00015191432070549914
      stderr: 0.00015368655765221511
      samples: 301
    zz:
      mean: -0.006665569495413539
      stderr: 0.0003258081395585344
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6866248760639694
      stderr: 0.0705047581344132
      samples: 301
    xy:
      mean: 4.645215710000973
      stderr: 0.051827744840106736
      samples: 301
    xz:
      mean: 0.002110412398824972
      stderr: 0.04961661025423086
      samples: 301
    yy:
      mean: 0.22556293032973518
      stderr: 0.08156567277390839
      samples: 301
    yz:
      mean: -0.009132806295105905
      stderr: 0.06380742034193987
      samples: 301
    zz:
      mean: 0.4828951902980595
      stderr: 0.06722829415541565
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
      mean: 1.3500000000000059
      stderr: 3.589530347915986e-15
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
      mean: -180.6680585119007
      stderr: 8.907061654398225
      samples: 301
    xy:
      mean: 102.93441452321964
      stderr: 4.097810710100799
      samples: 301
    xz:
      mean: -0.5704992573316183
      stderr: 0.9387722651122414
      samples: 301
    yy:
      mean: -170.7330731440136
      stderr: 8.339069812264913
      samples: 301
    yz:
      mean: -1.6866100410672775
      stderr: 1.0490710339062588
      samples: 301
    zz:
      mean: -135.95078314025602
      stderr: 7.835889157576141
      samples: 301
run:
  dt: 1.7519421737271048e-05
  events: 301
  final_strain: 7.000008049439276
  output: results/point-0052.h5
  particle_steps_per_second: 1229528.9784664023
  particles: 500
  seed: 1
  status: complete
  steps: 392789
  wall_seconds: 159.731493474

