coordination:
  Z:
    mean: 3.004185430463576
    stderr: 0.02629194394245379
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.5797958962110523
    stderr: 0.03104392119273293
    samples: 151
  Z_s0_s0:
    mean: 1.555965693192921
    stderr: 0.015253863581645875
    samples: 151
  Z_s0_s1:
    mean: 1.0238302030181303
    stderr: 0.004893860431075871
    samples: 151
  Z_s1:
    mean: 4.163338934466739
    stderr: 0.023472303202875286
    samples: 151
  Z_s1_s0:
    mean: 2.7964317485420596
    stderr: 0.013366812819207251
    samples: 151
  Z_s1_s1:
    mean: 1.366907185924681
    stderr: 0.01916691064106121
    samples: 151
  Z_sliding:
    mean: 0.0317615894039735
    stderr: 0.0008848845279188949
    samples: 151
  Z_sticking:
    mean: 2.972423841059603
    stderr: 0.025438042584276264
    samples: 151
  Z_within_gap_min:
    mean: 3.7434966887417227
    stderr: 0.023863225375375344
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 751.0463576158941
    stderr: 6.572985985613464
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.004185430463576
    stderr: 0.02629194394245379
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.5797958962110523
    stderr: 0.03104392119273293
    samples: 151
  Z_s0_s0:
    mean: 1.555965693192921
    stderr: 0.015253863581645875
    samples: 151
  Z_s0_s1:
    mean: 1.0238302030181303
    stderr: 0.004893860431075871
    samples: 151
  Z_s1:
    mean: 4.163338934466739
    stderr: 0.023472303202875286
    samples: 151
  Z_s1_s0:
    mean: 2.7964317485420596
    stderr: 0.013366812819207251
    samples: 151
  Z_s1_s1:
    mean: 1.366907185924681
    stderr: 0.01916691064106121
    samples: 151
  Z_sliding:
    mean: 0.0317615894039735
    stderr: 0.0008848845279188949
    samples: 151
  Z_sticking:
    mean: 2.972423841059603
    stderr: 0.025438042584276264
    samples: 151
  Z_within_gap_min:
    mean: 3.7434966887417227
    stderr: 0.023863225375375344
    samples: 151
  Z_without_rattlers:
    mean: 3.4880090464998883
    stderr: 0.008833332685489024
    samples: 151
  contacts:
    mean: 751.0463576158941
    stderr: 6.572985985613464
    samples: 151
  rattler_fraction:
    mean: 0.17811920529801323
    stderr: 0.0028470200752751126
    samples: 151
force_distribution:
  contacts:
    mean: 748.741935483871
    stderr: 4.828893268411586
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.01159404963689944
    stderr: 0.0006688153822586584
    samples: 31
  fraction_sticking:
    mean: 0.9884059503631006
    stderr: 0.0006688153822586575
    samples: 31
  mean_normal_force:
    mean: 1348.8573506023038
    stderr: 82.02173966546258
    samples: 31
  mean_tangential_force:
    mean: 553.4108540443076
    stderr: 32.783015993465156
    samples: 31
  outside_fraction:
    mean: 0.0013495453739992996
    stderr: 0.00024771340695266465
    samples: 31
  tangential_outside_fraction:
    mean: 0.0004913302064935396
    stderr: 0.0003264417430697083
    samples: 31
  theta_second_moment:
    mean: 1.7549302873499717
    stderr: 0.020585688433414455
    samples: 31
  theta_second_moment_run: 1.9346424774813242
  underflow_fraction:
    mean: 0.0008638716977335424
    stderr: 0.0002146090210217813
    samples: 31
force_distribution_contact:
  contacts:
    mean: 748.741935483871
    stderr: 4.828893268411586
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.01159404963689944
    stderr: 0.0006688153822586584
    samples: 31
  fraction_sticking:
    mean: 0.9884059503631006
    stderr: 0.0006688153822586575
    samples: 31
  mean_normal_force:
    mean: 1348.8812359693177
    stderr: 81.95576187997823
    samples: 31
  mean_tangential_force:
    mean: 553.4108540443076
    stderr: 32.783015993465156
    samples: 31
  outside_fraction:
    mean: 0.00048567367626575726
    stderr: 0.0002520483310169149
    samples: 31
  tangential_outside_fraction:
    mean: 0.0004913302064935396
    stderr: 0.0003264417430697083
    samples: 31
  theta_second_moment:
    mean: 1.754627766292256
    stderr: 0.020553850167735595
    samples: 31
  theta_second_moment_run: 1.9341323032140305
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 935.9032258064516
    stderr: 3.0176380561766067
    samples: 31
  fraction_frictionless:
    mean: 0.20013076346595396
    stderr: 0.0040505111539779195
    samples: 31
  fraction_sliding:
    mean: 0.009265070466964767
    stderr: 0.0005275444108514527
    samples: 31
  fraction_sticking:
    mean: 0.7906041660670814
    stderr: 0.0041217799917976075
    samples: 31
  mean_normal_force:
    mean: 1083.4611388634842
    stderr: 69.22789847741895
    samples: 31
  mean_tangential_force:
    mean: 444.43084275213
    stderr: 27.593740323321175
    samples: 31
  outside_fraction:
    mean: 0.11735185813895355
    stderr: 0.002567811765414302
    samples: 31
  tangential_outside_fraction:
    mean: 0.002260747753815192
    stderr: 0.0006567622355756843
    samples: 31
  theta_second_moment:
    mean: 2.2006523772063247
    stderr: 0.036373605352109324
    samples: 31
  theta_second_moment_run: 2.4212301618849006
  underflow_fraction:
    mean: 0.114929651555459
    stderr: 0.002379845964530778
    samples: 31
