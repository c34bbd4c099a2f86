coordination:
  Z:
    mean: 2.8616212624584723
    stderr: 0.027192621797252084
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.4793493455331057
    stderr: 0.02663987675711716
    samples: 301
  Z_s0_s0:
    mean: 1.5361000671713587
    stderr: 0.02465713033459753
    samples: 301
  Z_s0_s1:
    mean: 0.9432492783617441
    stderr: 0.008339376643528087
    samples: 301
  Z_s1:
    mean: 3.905737095254626
    stderr: 0.021387271311398965
    samples: 301
  Z_s1_s0:
    mean: 2.5763375811970066
    stderr: 0.02277770038456181
    samples: 301
  Z_s1_s1:
    mean: 1.3293995140576194
    stderr: 0.013255673668701794
    samples: 301
  Z_sliding:
    mean: 0.014950166112956804
    stderr: 0.00046212122350887153
    samples: 301
  Z_sticking:
    mean: 2.846671096345516
    stderr: 0.026939370992909512
    samples: 301
  Z_within_gap_min:
    mean: 3.632225913621261
    stderr: 0.012715644279685991
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 715.405315614618
    stderr: 6.798155449313003
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.8616212624584723
    stderr: 0.027192621797252084
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.4793493455331057
    stderr: 0.02663987675711716
    samples: 301
  Z_s0_s0:
    mean: 1.5361000671713587
    stderr: 0.02465713033459753
    samples: 301
  Z_s0_s1:
    mean: 0.9432492783617441
    stderr: 0.008339376643528087
    samples: 301
  Z_s1:
    mean: 3.905737095254626
    stderr: 0.021387271311398965
    samples: 301
  Z_s1_s0:
    mean: 2.5763375811970066
    stderr: 0.02277770038456181
    samples: 301
  Z_s1_s1:
    mean: 1.3293995140576194
    stderr: 0.013255673668701794
    samples: 301
  Z_sliding:
    mean: 0.014950166112956804
    stderr: 0.00046212122350887153
    samples: 301
  Z_sticking:
    mean: 2.846671096345516
    stderr: 0.026939370992909512
    samples: 301
  Z_within_gap_min:
    mean: 3.632225913621261
    stderr: 0.012715644279685991
    samples: 301
  Z_without_rattlers:
    mean: 3.35039401232023
    stderr: 0.011196182815760122
    samples: 301
  contacts:
    mean: 715.405315614618
    stderr: 6.798155449313003
    samples: 301
  rattler_fraction:
    mean: 0.19478405315614625
    stderr: 0.003950201154043796
    samples: 301
force_distribution:
  contacts:
    mean: 713.2622950819672
    stderr: 5.7995145039335
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.00554164350594393
    stderr: 0.0003312548507872471
    samples: 61
  fraction_sticking:
    mean: 0.9944583564940559
    stderr: 0.0003312548507872468
    samples: 61
  mean_normal_force:
    mean: 715.8006975032655
    stderr: 34.788563381725105
    samples: 61
  mean_tangential_force:
    mean: 301.4889284503068
    stderr: 13.223460762067749
    samples: 61
  outside_fraction:
    mean: 0.002028054489506813
    stderr: 0.0002236119317687896
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005897761768365568
    stderr: 0.00017487996736564878
    samples: 61
  theta_second_moment:
    mean: 1.7536769948093782
    stderr: 0.011289528871486581
    samples: 61
  theta_second_moment_run: 1.89654468401402
  underflow_fraction:
    mean: 0.0016849811093289013
    stderr: 0.0001970430467541627
    samples: 61
force_distribution_contact:
  contacts:
    mean: 713.2622950819672
    stderr: 5.7995145039335
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.00554164350594393
    stderr: 0.0003312548507872471
    samples: 61
  fraction_sticking:
    mean: 0.9944583564940559
    stderr: 0.0003312548507872468
    samples: 61
  mean_normal_force:
    mean: 715.8580563868801
    stderr: 34.72741538597763
    samples: 61
  mean_tangential_force:
    mean: 301.4889284503068
    stderr: 13.223460762067749
    samples: 61
  outside_fraction:
    mean: 0.00032017751059278474
    stderr: 8.31076471393927e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005897761768365568
    stderr: 0.00017487996736564878
    samples: 61
  theta_second_moment:
    mean: 1.7533668792257744
    stderr: 0.01126288484900606
    samples: 61
  theta_second_moment_run: 1.8961116086923524
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 908.1147540983607
    stderr: 3.990024388855421
    samples: 61
  fraction_frictionless:
    mean: 0.21456818596700258
    stderr: 0.0027342994722750454
    samples: 61
  fraction_sliding:
    mean: 0.004333222853134317
    stderr: 0.00025470263304056337
    samples: 61
  fraction_sticking:
    mean: 0.7810985911798631
    stderr: 0.002822097748932355
    samples: 61
  mean_normal_force:
    mean: 563.9431826942698
    stderr: 29.397495248304352
    samples: 61
  mean_tangential_force:
    mean: 237.5867964962118
    stderr: 11.042273593050963
    samples: 61
  outside_fraction:
    mean: 0.129570110415868
    stderr: 0.0026648381145066157
    samples: 61
  tangential_outside_fraction:
    mean: 0.002569509667096892
    stderr: 0.00033987523093980884
    samples: 61
  theta_second_moment:
    mean: 2.241465373946491
    stderr: 0.019806148205823097
    samples: 61
  theta_second_moment_run: 2.4198003589961314
  underflow_fraction:
    mean: 0.12628816572700394
    stderr: 0.0024421545061884303
    samples: 61
