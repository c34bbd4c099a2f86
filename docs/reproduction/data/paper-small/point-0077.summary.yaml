coordination:
  Z:
    mean: 1.8261926910298996
    stderr: 0.0415104705565864
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.5850988508251176
    stderr: 0.03085583735628844
    samples: 301
  Z_s0_s0:
    mean: 1.0072254597607253
    stderr: 0.022651041977191148
    samples: 301
  Z_s0_s1:
    mean: 0.5778733910643937
    stderr: 0.01577869154157703
    samples: 301
  Z_s1:
    mean: 2.484702732186246
    stderr: 0.07270121124686017
    samples: 301
  Z_s1_s0:
    mean: 1.5783706054445386
    stderr: 0.043097023165800045
    samples: 301
  Z_s1_s1:
    mean: 0.9063321267417073
    stderr: 0.04516296751862054
    samples: 301
  Z_sliding:
    mean: 1.8261926910298996
    stderr: 0.0415104705565864
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 2.7874950166112935
    stderr: 0.04252082900096138
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 456.5481727574751
    stderr: 10.377617639146616
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 1.8261926910298996
    stderr: 0.0415104705565864
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.5850988508251176
    stderr: 0.03085583735628844
    samples: 301
  Z_s0_s0:
    mean: 1.0072254597607253
    stderr: 0.022651041977191148
    samples: 301
  Z_s0_s1:
    mean: 0.5778733910643937
    stderr: 0.01577869154157703
    samples: 301
  Z_s1:
    mean: 2.484702732186246
    stderr: 0.07270121124686017
    samples: 301
  Z_s1_s0:
    mean: 1.5783706054445386
    stderr: 0.043097023165800045
    samples: 301
  Z_s1_s1:
    mean: 0.9063321267417073
    stderr: 0.04516296751862054
    samples: 301
  Z_sliding:
    mean: 1.8261926910298996
    stderr: 0.0415104705565864
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 2.7874950166112935
    stderr: 0.04252082900096138
    samples: 301
  Z_without_rattlers:
    mean: 2.5128307313177616
    stderr: 0.023207462382378558
    samples: 301
  contacts:
    mean: 456.5481727574751
    stderr: 10.377617639146616
    samples: 301
  rattler_fraction:
    mean: 0.5615481727574747
    stderr: 0.023543192916322248
    samples: 301
force_distribution:
  contacts:
    mean: 456.59016393442624
    stderr: 7.30018105711208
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
    mean: 20.318167025996846
    stderr: 0.3660700307889948
    samples: 61
  mean_tangential_force:
    mean: 0.002030753775481653
    stderr: 3.631009721565581e-05
    samples: 61
  outside_fraction:
    mean: 0.004458800147664314
    stderr: 0.0004504077778240971
    samples: 61
  tangential_outside_fraction:
    mean: 0.0019332643197976112
    stderr: 0.0003554181618718737
    samples: 61
  theta_second_moment:
    mean: 1.8345689953514126
    stderr: 0.015960842029015123
    samples: 61
  theta_second_moment_run: 1.86352131998949
  underflow_fraction:
    mean: 0.002522127528996127
    stderr: 0.00028399505344770307
    samples: 61
force_distribution_contact:
  contacts:
    mean: 456.59016393442624
    stderr: 7.30018105711208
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
    mean: 20.30753775481652
    stderr: 0.3631009721565578
    samples: 61
  mean_tangential_force:
    mean: 0.002030753775481653
    stderr: 3.631009721565581e-05
    samples: 61
  outside_fraction:
    mean: 0.0019332643197976112
    stderr: 0.0003554181618718737
    samples: 61
  tangential_outside_fraction:
    mean: 0.0019332643197976112
    stderr: 0.0003554181618718737
    samples: 61
  theta_second_moment:
    mean: 1.8305477687623326
    stderr: 0.01615921987201291
    samples: 61
  theta_second_moment_run: 1.85941153203795
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 697.1967213114754
    stderr: 8.717697348440257
    samples: 61
  fraction_frictionless:
    mean: 0.34516408715998026
    stderr: 0.00449214111023899
    samples: 61
  fraction_sliding:
    mean: 0.6548359128400197
    stderr: 0.0044921411102389905
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 13.367373306753247
    stderr: 0.3029014596027613
    samples: 61
  mean_tangential_force:
    mean: 0.0013313376806775947
    stderr: 2.7987955195139952e-05
    samples: 61
  outside_fraction:
    mean: 0.23527953910488938
    stderr: 0.003928204478033081
    samples: 61
  tangential_outside_fraction:
    mean: 0.009328792319540282
    stderr: 0.000513407886210493
    samples: 61
  theta_second_moment:
    mean: 3.0643216381200427
    stderr: 0.0497962426332044
    samples: 61
  theta_second_moment_run: 3.0846636141946755
  underflow_fraction:
    mean: 0.2252997916020341
    stderr: 0.0035911522017548505
    samples: 61
