coordination:
  Z:
    mean: 2.694644518272427
    stderr: 0.03584770227272829
    samples: 301
  Z_frictionless:
    mean: 2.6304850498338874
    stderr: 0.034567675668342276
    samples: 301
  Z_s0:
    mean: 2.3725014977397736
    stderr: 0.037248810793316746
    samples: 301
  Z_s0_s0:
    mean: 1.5266779224080023
    stderr: 0.012563461050134913
    samples: 301
  Z_s0_s1:
    mean: 0.8458235753317714
    stderr: 0.014770662323555105
    samples: 301
  Z_s1:
    mean: 3.5745276937571284
    stderr: 0.024372247066118694
    samples: 301
  Z_s1_s0:
    mean: 2.3102345415778247
    stderr: 0.040343749331501345
    samples: 301
  Z_s1_s1:
    mean: 1.264293152179303
    stderr: 0.016722841945687565
    samples: 301
  Z_sliding:
    mean: 0.00034551495016611316
    stderr: 0.00012536341401784694
    samples: 301
  Z_sticking:
    mean: 0.06381395348837199
    stderr: 0.008941984241227779
    samples: 301
  Z_within_gap_min:
    mean: 3.8126511627906967
    stderr: 0.03331035811961926
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 673.6611295681063
    stderr: 8.961925568182156
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.694644518272427
    stderr: 0.03584770227272829
    samples: 301
  Z_frictionless:
    mean: 2.6304850498338874
    stderr: 0.034567675668342276
    samples: 301
  Z_s0:
    mean: 2.3725014977397736
    stderr: 0.037248810793316746
    samples: 301
  Z_s0_s0:
    mean: 1.5266779224080023
    stderr: 0.012563461050134913
    samples: 301
  Z_s0_s1:
    mean: 0.8458235753317714
    stderr: 0.014770662323555105
    samples: 301
  Z_s1:
    mean: 3.5745276937571284
    stderr: 0.024372247066118694
    samples: 301
  Z_s1_s0:
    mean: 2.3102345415778247
    stderr: 0.040343749331501345
    samples: 301
  Z_s1_s1:
    mean: 1.264293152179303
    stderr: 0.016722841945687565
    samples: 301
  Z_sliding:
    mean: 0.00034551495016611316
    stderr: 0.00012536341401784694
    samples: 301
  Z_sticking:
    mean: 0.06381395348837199
    stderr: 0.008941984241227779
    samples: 301
  Z_within_gap_min:
    mean: 3.8126511627906967
    stderr: 0.03331035811961926
    samples: 301
  Z_without_rattlers:
    mean: 3.1791547595831435
    stderr: 0.015082099766758625
    samples: 301
  contacts:
    mean: 673.6611295681063
    stderr: 8.961925568182156
    samples: 301
  rattler_fraction:
    mean: 0.2614152823920265
    stderr: 0.010108666157329053
    samples: 301
force_distribution:
  contacts:
    mean: 673.7213114754098
    stderr: 5.431538035511459
    samples: 61
  fraction_frictionless:
    mean: 0.9757860318671338
    stderr: 0.0029926707902160504
    samples: 61
  fraction_sliding:
    mean: 0.00019114839593131007
    stderr: 0.00013077561312688105
    samples: 61
  fraction_sticking:
    mean: 0.02402281973693471
    stderr: 0.0029464294626807513
    samples: 61
  mean_normal_force:
    mean: 51.2762580228856
    stderr: 1.5000163637344943
    samples: 61
  mean_tangential_force:
    mean: 1.2486123033020637
    stderr: 0.21640164561576938
    samples: 61
  outside_fraction:
    mean: 0.007973811045435191
    stderr: 0.0010070774882931038
    samples: 61
  tangential_outside_fraction:
    mean: 0.024237082120782665
    stderr: 0.002265985332743376
    samples: 56
  theta_second_moment:
    mean: 2.0667711698877764
    stderr: 0.05436584202161912
    samples: 61
  theta_second_moment_run: 2.204337954621265
  underflow_fraction:
    mean: 0.0018857610271810507
    stderr: 0.000247378722371243
    samples: 61
force_distribution_contact:
  contacts:
    mean: 673.7213114754098
    stderr: 5.431538035511459
    samples: 61
  fraction_frictionless:
    mean: 0.9757860318671338
    stderr: 0.0029926707902160504
    samples: 61
  fraction_sliding:
    mean: 0.00019114839593131007
    stderr: 0.00013077561312688105
    samples: 61
  fraction_sticking:
    mean: 0.02402281973693471
    stderr: 0.0029464294626807513
    samples: 61
  mean_normal_force:
    mean: 51.282147088156876
    stderr: 1.5069976008873902
    samples: 61
  mean_tangential_force:
    mean: 1.2486123033020637
    stderr: 0.21640164561576938
    samples: 61
  outside_fraction:
    mean: 0.00618080784907654
    stderr: 0.0009450140210988909
    samples: 61
  tangential_outside_fraction:
    mean: 0.024237082120782665
    stderr: 0.002265985332743376
    samples: 56
  theta_second_moment:
    mean: 2.064778700546945
    stderr: 0.05358972518618887
    samples: 61
  theta_second_moment_run: 2.201870958585189
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 953.0491803278688
    stderr: 5.574526398666723
    samples: 61
  fraction_frictionless:
    mean: 0.9827565096090237
    stderr: 0.002160193728069401
    samples: 61
  fraction_sliding:
    mean: 0.00013678531418075362
    stderr: 9.311750813040053e-05
    samples: 61
  fraction_sticking:
    mean: 0.017106705076795695
    stderr: 0.002126977059383186
    samples: 61
  mean_normal_force:
    mean: 36.36420405404229
    stderr: 1.1791761276747363
    samples: 61
  mean_tangential_force:
    mean: 0.8905523808304995
    stderr: 0.15617213916004438
    samples: 61
  outside_fraction:
    mean: 0.20301566536568894
    stderr: 0.0029892109344643813
    samples: 61
  tangential_outside_fraction:
    mean: 0.017941457460781463
    stderr: 0.0018245330756647177
    samples: 56
  theta_second_moment:
    mean: 3.0362762671716017
    stderr: 0.07805268062342856
    samples: 61
  theta_second_moment_run: 3.2164727468107173
  underflow_fraction:
    mean: 0.18979837550803202
    stderr: 0.002870536262471849
    samples: 61
