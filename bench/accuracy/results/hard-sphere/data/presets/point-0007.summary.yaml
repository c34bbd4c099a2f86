coordination:
  Z:
    mean: 2.9997873754152837
    stderr: 0.021784984716432344
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5679610769202834
    stderr: 0.019038519426117027
    samples: 301
  Z_s0_s0:
    mean: 1.5650382150572761
    stderr: 0.015458005867284942
    samples: 301
  Z_s0_s1:
    mean: 1.0029228618630068
    stderr: 0.008967420835889977
    samples: 301
  Z_s1:
    mean: 4.179253235483711
    stderr: 0.03305782668806198
    samples: 301
  Z_s1_s0:
    mean: 2.739326622700451
    stderr: 0.02449310467116216
    samples: 301
  Z_s1_s1:
    mean: 1.4399266127832613
    stderr: 0.025117454147898483
    samples: 301
  Z_sliding:
    mean: 0.009993355481727582
    stderr: 0.00036870950176041105
    samples: 301
  Z_sticking:
    mean: 2.989794019933554
    stderr: 0.02189502897736267
    samples: 301
  Z_within_gap_min:
    mean: 3.966817275747509
    stderr: 0.013437864078289395
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 749.9468438538206
    stderr: 5.446246179108083
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.9997873754152837
    stderr: 0.021784984716432344
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5679610769202834
    stderr: 0.019038519426117027
    samples: 301
  Z_s0_s0:
    mean: 1.5650382150572761
    stderr: 0.015458005867284942
    samples: 301
  Z_s0_s1:
    mean: 1.0029228618630068
    stderr: 0.008967420835889977
    samples: 301
  Z_s1:
    mean: 4.179253235483711
    stderr: 0.03305782668806198
    samples: 301
  Z_s1_s0:
    mean: 2.739326622700451
    stderr: 0.02449310467116216
    samples: 301
  Z_s1_s1:
    mean: 1.4399266127832613
    stderr: 0.025117454147898483
    samples: 301
  Z_sliding:
    mean: 0.009993355481727582
    stderr: 0.00036870950176041105
    samples: 301
  Z_sticking:
    mean: 2.989794019933554
    stderr: 0.02189502897736267
    samples: 301
  Z_within_gap_min:
    mean: 3.966817275747509
    stderr: 0.013437864078289395
    samples: 301
  Z_without_rattlers:
    mean: 3.5654616984077068
    stderr: 0.017965430367424484
    samples: 301
  contacts:
    mean: 749.9468438538206
    stderr: 5.446246179108083
    samples: 301
  rattler_fraction:
    mean: 0.18899667774086368
    stderr: 0.003323153059648536
    samples: 301
force_distribution:
  contacts:
    mean: 750.688524590164
    stderr: 6.02099312049511
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.003235337097258329
    stderr: 0.0002937114310900783
    samples: 61
  fraction_sticking:
    mean: 0.9967646629027418
    stderr: 0.0002937114310900767
    samples: 61
  mean_normal_force:
    mean: 3901.160440715101
    stderr: 350.40111469051277
    samples: 61
  mean_tangential_force:
    mean: 1509.9147690882612
    stderr: 94.85282027523415
    samples: 61
  outside_fraction:
    mean: 0.002775325436907536
    stderr: 0.00024437376798721135
    samples: 61
  tangential_outside_fraction:
    mean: 0.000617255497594673
    stderr: 0.00013911806758751038
    samples: 61
  theta_second_moment:
    mean: 1.7278580230362282
    stderr: 0.011700532513671475
    samples: 61
  theta_second_moment_run: 2.1628997591319066
  underflow_fraction:
    mean: 0.0021175153103756878
    stderr: 0.00022196476056140778
    samples: 61
force_distribution_contact:
  contacts:
    mean: 750.688524590164
    stderr: 6.02099312049511
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.003235337097258329
    stderr: 0.0002937114310900783
    samples: 61
  fraction_sticking:
    mean: 0.9967646629027418
    stderr: 0.0002937114310900767
    samples: 61
  mean_normal_force:
    mean: 3900.7984028632404
    stderr: 350.3037633644089
    samples: 61
  mean_tangential_force:
    mean: 1509.9147690882612
    stderr: 94.85282027523415
    samples: 61
  outside_fraction:
    mean: 0.0006359230202261734
    stderr: 0.00013983587405069637
    samples: 61
  tangential_outside_fraction:
    mean: 0.000617255497594673
    stderr: 0.00013911806758751038
    samples: 61
  theta_second_moment:
    mean: 1.7275398438017908
    stderr: 0.011702363369791092
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 994.2459016393443
    stderr: 4.487731153167605
    samples: 61
  fraction_frictionless:
    mean: 0.24509253776061715
    stderr: 0.0031103034456205973
    samples: 61
  fraction_sliding:
    mean: 0.002431000268026262
    stderr: 0.0002147861395960129
    samples: 61
  fraction_sticking:
    mean: 0.7524764619713566
    stderr: 0.0031513128135220807
    samples: 61
  mean_normal_force:
    mean: 2974.7597463693482
    stderr: 278.92944755037826
    samples: 61
  mean_tangential_force:
    mean: 1150.5849079415405
    stderr: 75.66237606591271
    samples: 61
  outside_fraction:
    mean: 0.13819846406096248
    stderr: 0.002438667249279555
    samples: 61
  tangential_outside_fraction:
    mean: 0.0031908547669465166
    stderr: 0.0003249726591936304
    samples: 61
  theta_second_moment:
    mean: 2.2931253112518637
    stderr: 0.017951573354223493
    samples: 61
  theta_second_moment_run: 2.865763295664631
  underflow_fraction:
    mean: 0.13452295434257366
    stderr: 0.002346002394005134
    samples: 61