mobilization:
  contacts:
    mean: 456.59016393442624
    stderr: 7.30018105711208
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
  box: 9.41714 x 9.41714 x 9.41714 (Lees-Edwards offset 6.8827e-05)
  contact_stiffness: 199858.26927531505
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 199858 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000119095 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 198 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.90304e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.46"
rheology:
  N1:
    mean: -1.1819191418981427
    stderr: 0.12589170421285262
    samples: 301
  N2:
    mean: -1.6187595563396335
    stderr: 0.09398449169712741
    samples: 301
  eta_s:
    mean: 8.303604580093774
    stderr: 0.09970040619713022
    samples: 301
  eta_s_contact:
    mean: 3.0886456463553
    stderr: 0.08969056053714244
    samples: 301
  eta_s_kinetic:
    mean: 0.0004994988829433336
    stderr: 2.144692410862527e-05
    samples: 301
  eta_s_lubrication:
    mean: 3.064459434855532
    stderr: 0.02509773170460204
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.149999999999997
    stderr: 1.666567661532422e-15
    samples: 301
  max_overlap:
    mean: 0.0006025480766004667
    stderr: 2.3692458670939052e-05
    samples: 301
  mean_overlap:
    mean: 0.00010138041843446654
    stderr: 1.9947380735980867e-06
    samples: 301
  particle_pressure:
    mean: 4.388259263562209
    stderr: 0.14225291942540744
    samples: 301
  shear_stress:
    mean: 8.303604580093774
    stderr: 0.09970040619713022
    samples: 301
  stress_contact:
    xx:
      mean: -5.168018948472225
      stderr: 0.140323910730502
      samples: 301
    xy:
      mean: 3.0886456463553
      stderr: 0.08969056053714244
      samples: 301
    xz:
      mean: 0.059783287287276575
      stderr: 0.05123932304910463
      samples: 301
    yy:
      mean: -4.617770942384856
      stderr: 0.13729035419097813
      samples: 301
    yz:
      mean: -0.006658867497509011
      stderr: 0.04370013040658932
      samples: 301
    zz:
      mean: -3.2610195416724808
      stderr: 0.1908875245776782
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.0015193617061253952
      stderr: 4.456356097574871e-05
      samples: 301
    xy:
      mean: 0.0004994988829433336
      stderr: 2.144692410862527e-05
      samples: 301
    xz:
      mean: 2.365826207444337e-05
      stderr: 9.674930660475452e-06
      samples: 301
    yy:
      mean: -0.00182693937212321
      stderr: 4.0523067852340206e-05
      samples: 301
    yz:
      mean: -1.4479324368084399e-05
      stderr: 3.412496767056663e-05
      samples: 301
    zz:
      mean: -0.0009542532161450308
      stderr: 3.4172200748666325e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5462535667624985
      stderr: 0.04814931465462199
      samples: 301
    xy:
      mean: 3.064459434855532
      stderr: 0.02509773170460204
      samples: 301
    xz:
      mean: 0.01698515259853562
      stderr: 0.04252440859029228
      samples: 301
    yy:
      mean: 0.08572514671427499
      stderr: 0.04567276172310636
      samples: 301
    yz:
      mean: 0.0072596448482703715
      stderr: 0.03214799931102406
      samples: 301
    zz:
      mean: 0.34686061618555686
      stderr: 0.03642155584699563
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
      mean: 1.149999999999997
      stderr: 1.666567661532422e-15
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
      mean: -5.715791876940846
      stderr: 0.17247422525219006
      samples: 301
    xy:
      mean: 8.303604580093774
      stderr: 0.09970040619713022
      samples: 301
    xz:
      mean: 0.07679209814788657
      stderr: 0.0988390014007832
      samples: 301
    yy:
      mean: -4.533872735042707
      stderr: 0.16015685891322637
      samples: 301
    yz:
      mean: 0.0005862980263932838
      stderr: 0.04320523369965414
      samples: 301
    zz:
      mean: -2.9151131787030713
      stderr: 0.11750308246099488
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0077.h5
  particle_steps_per_second: 3787498.3494766806
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 43.307741645

