coordination:
  Z:
    mean: 2.1910463576158943
    stderr: 0.032867852522569005
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 1.882278435204285
    stderr: 0.02459254044533081
    samples: 151
  Z_s0_s0:
    mean: 1.1815582817645565
    stderr: 0.014485440756497542
    samples: 151
  Z_s0_s1:
    mean: 0.700720153439728
    stderr: 0.019300793592545752
    samples: 151
  Z_s1:
    mean: 3.034397548680439
    stderr: 0.06172300785835389
    samples: 151
  Z_s1_s0:
    mean: 1.9139072847682113
    stderr: 0.05271709294680388
    samples: 151
  Z_s1_s1:
    mean: 1.120490263912227
    stderr: 0.04286426938795621
    samples: 151
  Z_sliding:
    mean: 0.3904900662251659
    stderr: 0.005403324911465437
    samples: 151
  Z_sticking:
    mean: 1.8005562913907278
    stderr: 0.034927979444125345
    samples: 151
  Z_within_gap_min:
    mean: 2.9837350993377503
    stderr: 0.04190421748720802
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 547.7615894039735
    stderr: 8.216963130642252
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 2.1910463576158943
    stderr: 0.032867852522569005
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 1.882278435204285
    stderr: 0.02459254044533081
    samples: 151
  Z_s0_s0:
    mean: 1.1815582817645565
    stderr: 0.014485440756497542
    samples: 151
  Z_s0_s1:
    mean: 0.700720153439728
    stderr: 0.019300793592545752
    samples: 151
  Z_s1:
    mean: 3.034397548680439
    stderr: 0.06172300785835389
    samples: 151
  Z_s1_s0:
    mean: 1.9139072847682113
    stderr: 0.05271709294680388
    samples: 151
  Z_s1_s1:
    mean: 1.120490263912227
    stderr: 0.04286426938795621
    samples: 151
  Z_sliding:
    mean: 0.3904900662251659
    stderr: 0.005403324911465437
    samples: 151
  Z_sticking:
    mean: 1.8005562913907278
    stderr: 0.034927979444125345
    samples: 151
  Z_within_gap_min:
    mean: 2.9837350993377503
    stderr: 0.04190421748720802
    samples: 151
  Z_without_rattlers:
    mean: 2.8121938335343977
    stderr: 0.021341016132156953
    samples: 151
  contacts:
    mean: 547.7615894039735
    stderr: 8.216963130642252
    samples: 151
  rattler_fraction:
    mean: 0.36120529801324486
    stderr: 0.012097024825354701
    samples: 151
force_distribution:
  contacts:
    mean: 546.3548387096774
    stderr: 10.579435282981484
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.1778165341360613
    stderr: 0.003289909988413396
    samples: 31
  fraction_sticking:
    mean: 0.8221834658639389
    stderr: 0.0032899099884133973
    samples: 31
  mean_normal_force:
    mean: 98.57697259456893
    stderr: 4.593655703514017
    samples: 31
  mean_tangential_force:
    mean: 40.18942077817311
    stderr: 1.6335030176591474
    samples: 31
  outside_fraction:
    mean: 0.003075599988624533
    stderr: 0.0005602409181085555
    samples: 31
  tangential_outside_fraction:
    mean: 0.0010847400091289672
    stderr: 0.0004492668881580022
    samples: 31
  theta_second_moment:
    mean: 1.89427512088859
    stderr: 0.02847419452746929
    samples: 31
  theta_second_moment_run: 1.9453537815461028
  underflow_fraction:
    mean: 0.0010568986320648283
    stderr: 0.0002865482855640412
    samples: 31
force_distribution_contact:
  contacts:
    mean: 546.3548387096774
    stderr: 10.579435282981484
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.1778165341360613
    stderr: 0.003289909988413396
    samples: 31
  fraction_sticking:
    mean: 0.8221834658639389
    stderr: 0.0032899099884133973
    samples: 31
  mean_normal_force:
    mean: 98.5983890822198
    stderr: 4.598283362551407
    samples: 31
  mean_tangential_force:
    mean: 40.18942077817311
    stderr: 1.6335030176591474
    samples: 31
  outside_fraction:
    mean: 0.002018701356559705
    stderr: 0.00044943121944129405
    samples: 31
  tangential_outside_fraction:
    mean: 0.0010847400091289672
    stderr: 0.0004492668881580022
    samples: 31
  theta_second_moment:
    mean: 1.894857365650745
    stderr: 0.028280319599965457
    samples: 31
  theta_second_moment_run: 1.9460048262449885
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 745.4516129032259
    stderr: 9.64982641393807
    samples: 31
  fraction_frictionless:
    mean: 0.2673598504454968
    stderr: 0.006409874265030665
    samples: 31
  fraction_sliding:
    mean: 0.13008021747565343
    stderr: 0.0021437624842356815
    samples: 31
  fraction_sticking:
    mean: 0.6025599320788498
    stderr: 0.008094210169785144
    samples: 31
  mean_normal_force:
    mean: 72.36972055915594
    stderr: 3.910063461888097
    samples: 31
  mean_tangential_force:
    mean: 29.504398959669427
    stderr: 1.4152363032205393
    samples: 31
  outside_fraction:
    mean: 0.17725952299845388
    stderr: 0.003936667657786304
    samples: 31
  tangential_outside_fraction:
    mean: 0.004659240314359534
    stderr: 0.0007977122745030589
    samples: 31
  theta_second_moment:
    mean: 2.6272276485722985
    stderr: 0.06216552357480368
    samples: 31
  theta_second_moment_run: 2.6907920982030222
  underflow_fraction:
    mean: 0.16926767642844293
    stderr: 0.0036784640524782338
    samples: 31