mobilization:
  contacts:
    mean: 713.2622950819672
    stderr: 5.7995145039335
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.00554164350594393
    stderr: 0.0003312548507872471
    samples: 61
  sliding_fraction:
    mean: 0.00554164350594393
    stderr: 0.0003312548507872471
    samples: 61
  sticking_fraction:
    mean: 0.9944583564940559
    stderr: 0.0003312548507872468
    samples: 61
physics:
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 6.44448e-05)
  contact_stiffness: 5346935.0324125085
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 5.34694e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000101091 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 440 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.31809e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.52"
rheology:
  N1:
    mean: 1.9917735471171263
    stderr: 4.977084300310328
    samples: 301
  N2:
    mean: -65.62047657731837
    stderr: 5.4784393503700795
    samples: 301
  eta_s:
    mean: 160.0150508472381
    stderr: 6.331780819891571
    samples: 301
  eta_s_contact:
    mean: 154.1468297092196
    stderr: 6.329321585167789
    samples: 301
  eta_s_kinetic:
    mean: -0.000946852260974754
    stderr: 0.0001825950545832624
    samples: 301
  eta_s_lubrication:
    mean: 3.5691679902794116
    stderr: 0.04793432053522968
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.300000000000007
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0007398915263338953
    stderr: 3.2587775428357916e-05
    samples: 301
  mean_overlap:
    mean: 0.0001320846863684976
    stderr: 4.804065754906952e-06
    samples: 301
  particle_pressure:
    mean: 268.19126364339627
    stderr: 10.872682380761084
    samples: 301
  shear_stress:
    mean: 160.0150508472381
    stderr: 6.331780819891571
    samples: 301
  stress_contact:
    xx:
      mean: -288.09877014322694
      stderr: 10.947151046418941
      samples: 301
    xy:
      mean: 154.1468297092196
      stderr: 6.329321585167789
      samples: 301
    xz:
      mean: 0.6396628627388156
      stderr: 5.312226195482199
      samples: 301
    yy:
      mean: -291.04086821557604
      stderr: 14.416720515216548
      samples: 301
    yz:
      mean: -0.3334588514877118
      stderr: 4.231237533782033
      samples: 301
    zz:
      mean: -225.39431526884002
      stderr: 9.330710628469467
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.016100697210506814
      stderr: 0.0009680448887561466
      samples: 301
    xy:
      mean: -0.000946852260974754
      stderr: 0.0001825950545832624
      samples: 301
    xz:
      mean: 0.00013037715536108436
      stderr: 0.00014656088682387603
      samples: 301
    yy:
      mean: -0.015272595725107614
      stderr: 0.0005085659642937332
      samples: 301
    yz:
      mean: -0.00011853536026980687
      stderr: 0.0001555773538170507
      samples: 301
    zz:
      mean: -0.012207246922831679
      stderr: 0.0004479767304775894
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6220359639870746
      stderr: 0.08937337808341198
      samples: 301
    xy:
      mean: 3.5691679902794116
      stderr: 0.04793432053522968
      samples: 301
    xz:
      mean: -0.00030961965649257847
      stderr: 0.05314007568021951
      samples: 301
    yy:
      mean: 0.32746045975972154
      stderr: 0.09279420427203813
      samples: 301
    yz:
      mean: 0.04075978129167903
      stderr: 0.054320394827451594
      samples: 301
    zz:
      mean: 0.2983187415396325
      stderr: 0.09213866263474912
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
      mean: 1.300000000000007
      stderr: 3.9741228851926985e-15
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
      mean: -288.7369068044244
      stderr: 10.949888272514924
      samples: 301
    xy:
      mean: 160.0150508472381
      stderr: 6.331780819891571
      samples: 301
    xz:
      mean: 0.6394836202376842
      stderr: 5.308872943300736
      samples: 301
    yy:
      mean: -290.72868035154164
      stderr: 14.43397540010397
      samples: 301
    yz:
      mean: -0.29281760555630426
      stderr: 4.295342480157186
      samples: 301
    zz:
      mean: -225.1082037742231
      stderr: 9.340841887910043
      samples: 301
run:
  dt: 1.3903102610692511e-05
  events: 301
  final_strain: 7.000007128808349
  output: results/point-0044.h5
  particle_steps_per_second: 1582043.973827887
  particles: 500
  seed: 1
  status: complete
  steps: 491025
  wall_seconds: 155.186900024

