coordination:
  Z:
    mean: 2.9890961751426866
    stderr: 0.006782762914464148
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5532094185562206
    stderr: 0.006862329972869191
    samples: 301
  Z_s0_s0:
    mean: 1.553843844134711
    stderr: 0.014478289576838228
    samples: 301
  Z_s0_s1:
    mean: 0.9993655744215105
    stderr: 0.007248387027023641
    samples: 301
  Z_s1:
    mean: 4.185169435215941
    stderr: 0.027042135170081777
    samples: 301
  Z_s1_s0:
    mean: 2.7422591362126227
    stderr: 0.01988957400215307
    samples: 301
  Z_s1_s1:
    mean: 1.4429102990033214
    stderr: 0.021164412324507713
    samples: 301
  Z_sliding:
    mean: 0.010829286992077662
    stderr: 0.00018924978383142932
    samples: 301
  Z_sticking:
    mean: 2.978266888150611
    stderr: 0.0068068808317659334
    samples: 301
  Z_within_gap_min:
    mean: 3.9111792600164685
    stderr: 0.009759745076164191
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 2797.794019933555
    stderr: 6.348666087938438
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.9890961751426866
    stderr: 0.006782762914464148
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5532094185562206
    stderr: 0.006862329972869191
    samples: 301
  Z_s0_s0:
    mean: 1.553843844134711
    stderr: 0.014478289576838228
    samples: 301
  Z_s0_s1:
    mean: 0.9993655744215105
    stderr: 0.007248387027023641
    samples: 301
  Z_s1:
    mean: 4.185169435215941
    stderr: 0.027042135170081777
    samples: 301
  Z_s1_s0:
    mean: 2.7422591362126227
    stderr: 0.01988957400215307
    samples: 301
  Z_s1_s1:
    mean: 1.4429102990033214
    stderr: 0.021164412324507713
    samples: 301
  Z_sliding:
    mean: 0.010829286992077662
    stderr: 0.00018924978383142932
    samples: 301
  Z_sticking:
    mean: 2.978266888150611
    stderr: 0.0068068808317659334
    samples: 301
  Z_within_gap_min:
    mean: 3.9111792600164685
    stderr: 0.009759745076164191
    samples: 301
  Z_without_rattlers:
    mean: 3.5362813888130167
    stderr: 0.006571879160564941
    samples: 301
  contacts:
    mean: 2797.794019933555
    stderr: 6.348666087938438
    samples: 301
  rattler_fraction:
    mean: 0.18808210523326802
    stderr: 0.0013597327784519674
    samples: 301
force_distribution:
  contacts:
    mean: 2798.8524590163934
    stderr: 8.562143010485606
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.003799442729156148
    stderr: 0.00014708190958782593
    samples: 61
  fraction_sticking:
    mean: 0.996200557270844
    stderr: 0.00014708190958782566
    samples: 61
  mean_normal_force:
    mean: 2662.8910903029578
    stderr: 211.8258422784323
    samples: 61
  mean_tangential_force:
    mean: 1040.692057660747
    stderr: 82.57027677639834
    samples: 61
  outside_fraction:
    mean: 0.0029195756233306005
    stderr: 0.00014367247584183167
    samples: 61
  tangential_outside_fraction:
    mean: 0.0006236604377259605
    stderr: 9.201243742838977e-05
    samples: 61
  theta_second_moment:
    mean: 1.7337629817920948
    stderr: 0.006229138100083968
    samples: 61
  theta_second_moment_run: 1.9053603914714634
  underflow_fraction:
    mean: 0.0022730312319428018
    stderr: 0.00011455879185688526
    samples: 61
force_distribution_contact:
  contacts:
    mean: 2798.8524590163934
    stderr: 8.562143010485606
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.003799442729156148
    stderr: 0.00014708190958782593
    samples: 61
  fraction_sticking:
    mean: 0.996200557270844
    stderr: 0.00014708190958782566
    samples: 61
  mean_normal_force:
    mean: 2663.050100999477
    stderr: 211.95416264596815
    samples: 61
  mean_tangential_force:
    mean: 1040.692057660747
    stderr: 82.57027677639834
    samples: 61
  outside_fraction:
    mean: 0.0006524775953772851
    stderr: 0.00012274347603240731
    samples: 61
  tangential_outside_fraction:
    mean: 0.0006236604377259605
    stderr: 9.201243742838977e-05
    samples: 61
  theta_second_moment:
    mean: 1.7334883455539418
    stderr: 0.006232064867311427
    samples: 61
  theta_second_moment_run: 1.9051286885913996
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 3659.5245901639346
    stderr: 5.428712783915393
    samples: 61
  fraction_frictionless:
    mean: 0.23522438809359408
    stderr: 0.0018796451969031608
    samples: 61
  fraction_sliding:
    mean: 0.002902858830999789
    stderr: 0.00011099222412738589
    samples: 61
  fraction_sticking:
    mean: 0.7618727530754059
    stderr: 0.001894510724698179
    samples: 61
  mean_normal_force:
    mean: 2045.3864858526335
    stderr: 170.77730047008208
    samples: 61
  mean_tangential_force:
    mean: 799.3648608823861
    stderr: 66.59006269212061
    samples: 61
  outside_fraction:
    mean: 0.13495499940813943
    stderr: 0.001450048388686564
    samples: 61
  tangential_outside_fraction:
    mean: 0.00297502715266504
    stderr: 0.0001931317299277163
    samples: 61
  theta_second_moment:
    mean: 2.269888805522482
    stderr: 0.008923772450196338
    samples: 61
  theta_second_moment_run: 2.4931021655424317
  underflow_fraction:
    mean: 0.1316590128168788
    stderr: 0.0014315147777763252
    samples: 61