mobilization:
  contacts:
    mean: 546.3548387096774
    stderr: 10.579435282981484
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.17787342666607212
    stderr: 0.003285496741199954
    samples: 31
  sliding_fraction:
    mean: 0.1778165341360613
    stderr: 0.003289909988413396
    samples: 31
  sticking_fraction:
    mean: 0.8221834658639389
    stderr: 0.0032899099884133973
    samples: 31
physics:
  box: 9.34987 x 9.34987 x 9.34987 (Lees-Edwards offset 1.23293e-05)
  contact_stiffness: 730550.2155935144
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 730550 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000123997 d_s"
  contact_time: 9.40328e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 157 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.78133e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.47"
rheology:
  N1:
    mean: -0.8461543904937228
    stderr: 1.5743903894205464
    samples: 151
  N2:
    mean: -11.334269526526343
    stderr: 0.9876528614788436
    samples: 151
  eta_s:
    mean: 26.793662847821818
    stderr: 1.1498051178094524
    samples: 151
  eta_s_contact:
    mean: 21.808066793571047
    stderr: 1.146225026146413
    samples: 151
  eta_s_kinetic:
    mean: 6.638131462678627e-05
    stderr: 5.3835702049740594e-06
    samples: 151
  eta_s_lubrication:
    mean: 2.810529672936147
    stderr: 0.0442067582462904
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.1750000000000018
    stderr: 1.4101726366812802e-15
    samples: 151
  max_overlap:
    mean: 0.0008388387030279905
    stderr: 3.764629423343147e-05
    samples: 151
  mean_overlap:
    mean: 0.000136384304443614
    stderr: 6.222771740432515e-06
    samples: 151
  particle_pressure:
    mean: 26.374535159199052
    stderr: 1.482711901183735
    samples: 151
  shear_stress:
    mean: 26.793662847821818
    stderr: 1.1498051178094524
    samples: 151
  stress_contact:
    xx:
      mean: -30.183960662608314
      stderr: 1.5515589994981578
      samples: 151
    xy:
      mean: 21.808066793571047
      stderr: 1.146225026146413
      samples: 151
    xz:
      mean: 0.2261484845706509
      stderr: 0.31474088953321916
      samples: 151
    yy:
      mean: -30.042585419985457
      stderr: 1.8789998378119996
      samples: 151
    yz:
      mean: -0.48127211168999956
      stderr: 0.3590366208104789
      samples: 151
    zz:
      mean: -18.727208536244227
      stderr: 1.2268503050669441
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0002897331279438648
      stderr: 1.0889735429345916e-05
      samples: 151
    xy:
      mean: 6.638131462678627e-05
      stderr: 5.3835702049740594e-06
      samples: 151
    xz:
      mean: 9.502038555601853e-06
      stderr: 4.521659620623985e-06
      samples: 151
    yy:
      mean: -0.00029504683893047677
      stderr: 1.7178927880956535e-05
      samples: 151
    yz:
      mean: -1.0684408979129044e-05
      stderr: 5.2376716066852306e-06
      samples: 151
    zz:
      mean: -0.0001860692546278573
      stderr: 9.748519428890654e-06
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.5324775326340608
      stderr: 0.06914272136996079
      samples: 151
    xy:
      mean: 2.810529672936147
      stderr: 0.0442067582462904
      samples: 151
    xz:
      mean: -0.04661341030215496
      stderr: 0.05075652510353901
      samples: 151
    yy:
      mean: 0.17230692894777544
      stderr: 0.10343982096990081
      samples: 151
    yz:
      mean: -0.031147038789774872
      stderr: 0.03266425816595875
      samples: 151
    zz:
      mean: 0.191090594148599
      stderr: 0.059782780831463544
      samples: 151
  stress_solvent:
    xx:
      mean: 0
      stderr: 0
      samples: 151
    xy:
      mean: 1
      stderr: 0
      samples: 151
    xz:
      mean: 0
      stderr: 0
      samples: 151
    yy:
      mean: 0
      stderr: 0
      samples: 151
    yz:
      mean: 0
      stderr: 0
      samples: 151
    zz:
      mean: 0
      stderr: 0
      samples: 151
  stress_stresslet:
    xx:
      mean: 0
      stderr: 0
      samples: 151
    xy:
      mean: 1.1750000000000018
      stderr: 1.4101726366812802e-15
      samples: 151
    xz:
      mean: 0
      stderr: 0
      samples: 151
    yy:
      mean: 0
      stderr: 0
      samples: 151
    yz:
      mean: 0
      stderr: 0
      samples: 151
    zz:
      mean: 0
      stderr: 0
      samples: 151
  stress_total:
    xx:
      mean: -30.716727928370336
      stderr: 1.553138213037302
      samples: 151
    xy:
      mean: 26.793662847821818
      stderr: 1.1498051178094524
      samples: 151
    xz:
      mean: 0.17954457630705162
      stderr: 0.27844298088742314
      samples: 151
    yy:
      mean: -29.870573537876606
      stderr: 1.900864523183351
      samples: 151
    yz:
      mean: -0.5124298348887542
      stderr: 0.37202592986459354
      samples: 151
    zz:
      mean: -18.536304011350268
      stderr: 1.2421251652099905
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0019.h5
  particle_steps_per_second: 3083910.9112778953
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 486.292744228