mobilization:
  contacts:
    mean: 748.741935483871
    stderr: 4.828893268411586
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.01159404963689944
    stderr: 0.0006688153822586584
    samples: 31
  sliding_fraction:
    mean: 0.01159404963689944
    stderr: 0.0006688153822586584
    samples: 31
  sticking_fraction:
    mean: 0.9884059503631006
    stderr: 0.0006688153822586575
    samples: 31
physics:
  box: 8.98283 x 8.98283 x 8.98283 (Lees-Edwards offset 1.18451e-05)
  contact_stiffness: 14316189.04764391
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.43162e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.28318e-05 d_s"
  contact_time: 2.12418e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 310 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.41491e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.53"
rheology:
  N1:
    mean: -22.52279222342359
    stderr: 15.537372530422415
    samples: 151
  N2:
    mean: -126.94563082445062
    stderr: 11.191145149096604
    samples: 151
  eta_s:
    mean: 307.9673240138203
    stderr: 13.595459136140589
    samples: 151
  eta_s_contact:
    mean: 301.81018517802676
    stderr: 13.640802748074469
    samples: 151
  eta_s_kinetic:
    mean: -0.00017805452990585094
    stderr: 1.606526274874313e-05
    samples: 151
  eta_s_lubrication:
    mean: 3.8323168903233995
    stderr: 0.12274110529613898
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.324999999999997
    stderr: 1.666567661532422e-15
    samples: 151
  max_overlap:
    mean: 0.0005556187871920116
    stderr: 3.1766594421393753e-05
    samples: 151
  mean_overlap:
    mean: 9.711708358459141e-05
    stderr: 4.375743597855173e-06
    samples: 151
  particle_pressure:
    mean: 565.8691655282705
    stderr: 27.452141073451866
    samples: 151
  shear_stress:
    mean: 307.9673240138203
    stderr: 13.595459136140589
    samples: 151
  stress_contact:
    xx:
      mean: -622.458837130629
      stderr: 29.40897058259491
      samples: 151
    xy:
      mean: 301.81018517802676
      stderr: 13.640802748074469
      samples: 151
    xz:
      mean: -5.100793643791401
      stderr: 7.694979285864852
      samples: 151
    yy:
      mean: -600.9602656517205
      stderr: 30.329737766491686
      samples: 151
    yz:
      mean: -2.9668678749678783
      stderr: 6.108490531820454
      samples: 151
    zz:
      mean: -474.1971956151887
      stderr: 22.26314311667919
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0015633621044075087
      stderr: 5.863460588458785e-05
      samples: 151
    xy:
      mean: -0.00017805452990585094
      stderr: 1.606526274874313e-05
      samples: 151
    xz:
      mean: 1.4752850147662124e-05
      stderr: 1.852723981461112e-05
      samples: 151
    yy:
      mean: -0.001529869574824951
      stderr: 6.336047670549786e-05
      samples: 151
    yz:
      mean: 6.366655870930351e-07
      stderr: 1.535776173436801e-05
      samples: 151
    zz:
      mean: -0.001290810884772759
      stderr: 5.0177800444452756e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.739170125969464
      stderr: 0.14366787891482963
      samples: 151
    xy:
      mean: 3.8323168903233995
      stderr: 0.12274110529613898
      samples: 151
    xz:
      mean: -0.11536757898846026
      stderr: 0.10150002113609934
      samples: 151
    yy:
      mean: 0.28501712601536344
      stderr: 0.15463897037405885
      samples: 151
    yz:
      mean: -0.02871787684048162
      stderr: 0.09979837395542637
      samples: 151
    zz:
      mean: 0.46733885524425145
      stderr: 0.15179497321605478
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
      mean: 1.324999999999997
      stderr: 1.666567661532422e-15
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
      mean: -623.199570618703
      stderr: 29.389961308735096
      samples: 151
    xy:
      mean: 307.9673240138203
      stderr: 13.595459136140589
      samples: 151
    xz:
      mean: -5.21614646992972
      stderr: 7.713523930580471
      samples: 151
    yy:
      mean: -600.6767783952802
      stderr: 30.31647010381289
      samples: 151
    yz:
      mean: -2.99558511514277
      stderr: 6.110326233925001
      samples: 151
    zz:
      mean: -473.7311475708288
      stderr: 22.26924123361279
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0000.h5
  particle_steps_per_second: 2255181.410071525
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 664.994617862