mobilization:
  contacts:
    mean: 673.7213114754098
    stderr: 5.431538035511459
    samples: 61
  frictional_fraction:
    mean: 0.024213968132866016
    stderr: 0.0029926707902160517
    samples: 61
  mobilized_fraction:
    mean: 0.00019114839593131007
    stderr: 0.00013077561312688105
    samples: 61
  sliding_fraction:
    mean: 0.00019114839593131007
    stderr: 0.00013077561312688105
    samples: 61
  sticking_fraction:
    mean: 0.02402281973693471
    stderr: 0.0029464294626807513
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 6.52449e-05)
  contact_stiffness: 426304.8868230028
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 426305 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000137603 d_s (1.37603 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 247 times so far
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
    mean: -1.767572084040945
    stderr: 0.4819094913406812
    samples: 301
  N2:
    mean: -4.458283920998732
    stderr: 0.41820741302549325
    samples: 301
  eta_s:
    mean: 19.1513138335467
    stderr: 0.4355586778967836
    samples: 301
  eta_s_contact:
    mean: 11.511502215722189
    stderr: 0.4475443505239956
    samples: 301
  eta_s_kinetic:
    mean: 0.000640814470310592
    stderr: 3.686256601444388e-05
    samples: 301
  eta_s_lubrication:
    mean: 5.289170803354186
    stderr: 0.03563158644786819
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
    mean: 0.0009128572083123871
    stderr: 4.829522761309643e-05
    samples: 301
  mean_overlap:
    mean: 0.0001200032622167499
    stderr: 3.979384398581345e-06
    samples: 301
  particle_pressure:
    mean: 18.972241144315767
    stderr: 0.7090480174595946
    samples: 301
  shear_stress:
    mean: 19.1513138335467
    stderr: 0.4355586778967836
    samples: 301
  stress_contact:
    xx:
      mean: -20.926560968494
      stderr: 0.8111000345345717
      samples: 301
    xy:
      mean: 11.511502215722189
      stderr: 0.4475443505239956
      samples: 301
    xz:
      mean: -0.016991154438137753
      stderr: 0.14104817229624922
      samples: 301
    yy:
      mean: -20.135140599169254
      stderr: 0.7556696191403025
      samples: 301
    yz:
      mean: 0.016247731487973784
      stderr: 0.1935361213772251
      samples: 301
    zz:
      mean: -15.889625635241924
      stderr: 0.6000757469644938
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.003224898244876498
      stderr: 0.00010648997805790062
      samples: 301
    xy:
      mean: 0.000640814470310592
      stderr: 3.686256601444388e-05
      samples: 301
    xz:
      mean: 4.148999410043053e-06
      stderr: 3.1124582493925126e-05
      samples: 301
    yy:
      mean: -0.0034677822955996467
      stderr: 0.00010037401586618296
      samples: 301
    yz:
      mean: -4.8198248624338756e-05
      stderr: 3.356239786543432e-05
      samples: 301
    zz:
      mean: -0.002245089474207629
      stderr: 6.592344029140422e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7069313072704174
      stderr: 0.05674865211393066
      samples: 301
    xy:
      mean: 5.289170803354186
      stderr: 0.03563158644786819
      samples: 301
    xz:
      mean: -0.01199437916536627
      stderr: 0.037955750337569705
      samples: 301
    yy:
      mean: 0.2694632914964866
      stderr: 0.0669441901689294
      samples: 301
    yz:
      mean: -0.002659497060660755
      stderr: 0.050744482412096954
      samples: 301
    zz:
      mean: 0.4810095557465097
      stderr: 0.05007156849827958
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
      mean: -21.6367171740093
      stderr: 0.8229228067404188
      samples: 301
    xy:
      mean: 19.1513138335467
      stderr: 0.4355586778967836
      samples: 301
    xz:
      mean: -0.028981384604094055
      stderr: 0.19048848529609488
      samples: 301
    yy:
      mean: -19.869145089968345
      stderr: 0.7867004660539958
      samples: 301
    yz:
      mean: 0.013540036178688729
      stderr: 0.20356566295427883
      samples: 301
    zz:
      mean: -15.410861168969623
      stderr: 0.6150766914745858
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0068.h5
  particle_steps_per_second: 1966430.1572941763
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 83.414099093

