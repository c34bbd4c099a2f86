coordination:
  Z:
    mean: 3.098338870431894
    stderr: 0.015390723903466656
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.6525788355754045
    stderr: 0.01734976207825509
    samples: 301
  Z_s0_s0:
    mean: 1.6374925113011278
    stderr: 0.024777487965901342
    samples: 301
  Z_s0_s1:
    mean: 1.0150863242742765
    stderr: 0.011513720340111427
    samples: 301
  Z_s1:
    mean: 4.315862547726484
    stderr: 0.023319964265583113
    samples: 301
  Z_s1_s0:
    mean: 2.7725492140625785
    stderr: 0.03144792272000592
    samples: 301
  Z_s1_s1:
    mean: 1.543313333663906
    stderr: 0.033081116849627966
    samples: 301
  Z_sliding:
    mean: 0.31572093023255815
    stderr: 0.003243007829100405
    samples: 301
  Z_sticking:
    mean: 2.7826179401993367
    stderr: 0.017154265712074745
    samples: 301
  Z_within_gap_min:
    mean: 4.025355481727575
    stderr: 0.011726223665975288
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 774.5847176079734
    stderr: 3.8476809758666612
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.098338870431894
    stderr: 0.015390723903466656
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.6525788355754045
    stderr: 0.01734976207825509
    samples: 301
  Z_s0_s0:
    mean: 1.6374925113011278
    stderr: 0.024777487965901342
    samples: 301
  Z_s0_s1:
    mean: 1.0150863242742765
    stderr: 0.011513720340111427
    samples: 301
  Z_s1:
    mean: 4.315862547726484
    stderr: 0.023319964265583113
    samples: 301
  Z_s1_s0:
    mean: 2.7725492140625785
    stderr: 0.03144792272000592
    samples: 301
  Z_s1_s1:
    mean: 1.543313333663906
    stderr: 0.033081116849627966
    samples: 301
  Z_sliding:
    mean: 0.31572093023255815
    stderr: 0.003243007829100405
    samples: 301
  Z_sticking:
    mean: 2.7826179401993367
    stderr: 0.017154265712074745
    samples: 301
  Z_within_gap_min:
    mean: 4.025355481727575
    stderr: 0.011726223665975288
    samples: 301
  Z_without_rattlers:
    mean: 3.6047709639111556
    stderr: 0.013004437827371864
    samples: 301
  contacts:
    mean: 774.5847176079734
    stderr: 3.8476809758666612
    samples: 301
  rattler_fraction:
    mean: 0.17971428571428566
    stderr: 0.0025021431259569836
    samples: 301
force_distribution:
  contacts:
    mean: 777.2295081967213
    stderr: 5.515738936225374
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.09982239787855018
    stderr: 0.0017427241022462368
    samples: 61
  fraction_sticking:
    mean: 0.9001776021214496
    stderr: 0.0017427241022462368
    samples: 61
  mean_normal_force:
    mean: 2089.1865349524915
    stderr: 186.72334797889283
    samples: 61
  mean_tangential_force:
    mean: 704.4437198100915
    stderr: 62.524395936556644
    samples: 61
  outside_fraction:
    mean: 0.001469438124260272
    stderr: 0.00019995656329064172
    samples: 61
  tangential_outside_fraction:
    mean: 0.000784159611009357
    stderr: 0.0002583912813325655
    samples: 61
  theta_second_moment:
    mean: 1.7420849482412748
    stderr: 0.0127231106978644
    samples: 61
  theta_second_moment_run: 2.123902522943782
  underflow_fraction:
    mean: 0.0008091126890901552
    stderr: 0.00013771128500687874
    samples: 61
force_distribution_contact:
  contacts:
    mean: 777.2295081967213
    stderr: 5.515738936225374
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.09982239787855018
    stderr: 0.0017427241022462368
    samples: 61
  fraction_sticking:
    mean: 0.9001776021214496
    stderr: 0.0017427241022462368
    samples: 61
  mean_normal_force:
    mean: 2089.2882415815166
    stderr: 186.66170089113936
    samples: 61
  mean_tangential_force:
    mean: 704.4437198100915
    stderr: 62.524395936556644
    samples: 61
  outside_fraction:
    mean: 0.0006603254351701171
    stderr: 0.00018235029451827922
    samples: 61
  tangential_outside_fraction:
    mean: 0.000784159611009357
    stderr: 0.0002583912813325655
    samples: 61
  theta_second_moment:
    mean: 1.7418775934281125
    stderr: 0.01269637201957589
    samples: 61
  theta_second_moment_run: 2.1233156809249705
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1007.3934426229508
    stderr: 3.914250439891082
    samples: 61
  fraction_frictionless:
    mean: 0.22850535673079211
    stderr: 0.003541218872440275
    samples: 61
  fraction_sliding:
    mean: 0.07687189223915074
    stderr: 0.0012391950878406313
    samples: 61
  fraction_sticking:
    mean: 0.6946227510300572
    stderr: 0.004180534791356398
    samples: 61
  mean_normal_force:
    mean: 1625.0010587420975
    stderr: 153.88240242889444
    samples: 61
  mean_tangential_force:
    mean: 547.7512626629535
    stderr: 51.510271304871445
    samples: 61
  outside_fraction:
    mean: 0.13130359928204718
    stderr: 0.0029909833941119375
    samples: 61
  tangential_outside_fraction:
    mean: 0.002894282379712148
    stderr: 0.000397887022049481
    samples: 61
  theta_second_moment:
    mean: 2.263455338454849
    stderr: 0.02288823261950831
    samples: 61
  theta_second_moment_run: 2.754387203533242
  underflow_fraction:
    mean: 0.12851913340936055
    stderr: 0.0028922940772237375
    samples: 61
