coordination:
  Z:
    mean: 3.360491694352159
    stderr: 0.04124296869163146
    samples: 301
  Z_frictionless:
    mean: 0.09009966777408626
    stderr: 0.010538870652386729
    samples: 301
  Z_s0:
    mean: 2.906994898607556
    stderr: 0.041041638125581315
    samples: 301
  Z_s0_s0:
    mean: 1.8191819617667888
    stderr: 0.03307430161864326
    samples: 301
  Z_s0_s1:
    mean: 1.0878129368407676
    stderr: 0.013138747570881662
    samples: 301
  Z_s1:
    mean: 4.59914712153518
    stderr: 0.04364279943002692
    samples: 301
  Z_s1_s0:
    mean: 2.9711905588337384
    stderr: 0.03588642993240795
    samples: 301
  Z_s1_s1:
    mean: 1.6279565627014425
    stderr: 0.04250673420356042
    samples: 301
  Z_sliding:
    mean: 0.9233887043189365
    stderr: 0.004687888389769554
    samples: 301
  Z_sticking:
    mean: 2.3470033222591367
    stderr: 0.053426890428571974
    samples: 301
  Z_within_gap_min:
    mean: 4.253142857142856
    stderr: 0.026108142492953988
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 840.1229235880398
    stderr: 10.310742172907846
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.360491694352159
    stderr: 0.04124296869163146
    samples: 301
  Z_frictionless:
    mean: 0.09009966777408626
    stderr: 0.010538870652386729
    samples: 301
  Z_s0:
    mean: 2.906994898607556
    stderr: 0.041041638125581315
    samples: 301
  Z_s0_s0:
    mean: 1.8191819617667888
    stderr: 0.03307430161864326
    samples: 301
  Z_s0_s1:
    mean: 1.0878129368407676
    stderr: 0.013138747570881662
    samples: 301
  Z_s1:
    mean: 4.59914712153518
    stderr: 0.04364279943002692
    samples: 301
  Z_s1_s0:
    mean: 2.9711905588337384
    stderr: 0.03588642993240795
    samples: 301
  Z_s1_s1:
    mean: 1.6279565627014425
    stderr: 0.04250673420356042
    samples: 301
  Z_sliding:
    mean: 0.9233887043189365
    stderr: 0.004687888389769554
    samples: 301
  Z_sticking:
    mean: 2.3470033222591367
    stderr: 0.053426890428571974
    samples: 301
  Z_within_gap_min:
    mean: 4.253142857142856
    stderr: 0.026108142492953988
    samples: 301
  Z_without_rattlers:
    mean: 3.7869084007308578
    stderr: 0.030470703367943747
    samples: 301
  contacts:
    mean: 840.1229235880398
    stderr: 10.310742172907846
    samples: 301
  rattler_fraction:
    mean: 0.15170099667774106
    stderr: 0.006080245648056927
    samples: 301
force_distribution:
  contacts:
    mean: 841.2786885245902
    stderr: 7.33892811652109
    samples: 61
  fraction_frictionless:
    mean: 0.02618679892028098
    stderr: 0.0013810613541859137
    samples: 61
  fraction_sliding:
    mean: 0.27399624514828647
    stderr: 0.002940311548538099
    samples: 61
  fraction_sticking:
    mean: 0.6998169559314326
    stderr: 0.005890663099052732
    samples: 61
  mean_normal_force:
    mean: 1079.1883462293713
    stderr: 105.84547654576781
    samples: 61
  mean_tangential_force:
    mean: 288.7979836355256
    stderr: 27.732527396287413
    samples: 61
  outside_fraction:
    mean: 0.0014318701925809191
    stderr: 0.0002554955729313786
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007129802529147251
    stderr: 0.00022584102664597883
    samples: 61
  theta_second_moment:
    mean: 1.823170590296699
    stderr: 0.011663911822055624
    samples: 61
  theta_second_moment_run: 2.0898039175008822
  underflow_fraction:
    mean: 0.000581447619816681
    stderr: 0.00012143600063771148
    samples: 61
force_distribution_contact:
  contacts:
    mean: 841.2786885245902
    stderr: 7.33892811652109
    samples: 61
  fraction_frictionless:
    mean: 0.02618679892028098
    stderr: 0.0013810613541859137
    samples: 61
  fraction_sliding:
    mean: 0.27399624514828647
    stderr: 0.002940311548538099
    samples: 61
  fraction_sticking:
    mean: 0.6998169559314326
    stderr: 0.005890663099052732
    samples: 61
  mean_normal_force:
    mean: 1079.1025097759475
    stderr: 105.78185626293337
    samples: 61
  mean_tangential_force:
    mean: 288.7979836355256
    stderr: 27.732527396287413
    samples: 61
  outside_fraction:
    mean: 0.000850422572764238
    stderr: 0.0002131347038724295
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007129802529147251
    stderr: 0.00022584102664597883
    samples: 61
  theta_second_moment:
    mean: 1.8231069464769563
    stderr: 0.011661908743688394
    samples: 61
  theta_second_moment_run: 2.0896081310991215
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1062.688524590164
    stderr: 5.543473223211863
    samples: 61
  fraction_frictionless:
    mean: 0.2290879046197381
    stderr: 0.003561731425323396
    samples: 61
  fraction_sliding:
    mean: 0.21667865701413366
    stderr: 0.002076859994506104
    samples: 61
  fraction_sticking:
    mean: 0.5542334383661283
    stderr: 0.004125680220530298
    samples: 61
  mean_normal_force:
    mean: 861.030161591762
    stderr: 88.21451942256569
    samples: 61
  mean_tangential_force:
    mean: 230.33030540007348
    stderr: 23.136877576918234
    samples: 61
  outside_fraction:
    mean: 0.12721849204414415
    stderr: 0.0023436154374283057
    samples: 61
  tangential_outside_fraction:
    mean: 0.003141419559831834
    stderr: 0.0002885654157824754
    samples: 61
  theta_second_moment:
    mean: 2.30871477026673
    stderr: 0.019732039228109885
    samples: 61
  theta_second_moment_run: 2.6411879861911367
  underflow_fraction:
    mean: 0.12338105096077474
    stderr: 0.002158005133510641
    samples: 61
