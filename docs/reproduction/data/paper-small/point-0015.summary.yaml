coordination:
  Z:
    mean: 4.845674418604655
    stderr: 0.02230423333101363
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.271463064829439
    stderr: 0.019411291952429098
    samples: 301
  Z_s0_s0:
    mean: 2.710509594611769
    stderr: 0.012631716052883902
    samples: 301
  Z_s0_s1:
    mean: 1.5609534702176715
    stderr: 0.009807017451276058
    samples: 301
  Z_s1:
    mean: 6.414042743095157
    stderr: 0.035034666116429546
    samples: 301
  Z_s1_s0:
    mean: 4.263499776863195
    stderr: 0.02678633124751519
    samples: 301
  Z_s1_s1:
    mean: 2.1505429662319617
    stderr: 0.038842110221161366
    samples: 301
  Z_sliding:
    mean: 3.2443720930232574
    stderr: 0.01891964146964492
    samples: 301
  Z_sticking:
    mean: 1.601302325581396
    stderr: 0.03322436440928474
    samples: 301
  Z_within_gap_min:
    mean: 5.553714285714283
    stderr: 0.012220436151094962
    samples: 301
  Z_without_rattlers:
    mean: 0.8350075216316295
    stderr: 0.22913892893146298
    samples: 301
  contacts:
    mean: 1211.4186046511627
    stderr: 5.576058332753415
    samples: 301
  rattler_fraction:
    mean: 0.8737275747508308
    stderr: 0.03510745387773931
    samples: 301
coordination_frictional:
  Z:
    mean: 4.845674418604655
    stderr: 0.02230423333101363
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.271463064829439
    stderr: 0.019411291952429098
    samples: 301
  Z_s0_s0:
    mean: 2.710509594611769
    stderr: 0.012631716052883902
    samples: 301
  Z_s0_s1:
    mean: 1.5609534702176715
    stderr: 0.009807017451276058
    samples: 301
  Z_s1:
    mean: 6.414042743095157
    stderr: 0.035034666116429546
    samples: 301
  Z_s1_s0:
    mean: 4.263499776863195
    stderr: 0.02678633124751519
    samples: 301
  Z_s1_s1:
    mean: 2.1505429662319617
    stderr: 0.038842110221161366
    samples: 301
  Z_sliding:
    mean: 3.2443720930232574
    stderr: 0.01891964146964492
    samples: 301
  Z_sticking:
    mean: 1.601302325581396
    stderr: 0.03322436440928474
    samples: 301
  Z_within_gap_min:
    mean: 5.553714285714283
    stderr: 0.012220436151094962
    samples: 301
  Z_without_rattlers:
    mean: 5.053153264180548
    stderr: 0.019711898776237254
    samples: 301
  contacts:
    mean: 1211.4186046511627
    stderr: 5.576058332753415
    samples: 301
  rattler_fraction:
    mean: 0.05025249169435219
    stderr: 0.0014371587088105335
    samples: 301
force_distribution:
  contacts:
    mean: 1210.2622950819673
    stderr: 6.404997265171531
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.6713647394617599
    stderr: 0.006122543904354196
    samples: 61
  fraction_sticking:
    mean: 0.3286352605382398
    stderr: 0.006122543904354198
    samples: 61
  mean_normal_force:
    mean: 5295.953651000646
    stderr: 693.0359043746894
    samples: 61
  mean_tangential_force:
    mean: 423.2767673159421
    stderr: 53.44137640018427
    samples: 61
  outside_fraction:
    mean: 0.0006167979547609676
    stderr: 0.0001079836926043715
    samples: 61
  tangential_outside_fraction:
    mean: 0.0006025032354319159
    stderr: 0.00011804054121906829
    samples: 61
  theta_second_moment:
    mean: 1.7440940778995093
    stderr: 0.010249894169444428
    samples: 61
  theta_second_moment_run: 3.3929569762858685
  underflow_fraction:
    mean: 0.00015144918916284615
    stderr: 5.444369074764982e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1210.2622950819673
    stderr: 6.404997265171531
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.6713647394617599
    stderr: 0.006122543904354196
    samples: 61
  fraction_sticking:
    mean: 0.3286352605382398
    stderr: 0.006122543904354198
    samples: 61
  mean_normal_force:
    mean: 5296.256867590256
    stderr: 693.0683548651682
    samples: 61
  mean_tangential_force:
    mean: 423.2767673159421
    stderr: 53.44137640018427
    samples: 61
  outside_fraction:
    mean: 0.00046534876559812155
    stderr: 9.086518862195556e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0006025032354319159
    stderr: 0.00011804054121906829
    samples: 61
  theta_second_moment:
    mean: 1.7441059208133596
    stderr: 0.010253753374080155
    samples: 61
  theta_second_moment_run: 3.392928212779133
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1388.4918032786886
    stderr: 3.7273538878022614
    samples: 61
  fraction_frictionless:
    mean: 0.1286193896310256
    stderr: 0.0030675451592123088
    samples: 61
  fraction_sliding:
    mean: 0.5840891262878322
    stderr: 0.0038502804211519416
    samples: 61
  fraction_sticking:
    mean: 0.28729148408114225
    stderr: 0.006212070776606652
    samples: 61
  mean_normal_force:
    mean: 4709.910435156536
    stderr: 640.6976442134469
    samples: 61
  mean_tangential_force:
    mean: 376.20533787494753
    stderr: 49.41954260134846
    samples: 61
  outside_fraction:
    mean: 0.08010622414279989
    stderr: 0.0022439229857699303
    samples: 61
  tangential_outside_fraction:
    mean: 0.0015999113530844875
    stderr: 0.00018153247586106438
    samples: 61
  theta_second_moment:
    mean: 2.0042981742456885
    stderr: 0.015645310370642623
    samples: 61
  theta_second_moment_run: 3.892472602229501
  underflow_fraction:
    mean: 0.07859822454136674
    stderr: 0.0021758466539416213
    samples: 61