mobilization:
  contacts:
    mean: 750.688524590164
    stderr: 6.02099312049511
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.003235337097258329
    stderr: 0.0002937114310900783
    samples: 61
  sliding_fraction:
    mean: 0.003235337097258329
    stderr: 0.0002937114310900783
    samples: 61
  sticking_fraction:
    mean: 0.9967646629027418
    stderr: 0.0002937114310900767
    samples: 61
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 1.90761e-06)
  contact_stiffness: 32422140.921661694
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.24221e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 100000 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 9.8863e-05 d_s"
  contact_time: 0.00101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 678 times so far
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
    mean: 28.917146591340146
    stderr: 27.245986588709723
    samples: 301
  N2:
    mean: -333.01489609518774
    stderr: 35.15420694782711
    samples: 301
  eta_s:
    mean: 844.02191618144
    stderr: 75.64376257640339
    samples: 301
  eta_s_contact:
    mean: 837.2984525317444
    stderr: 75.62792046449519
    samples: 301
  eta_s_kinetic:
    mean: -0.007823176868006865
    stderr: 0.0008227428008185455
    samples: 301
  eta_s_lubrication:
    mean: 4.356286826563808
    stderr: 0.1237637102391518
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
    mean: 0.0007213679305911138
    stderr: 6.72840684050562e-05
    samples: 301
  mean_overlap:
    mean: 0.00012875542397474554
    stderr: 1.2116728957993649e-05
    samples: 301
  particle_pressure:
    mean: 1790.6459615132837
    stderr: 183.16899358545285
    samples: 301
  shear_stress:
    mean: 844.02191618144
    stderr: 75.64376257640339
    samples: 301
  stress_contact:
    xx:
      mean: -1881.610296018249
      stderr: 195.9899005865049
      samples: 301
    xy:
      mean: 837.2984525317444
      stderr: 75.62792046449519
      samples: 301
    xz:
      mean: -1.9313496595191466
      stderr: 8.105621160140194
      samples: 301
    yy:
      mean: -1911.2314659155138
      stderr: 190.49011422252806
      samples: 301
    yz:
      mean: 2.2739554303505587
      stderr: 9.587274140832871
      samples: 301
    zz:
      mean: -1578.440786469044
      stderr: 164.21303450315688
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.049437881906087305
      stderr: 0.003263547520856226
      samples: 301
    xy:
      mean: -0.007823176868006865
      stderr: 0.0008227428008185455
      samples: 301
    xz:
      mean: 0.000289731383548603
      stderr: 0.00032736819263162487
      samples: 301
    yy:
      mean: -0.0472628397494634
      stderr: 0.003092638323017725
      samples: 301
    yz:
      mean: -0.0001993786302439292
      stderr: 0.0002536729790145499
      samples: 301
    zz:
      mean: -0.044163633088647083
      stderr: 0.0032239054799478397
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7130952506313281
      stderr: 0.21891809072371135
      samples: 301
    xy:
      mean: 4.356286826563808
      stderr: 0.1237637102391518
      samples: 301
    xz:
      mean: 5.513888485427898e-06
      stderr: 0.1245376789685056
      samples: 301
    yy:
      mean: -0.011246986863937401
      stderr: 0.20742844337223415
      samples: 301
    yz:
      mean: 0.012183906379974133
      stderr: 0.11643186456612828
      samples: 301
    zz:
      mean: 0.20987045519472275
      stderr: 0.20375460955846406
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
      mean: -1882.3728291507853
      stderr: 195.98993117722767
      samples: 301
    xy:
      mean: 844.02191618144
      stderr: 75.64376257640339
      samples: 301
    xz:
      mean: -1.9310544142471187
      stderr: 8.101479198733493
      samples: 301
    yy:
      mean: -1911.2899757421264
      stderr: 190.52086226873334
      samples: 301
    yz:
      mean: 2.28593995810029
      stderr: 9.577849273383908
      samples: 301
    zz:
      mean: -1578.2750796469388
      stderr: 164.2666317959743
      samples: 301
run:
  dt: 5.646032024239417e-06
  events: 301
  final_strain: 7.000000215017256
  output: /work/runs/hs-work/presets/point-0007.h5
  particle_steps_per_second: 2424432.0900781453
  particles: 500
  seed: 1
  status: complete
  steps: 1201298
  wall_seconds: 247.748329375

