coordination:
  Z:
    mean: 3.016571428571428
    stderr: 0.023934798593003483
    samples: 301
  Z_frictionless:
    mean: 2.9500730897009957
    stderr: 0.018910082990103726
    samples: 301
  Z_s0:
    mean: 2.6316830964181324
    stderr: 0.0168976915469037
    samples: 301
  Z_s0_s0:
    mean: 1.6789753644500107
    stderr: 0.012237552760078945
    samples: 301
  Z_s0_s1:
    mean: 0.9527077319681206
    stderr: 0.011483812136508275
    samples: 301
  Z_s1:
    mean: 4.067833589527447
    stderr: 0.03230933642075867
    samples: 301
  Z_s1_s0:
    mean: 2.602171864927853
    stderr: 0.03136623314897036
    samples: 301
  Z_s1_s1:
    mean: 1.465661724599593
    stderr: 0.022902846609538424
    samples: 301
  Z_sliding:
    mean: 0.0004916943521594685
    stderr: 0.0004191391080440419
    samples: 301
  Z_sticking:
    mean: 0.06600664451827236
    stderr: 0.015724178253180253
    samples: 301
  Z_within_gap_min:
    mean: 4.138166112956813
    stderr: 0.021035377660184706
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 754.1428571428571
    stderr: 5.983699648250871
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.016571428571428
    stderr: 0.023934798593003483
    samples: 301
  Z_frictionless:
    mean: 2.9500730897009957
    stderr: 0.018910082990103726
    samples: 301
  Z_s0:
    mean: 2.6316830964181324
    stderr: 0.0168976915469037
    samples: 301
  Z_s0_s0:
    mean: 1.6789753644500107
    stderr: 0.012237552760078945
    samples: 301
  Z_s0_s1:
    mean: 0.9527077319681206
    stderr: 0.011483812136508275
    samples: 301
  Z_s1:
    mean: 4.067833589527447
    stderr: 0.03230933642075867
    samples: 301
  Z_s1_s0:
    mean: 2.602171864927853
    stderr: 0.03136623314897036
    samples: 301
  Z_s1_s1:
    mean: 1.465661724599593
    stderr: 0.022902846609538424
    samples: 301
  Z_sliding:
    mean: 0.0004916943521594685
    stderr: 0.0004191391080440419
    samples: 301
  Z_sticking:
    mean: 0.06600664451827236
    stderr: 0.015724178253180253
    samples: 301
  Z_within_gap_min:
    mean: 4.138166112956813
    stderr: 0.021035377660184706
    samples: 301
  Z_without_rattlers:
    mean: 3.460931664989976
    stderr: 0.02073728623266742
    samples: 301
  contacts:
    mean: 754.1428571428571
    stderr: 5.983699648250871
    samples: 301
  rattler_fraction:
    mean: 0.20325581395348835
    stderr: 0.0032957437979991
    samples: 301
force_distribution:
  contacts:
    mean: 753.3934426229508
    stderr: 5.093662545621779
    samples: 61
  fraction_frictionless:
    mean: 0.9783747187759005
    stderr: 0.005538742162118658
    samples: 61
  fraction_sliding:
    mean: 0.00016124854851413438
    stderr: 0.00012760291827806417
    samples: 61
  fraction_sticking:
    mean: 0.021464032675585373
    stderr: 0.005429004480387999
    samples: 61
  mean_normal_force:
    mean: 73.7515621665449
    stderr: 3.9925351010919097
    samples: 61
  mean_tangential_force:
    mean: 1.5614395338345763
    stderr: 0.5760216909587311
    samples: 61
  outside_fraction:
    mean: 0.005834302542405038
    stderr: 0.0006268995820642103
    samples: 61
  tangential_outside_fraction:
    mean: 0.018750580839358436
    stderr: 0.00416087261808281
    samples: 57
  theta_second_moment:
    mean: 1.9438106855282016
    stderr: 0.028936440327680217
    samples: 61
  theta_second_moment_run: 2.2308265898646304
  underflow_fraction:
    mean: 0.002016405781193221
    stderr: 0.00022510456216777964
    samples: 61
force_distribution_contact:
  contacts:
    mean: 753.3934426229508
    stderr: 5.093662545621779
    samples: 61
  fraction_frictionless:
    mean: 0.9783747187759005
    stderr: 0.005538742162118658
    samples: 61
  fraction_sliding:
    mean: 0.00016124854851413438
    stderr: 0.00012760291827806417
    samples: 61
  fraction_sticking:
    mean: 0.021464032675585373
    stderr: 0.005429004480387999
    samples: 61
  mean_normal_force:
    mean: 73.72897785340443
    stderr: 3.98516630894251
    samples: 61
  mean_tangential_force:
    mean: 1.5614395338345763
    stderr: 0.5760216909587311
    samples: 61
  outside_fraction:
    mean: 0.003837991908228665
    stderr: 0.0005150314583074431
    samples: 61
  tangential_outside_fraction:
    mean: 0.018750580839358436
    stderr: 0.00416087261808281
    samples: 57
  theta_second_moment:
    mean: 1.941624375440013
    stderr: 0.02893296478459423
    samples: 61
  theta_second_moment_run: 2.228188292363484
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1034.8360655737704
    stderr: 4.272958760091115
    samples: 61
  fraction_frictionless:
    mean: 0.9841730547819936
    stderr: 0.0040998088156791864
    samples: 61
  fraction_sliding:
    mean: 0.00011950790171562455
    stderr: 9.473439831066408e-05
    samples: 61
  fraction_sticking:
    mean: 0.01570743731629113
    stderr: 0.004017806720260756
    samples: 61
  mean_normal_force:
    mean: 53.737327578669976
    stderr: 2.9842932795114745
    samples: 61
  mean_tangential_force:
    mean: 1.146372392206905
    stderr: 0.42734935667926244
    samples: 61
  outside_fraction:
    mean: 0.18647040270623974
    stderr: 0.002531899382057887
    samples: 61
  tangential_outside_fraction:
    mean: 0.014747767897963126
    stderr: 0.0038206142999671925
    samples: 57
  theta_second_moment:
    mean: 2.751403743759139
    stderr: 0.04131526388796939
    samples: 61
  theta_second_moment_run: 3.1380934892181123
  underflow_fraction:
    mean: 0.17690772113143882
    stderr: 0.0023156909932845375
    samples: 61