mobilization:
  contacts:
    mean: 1210.2622950819673
    stderr: 6.404997265171531
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.6713647394617599
    stderr: 0.006122543904354196
    samples: 61
  sliding_fraction:
    mean: 0.6713647394617599
    stderr: 0.006122543904354196
    samples: 61
  sticking_fraction:
    mean: 0.3286352605382398
    stderr: 0.006122543904354198
    samples: 61
physics:
  box: 8.5483 x 8.5483 x 8.5483 (Lees-Edwards offset 3.99336e-05)
  contact_stiffness: 31946881.128314666
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.19469e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000128056 d_s (1.28056 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 642 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.94199e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.615"
rheology:
  N1:
    mean: -79.29461013603968
    stderr: 35.89670359336561
    samples: 301
  N2:
    mean: -237.92987722247304
    stderr: 41.47521287956177
    samples: 301
  eta_s:
    mean: 1262.8225218676298
    stderr: 129.6295065588871
    samples: 301
  eta_s_contact:
    mean: 1252.2740892838005
    stderr: 129.67415165947108
    samples: 301
  eta_s_kinetic:
    mean: -0.0017498641169293148
    stderr: 0.00022721461729538115
    samples: 301
  eta_s_lubrication:
    mean: 8.012682447946887
    stderr: 0.11902468020503232
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.537500000000008
    stderr: 4.7433079597461246e-15
    samples: 301
  max_overlap:
    mean: 0.0009306283288579449
    stderr: 9.73280994598977e-05
    samples: 301
  mean_overlap:
    mean: 0.00016126062136819787
    stderr: 1.7220335528609248e-05
    samples: 301
  particle_pressure:
    mean: 4000.666233643384
    stderr: 452.33840932561304
    samples: 301
  shear_stress:
    mean: 1262.8225218676298
    stderr: 129.6295065588871
    samples: 301
  stress_contact:
    xx:
      mean: -4132.156073287765
      stderr: 466.88265150395233
      samples: 301
    xy:
      mean: 1252.2740892838005
      stderr: 129.67415165947108
      samples: 301
    xz:
      mean: -21.21957591154724
      stderr: 32.20857303052341
      samples: 301
    yy:
      mean: -4053.8687038737175
      stderr: 455.52386802097385
      samples: 301
    yz:
      mean: 6.663497000924115
      stderr: 15.246557025856834
      samples: 301
    zz:
      mean: -3816.082099255553
      stderr: 435.87174605071624
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.027126846915418973
      stderr: 0.0007887390140703486
      samples: 301
    xy:
      mean: -0.0017498641169293148
      stderr: 0.00022721461729538115
      samples: 301
    xz:
      mean: -3.925901580529251e-05
      stderr: 0.00022273173417474993
      samples: 301
    yy:
      mean: -0.026483592769286503
      stderr: 0.0016103674411832153
      samples: 301
    yz:
      mean: -7.193476595606674e-05
      stderr: 0.00018877035993888623
      samples: 301
    zz:
      mean: -0.023487806463208496
      stderr: 0.00114811221581265
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6560660068891401
      stderr: 0.1734341939365675
      samples: 301
    xy:
      mean: 8.012682447946887
      stderr: 0.11902468020503232
      samples: 301
    xz:
      mean: -0.03097030741902396
      stderr: 0.08002431033584786
      samples: 301
    yy:
      mean: 0.350531460964185
      stderr: 0.18738091971288998
      samples: 301
    yz:
      mean: -0.009922203677158478
      stderr: 0.09650743407607243
      samples: 301
    zz:
      mean: 0.4908082789633934
      stderr: 0.17534709738072016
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
      mean: 1.537500000000008
      stderr: 4.7433079597461246e-15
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
      mean: -4132.839266141563
      stderr: 466.8863407762296
      samples: 301
    xy:
      mean: 1262.8225218676298
      stderr: 129.6295065588871
      samples: 301
    xz:
      mean: -21.250585477982064
      stderr: 32.23215313962204
      samples: 301
    yy:
      mean: -4053.544656005524
      stderr: 455.5252937950637
      samples: 301
    yz:
      mean: 6.653502862481001
      stderr: 15.255329153908264
      samples: 301
    zz:
      mean: -3815.614778783052
      stderr: 435.9267519264535
      samples: 301
run:
  dt: 5.687873759297603e-06
  events: 301
  final_strain: 7.00000467151289
  output: results/point-0015.h5
  particle_steps_per_second: 1918193.7772920101
  particles: 500
  seed: 1
  status: complete
  steps: 1206698
  wall_seconds: 314.540171667