mobilization:
  contacts:
    mean: 2798.8524590163934
    stderr: 8.562143010485606
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.003799442729156148
    stderr: 0.00014708190958782593
    samples: 61
  sliding_fraction:
    mean: 0.003799442729156148
    stderr: 0.00014708190958782593
    samples: 61
  sticking_fraction:
    mean: 0.996200557270844
    stderr: 0.00014708190958782566
    samples: 61
physics:
  box: 13.8143 x 13.8143 x 13.8143 (Lees-Edwards offset 4.16805e-05)
  contact_stiffness: 22434375.71313464
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.24344e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000100719 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 726 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.07404e-05 of a diameter
  particles: 1872 (1372 of d = 1, 500 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.545"
rheology:
  N1:
    mean: 8.014867688227309
    stderr: 7.073501912466438
    samples: 301
  N2:
    mean: -214.96175773332985
    stderr: 7.1836424672648596
    samples: 301
  eta_s:
    mean: 545.7075704233297
    stderr: 37.896163847784486
    samples: 301
  eta_s_contact:
    mean: 539.1455405804403
    stderr: 37.89046758545073
    samples: 301
  eta_s_kinetic:
    mean: -0.004783792937926848
    stderr: 0.00019876526784263433
    samples: 301
  eta_s_lubrication:
    mean: 4.204313635827803
    stderr: 0.05398554570317106
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3625000000000078
    stderr: 3.461332835490415e-15
    samples: 301
  max_overlap:
    mean: 0.0007734263726269942
    stderr: 6.701177647610909e-05
    samples: 301
  mean_overlap:
    mean: 0.00011717277799608813
    stderr: 8.566763036340442e-06
    samples: 301
  particle_pressure:
    mean: 1095.6769868440176
    stderr: 85.7132024631008
    samples: 301
  shear_stress:
    mean: 545.7075704233297
    stderr: 37.896163847784486
    samples: 301
  stress_contact:
    xx:
      mean: -1161.3290220059948
      stderr: 90.06853464322866
      samples: 301
    xy:
      mean: 539.1455405804403
      stderr: 37.89046758545073
      samples: 301
    xz:
      mean: 0.6523186937097808
      stderr: 4.53858892199019
      samples: 301
    yy:
      mean: -1170.2172409672166
      stderr: 88.43421165023814
      samples: 301
    yz:
      mean: -3.755580283580016
      stderr: 4.3351699390661205
      samples: 301
    zz:
      mean: -955.2599419945207
      stderr: 78.83400791137176
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.03871566252965293
      stderr: 0.002157984243315602
      samples: 301
    xy:
      mean: -0.004783792937926848
      stderr: 0.00019876526784263433
      samples: 301
    xz:
      mean: -2.0753948663498125e-05
      stderr: 0.00019418156883496508
      samples: 301
    yy:
      mean: -0.03732607848770279
      stderr: 0.0020879682991507566
      samples: 301
    yz:
      mean: 0.00015624763690468018
      stderr: 0.00015432037081654568
      samples: 301
    zz:
      mean: -0.03319694512631513
      stderr: 0.0021801267817615506
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6199232944516648
      stderr: 0.08184826127273552
      samples: 301
    xy:
      mean: 4.204313635827803
      stderr: 0.05398554570317106
      samples: 301
    xz:
      mean: -0.02560644902653444
      stderr: 0.04496305038571418
      samples: 301
    yy:
      mean: 0.2520383945006051
      stderr: 0.07864637601034066
      samples: 301
    yz:
      mean: 0.04818829657088247
      stderr: 0.04835997078349743
      samples: 301
    zz:
      mean: 0.25236802177296114
      stderr: 0.08638763697845034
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
      mean: 1.3625000000000078
      stderr: 3.461332835490415e-15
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
      mean: -1161.9876609629773
      stderr: 90.07753656455681
      samples: 301
    xy:
      mean: 545.7075704233297
      stderr: 37.896163847784486
      samples: 301
    xz:
      mean: 0.6266914907345811
      stderr: 4.53622784079039
      samples: 301
    yy:
      mean: -1170.0025286512039
      stderr: 88.40801578327728
      samples: 301
    yz:
      mean: -3.707235739372225
      stderr: 4.317390243665966
      samples: 301
    zz:
      mean: -955.0407709178738
      stderr: 78.80292392555884
      samples: 301
run:
  dt: 6.787458500597697e-06
  events: 301
  final_strain: 7.000003017209237
  output: results-finite-size/point-0002.h5
  particle_steps_per_second: 2135673.407653317
  particles: 1872
  seed: 1
  status: complete
  steps: 999536
  wall_seconds: 876.131802407