mobilization:
  contacts:
    mean: 753.3934426229508
    stderr: 5.093662545621779
    samples: 61
  frictional_fraction:
    mean: 0.02162528122409951
    stderr: 0.005538742162118658
    samples: 61
  mobilized_fraction:
    mean: 0.00016124854851413438
    stderr: 0.00012760291827806417
    samples: 61
  sliding_fraction:
    mean: 0.00016124854851413438
    stderr: 0.00012760291827806417
    samples: 61
  sticking_fraction:
    mean: 0.021464032675585373
    stderr: 0.005429004480387999
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 6.44588e-05)
  contact_stiffness: 538164.1091369564
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 538164 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000132042 d_s (1.32042 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 261 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.51816e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.56"
rheology:
  N1:
    mean: -3.105850743248423
    stderr: 0.6819571589798908
    samples: 301
  N2:
    mean: -6.5002171663149495
    stderr: 0.8153937499358169
    samples: 301
  eta_s:
    mean: 26.01752331821172
    stderr: 1.2350839832730172
    samples: 301
  eta_s_contact:
    mean: 17.576547804750724
    stderr: 1.0985328344203116
    samples: 301
  eta_s_kinetic:
    mean: 0.0005329284765194771
    stderr: 3.577369852415112e-05
    samples: 301
  eta_s_lubrication:
    mean: 6.0404425849844525
    stderr: 0.0447585919014035
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3999999999999937
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.0009883096030905611
    stderr: 6.907923876064268e-05
    samples: 301
  mean_overlap:
    mean: 0.00013737125063130126
    stderr: 7.567233061747339e-06
    samples: 301
  particle_pressure:
    mean: 32.05512027785511
    stderr: 1.8221974016015428
    samples: 301
  shear_stress:
    mean: 26.01752331821172
    stderr: 1.2350839832730172
    samples: 301
  stress_contact:
    xx:
      mean: -35.49603584995963
      stderr: 1.8312717826420957
      samples: 301
    xy:
      mean: 17.576547804750724
      stderr: 1.0985328344203116
      samples: 301
    xz:
      mean: -0.014371934542317681
      stderr: 0.46484075047396
      samples: 301
    yy:
      mean: -33.44873804142855
      stderr: 2.1813034983618764
      samples: 301
    yz:
      mean: 0.3232878330122514
      stderr: 0.16789588811908288
      samples: 301
    zz:
      mean: -27.19523545843163
      stderr: 1.4744865379226797
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.004166005881348843
      stderr: 0.00023071578739357326
      samples: 301
    xy:
      mean: 0.0005329284765194771
      stderr: 3.577369852415112e-05
      samples: 301
    xz:
      mean: -1.6205212214279124e-05
      stderr: 4.707209652282701e-05
      samples: 301
    yy:
      mean: -0.004305700831243647
      stderr: 0.00020769753453420145
      samples: 301
    yz:
      mean: -1.0720485134331564e-05
      stderr: 3.184785070594965e-05
      samples: 301
    zz:
      mean: -0.0030751946818925384
      stderr: 0.00012850358471284276
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.792224639618095
      stderr: 0.11445822460918043
      samples: 301
    xy:
      mean: 6.0404425849844525
      stderr: 0.0447585919014035
      samples: 301
    xz:
      mean: 0.016596375480538526
      stderr: 0.03563951644774119
      samples: 301
    yy:
      mean: 0.26646799004915855
      stderr: 0.08279340934666296
      samples: 301
    yz:
      mean: -0.0033146062394225203
      stderr: 0.040385566528337406
      samples: 301
    zz:
      mean: 0.5119520672178242
      stderr: 0.05717267122117619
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
      mean: 1.3999999999999937
      stderr: 4.3587154224694115e-15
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
      mean: -36.292426495459054
      stderr: 1.8201012278892927
      samples: 301
    xy:
      mean: 26.01752331821172
      stderr: 1.2350839832730172
      samples: 301
    xz:
      mean: 0.0022082357260066517
      stderr: 0.4737779953028983
      samples: 301
    yy:
      mean: -33.18657575221063
      stderr: 2.2077647654977284
      samples: 301
    yz:
      mean: 0.3199625062876946
      stderr: 0.16983205387791767
      samples: 301
    zz:
      mean: -26.686358585895697
      stderr: 1.4819017597764166
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0064.h5
  particle_steps_per_second: 2137204.190197751
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 76.748866932