mobilization:
  contacts:
    mean: 841.2786885245902
    stderr: 7.33892811652109
    samples: 61
  frictional_fraction:
    mean: 0.9738132010797188
    stderr: 0.0013810613541859129
    samples: 61
  mobilized_fraction:
    mean: 0.27399624514828647
    stderr: 0.002940311548538099
    samples: 61
  sliding_fraction:
    mean: 0.27399624514828647
    stderr: 0.002940311548538099
    samples: 61
  sticking_fraction:
    mean: 0.6998169559314326
    stderr: 0.005890663099052732
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 8.69224e-05)
  contact_stiffness: 10054691.444332266
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.00547e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000102266 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 411 times so far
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
    mean: -21.727045192037753
    stderr: 6.690849410267505
    samples: 301
  N2:
    mean: -88.49110785298096
    stderr: 11.278636689945975
    samples: 301
  eta_s:
    mean: 268.03070053028364
    stderr: 33.565508354939304
    samples: 301
  eta_s_contact:
    mean: 260.4590148619093
    stderr: 33.54185831051364
    samples: 301
  eta_s_kinetic:
    mean: -0.0004914573535645898
    stderr: 0.00011308385336597257
    samples: 301
  eta_s_lubrication:
    mean: 5.172177125727781
    stderr: 0.05917201360956572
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
    mean: 0.000630396568469366
    stderr: 8.360407325659222e-05
    samples: 301
  mean_overlap:
    mean: 0.00010689107691266592
    stderr: 1.394545727960236e-05
    samples: 301
  particle_pressure:
    mean: 519.9848394990099
    stderr: 74.3767054130318
    samples: 301
  shear_stress:
    mean: 268.03070053028364
    stderr: 33.565508354939304
    samples: 301
  stress_contact:
    xx:
      mean: -563.3040383257932
      stderr: 77.36391682482397
      samples: 301
    xy:
      mean: 260.4590148619093
      stderr: 33.54185831051364
      samples: 301
    xz:
      mean: -5.727192260568137
      stderr: 4.3818037315348075
      samples: 301
    yy:
      mean: -542.5866063014873
      stderr: 76.68530926670849
      samples: 301
    yz:
      mean: -2.684271918263139
      stderr: 3.481724620394756
      samples: 301
    zz:
      mean: -454.17478255987976
      stderr: 69.4604897764209
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.014368838094682954
      stderr: 0.0004780304447708386
      samples: 301
    xy:
      mean: -0.0004914573535645898
      stderr: 0.00011308385336597257
      samples: 301
    xz:
      mean: -0.00022218293838152745
      stderr: 0.00012887855985249563
      samples: 301
    yy:
      mean: -0.01433595424466172
      stderr: 0.0003678496147053018
      samples: 301
    yz:
      mean: 0.00015202205700496366
      stderr: 0.00011808446439914359
      samples: 301
    zz:
      mean: -0.011267045090913872
      stderr: 0.0007389837460405698
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6481650808074338
      stderr: 0.11352595580635619
      samples: 301
    xy:
      mean: 5.172177125727781
      stderr: 0.05917201360956572
      samples: 301
    xz:
      mean: 0.015184108589557382
      stderr: 0.04793699374612124
      samples: 301
    yy:
      mean: 0.36141520307451036
      stderr: 0.09901338439495609
      samples: 301
    yz:
      mean: 0.01702465358355947
      stderr: 0.06332469552937163
      samples: 301
    zz:
      mean: 0.4376304052944491
      stderr: 0.08718481422094251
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
      mean: -563.9665722446954
      stderr: 77.37625852544284
      samples: 301
    xy:
      mean: 268.03070053028364
      stderr: 33.565508354939304
      samples: 301
    xz:
      mean: -5.712230334916958
      stderr: 4.394328555209305
      samples: 301
    yy:
      mean: -542.2395270526574
      stderr: 76.61819250533766
      samples: 301
    yz:
      mean: -2.667095242622575
      stderr: 3.4828829847318774
      samples: 301
    zz:
      mean: -453.7484191996763
      stderr: 69.46314525459485
      samples: 301
run:
  dt: 1.013864245935102e-05
  events: 301
  final_strain: 7.000009855761546
  output: results/point-0063.h5
  particle_steps_per_second: 1529992.6286546197
  particles: 500
  seed: 1
  status: complete
  steps: 672351
  wall_seconds: 219.72360762