mobilization:
  contacts:
    mean: 777.2295081967213
    stderr: 5.515738936225374
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.09982239787855018
    stderr: 0.0017427241022462368
    samples: 61
  sliding_fraction:
    mean: 0.09982239787855018
    stderr: 0.0017427241022462368
    samples: 61
  sticking_fraction:
    mean: 0.9001776021214496
    stderr: 0.0017427241022462368
    samples: 61
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 4.95601e-05)
  contact_stiffness: 17889765.44883022
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.78898e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000174406 d_s (1.74406 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 515 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.84329e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: -41.99357898369762
    stderr: 17.783068506081808
    samples: 301
  N2:
    mean: -136.09689735187996
    stderr: 13.278952955986632
    samples: 301
  eta_s:
    mean: 426.6582879532431
    stderr: 23.506119931122722
    samples: 301
  eta_s_contact:
    mean: 419.78214533134826
    stderr: 23.541689144707355
    samples: 301
  eta_s_kinetic:
    mean: -0.0026894172339616777
    stderr: 0.0002400256459514653
    samples: 301
  eta_s_lubrication:
    mean: 4.503832039128731
    stderr: 0.07327700900302436
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3750000000000002
    stderr: 0
    samples: 301
  max_overlap:
    mean: 0.000613407536989943
    stderr: 4.934021848501984e-05
    samples: 301
  mean_overlap:
    mean: 0.00010990688282053715
    stderr: 6.870128406788379e-06
    samples: 301
  particle_pressure:
    mean: 864.0129447701536
    stderr: 57.327606719914534
    samples: 301
  shear_stress:
    mean: 426.6582879532431
    stderr: 23.506119931122722
    samples: 301
  stress_contact:
    xx:
      mean: -936.7696479562948
      stderr: 63.83807086538656
      samples: 301
    xy:
      mean: 419.78214533134826
      stderr: 23.541689144707355
      samples: 301
    xz:
      mean: -8.056757044032118
      stderr: 9.993940958232333
      samples: 301
    yy:
      mean: -895.6970267524255
      stderr: 57.5201436374195
      samples: 301
    yz:
      mean: 9.91105723596229
      stderr: 8.630489403326314
      samples: 301
    zz:
      mean: -759.7636399397519
      stderr: 51.756606411992365
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.02487827846336349
      stderr: 0.001185888217207238
      samples: 301
    xy:
      mean: -0.0026894172339616777
      stderr: 0.0002400256459514653
      samples: 301
    xz:
      mean: 0.00028441336856193804
      stderr: 0.00015031931570071622
      samples: 301
    yy:
      mean: -0.024130492160951665
      stderr: 0.0014087996652412886
      samples: 301
    yz:
      mean: -0.0003308929494290845
      stderr: 0.00020501119289816514
      samples: 301
    zz:
      mean: -0.020547194231418316
      stderr: 0.001118724881242644
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5797703084871211
      stderr: 0.13151147045558084
      samples: 301
    xy:
      mean: 4.503832039128731
      stderr: 0.07327700900302436
      samples: 301
    xz:
      mean: 0.048842592186617385
      stderr: 0.08087644917505697
      samples: 301
    yy:
      mean: 0.34043968503870026
      stderr: 0.13785557638770526
      samples: 301
    yz:
      mean: 0.013465050469548365
      stderr: 0.06968472477276834
      samples: 301
    zz:
      mean: 0.5003669263157513
      stderr: 0.1211920529191054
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
      mean: 1.3750000000000002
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
  stress_total:
    xx:
      mean: -937.374296543245
      stderr: 63.83711134150678
      samples: 301
    xy:
      mean: 426.6582879532431
      stderr: 23.506119931122722
      samples: 301
    xz:
      mean: -8.00763003847694
      stderr: 10.05700265432919
      samples: 301
    yy:
      mean: -895.3807175595485
      stderr: 57.49491559695544
      samples: 301
    yz:
      mean: 9.92419139348241
      stderr: 8.667891035016657
      samples: 301
    zz:
      mean: -759.2838202076674
      stderr: 51.71900371906145
      samples: 301
run:
  dt: 7.600844686581567e-06
  events: 301
  final_strain: 7.000005585770064
  output: results/point-0037.h5
  particle_steps_per_second: 1309498.1574053073
  particles: 500
  seed: 1
  status: complete
  steps: 891080
  wall_seconds: 340.237210324

