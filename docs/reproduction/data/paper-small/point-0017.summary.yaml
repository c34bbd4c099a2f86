coordination:
  Z:
    mean: 4.937102990033219
    stderr: 0.0593574966306185
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.356017283009277
    stderr: 0.05856087120001065
    samples: 301
  Z_s0_s0:
    mean: 2.7611422762013667
    stderr: 0.035415703301485385
    samples: 301
  Z_s0_s1:
    mean: 1.5948750068079087
    stderr: 0.010040137423951363
    samples: 301
  Z_s1:
    mean: 6.524247533098633
    stderr: 0.031043407076363737
    samples: 301
  Z_s1_s0:
    mean: 4.356151137997718
    stderr: 0.027423061919150737
    samples: 301
  Z_s1_s1:
    mean: 2.1680963951009065
    stderr: 0.014975743870915945
    samples: 301
  Z_sliding:
    mean: 3.1381661129568106
    stderr: 0.016429911869150132
    samples: 301
  Z_sticking:
    mean: 1.7989368770764114
    stderr: 0.08935040583695981
    samples: 301
  Z_within_gap_min:
    mean: 5.626352159468435
    stderr: 0.028547048697664862
    samples: 301
  Z_without_rattlers:
    mean: 1.9375497605535146
    stderr: 0.6824904454971278
    samples: 301
  contacts:
    mean: 1234.2757475083056
    stderr: 14.83937415765467
    samples: 301
  rattler_fraction:
    mean: 0.7053820598006646
    stderr: 0.10681991925044333
    samples: 301
coordination_frictional:
  Z:
    mean: 4.937102990033219
    stderr: 0.0593574966306185
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.356017283009277
    stderr: 0.05856087120001065
    samples: 301
  Z_s0_s0:
    mean: 2.7611422762013667
    stderr: 0.035415703301485385
    samples: 301
  Z_s0_s1:
    mean: 1.5948750068079087
    stderr: 0.010040137423951363
    samples: 301
  Z_s1:
    mean: 6.524247533098633
    stderr: 0.031043407076363737
    samples: 301
  Z_s1_s0:
    mean: 4.356151137997718
    stderr: 0.027423061919150737
    samples: 301
  Z_s1_s1:
    mean: 2.1680963951009065
    stderr: 0.014975743870915945
    samples: 301
  Z_sliding:
    mean: 3.1381661129568106
    stderr: 0.016429911869150132
    samples: 301
  Z_sticking:
    mean: 1.7989368770764114
    stderr: 0.08935040583695981
    samples: 301
  Z_within_gap_min:
    mean: 5.626352159468435
    stderr: 0.028547048697664862
    samples: 301
  Z_without_rattlers:
    mean: 5.135638559049758
    stderr: 0.051072203501122376
    samples: 301
  contacts:
    mean: 1234.2757475083056
    stderr: 14.83937415765467
    samples: 301
  rattler_fraction:
    mean: 0.047056478405315696
    stderr: 0.0024784354577526
    samples: 301
force_distribution:
  contacts:
    mean: 1235.950819672131
    stderr: 8.340370782313922
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.6348955404915606
    stderr: 0.0069043659307914985
    samples: 61
  fraction_sticking:
    mean: 0.3651044595084395
    stderr: 0.006904365930791498
    samples: 61
  mean_normal_force:
    mean: 11158.702833075942
    stderr: 1578.0649820929182
    samples: 61
  mean_tangential_force:
    mean: 872.2697298650871
    stderr: 120.00751528428988
    samples: 61
  outside_fraction:
    mean: 0.0004781140311322117
    stderr: 9.813145490166621e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004794253206694907
    stderr: 8.355913208148672e-05
    samples: 61
  theta_second_moment:
    mean: 1.7250142417243606
    stderr: 0.009498904697297339
    samples: 61
  theta_second_moment_run: 3.0675534884577615
  underflow_fraction:
    mean: 8.131458311700371e-05
    stderr: 3.179568544687256e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1235.950819672131
    stderr: 8.340370782313922
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.6348955404915606
    stderr: 0.0069043659307914985
    samples: 61
  fraction_sticking:
    mean: 0.3651044595084395
    stderr: 0.006904365930791498
    samples: 61
  mean_normal_force:
    mean: 11158.86558612886
    stderr: 1578.0662355664292
    samples: 61
  mean_tangential_force:
    mean: 872.2697298650871
    stderr: 120.00751528428988
    samples: 61
  outside_fraction:
    mean: 0.000396799448015208
    stderr: 9.845982032261553e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004794253206694907
    stderr: 8.355913208148672e-05
    samples: 61
  theta_second_moment:
    mean: 1.7250018697679983
    stderr: 0.009501266788613388
    samples: 61
  theta_second_moment_run: 3.067593474903791
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1406.5901639344263
    stderr: 3.6066796191832835
    samples: 61
  fraction_frictionless:
    mean: 0.12153886555255256
    stderr: 0.0037928759217885173
    samples: 61
  fraction_sliding:
    mean: 0.5570070912745024
    stderr: 0.004615419114723622
    samples: 61
  fraction_sticking:
    mean: 0.32145404317294496
    stderr: 0.007050120062392598
    samples: 61
  mean_normal_force:
    mean: 9961.250545121582
    stderr: 1433.0151529529269
    samples: 61
  mean_tangential_force:
    mean: 778.4151494419339
    stderr: 109.02586985729013
    samples: 61
  outside_fraction:
    mean: 0.07533388376107515
    stderr: 0.00287478277968353
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012535396428831791
    stderr: 0.000158666682054473
    samples: 61
  theta_second_moment:
    mean: 1.9659552854994033
    stderr: 0.01556699106400965
    samples: 61
  theta_second_moment_run: 3.4911412757998592
  underflow_fraction:
    mean: 0.07432682757882417
    stderr: 0.002799219326996545
    samples: 61
mobilization:
  contacts:
    mean: 1235.950819672131
    stderr: 8.340370782313922
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.6348955404915606
    stderr: 0.0069043659307914985
    samples: 61
  sliding_fraction:
    mean: 0.6348955404915606
    stderr: 0.0069043659307914985
    samples: 61
  sticking_fraction:
    mean: 0.3651044595084395
    stderr: 0.006904365930791498
    samples: 61
physics:
  box: 8.53675 x 8.53675 x 8.53675 (Lees-Edwards offset 2.50056e-05)
  contact_stiffness: 86099948.91453916
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 8.60999e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 6 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00010867 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 722 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.97794e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.6175"
rheology:
  N1:
    mean: -41.11758242295633
    stderr: 127.68471769571116
    samples: 301
  N2:
    mean: -764.6230402276575
    stderr: 139.6382736314549
    samples: 301
  eta_s:
    mean: 2781.074435755042
    stderr: 772.5911082921778
    samples: 301
  eta_s_contact:
    mean: 2770.3998813946687
    stderr: 772.523906394835
    samples: 301
  eta_s_kinetic:
    mean: -0.002485844865569719
    stderr: 0.0002722095963668629
    samples: 301
  eta_s_lubrication:
    mean: 8.133290205237246
    stderr: 0.11807608584775985
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5437499999999924
    stderr: 4.2305179100438405e-15
    samples: 301
  max_overlap:
    mean: 0.0007673786246796891
    stderr: 0.0002352866983517
    samples: 301
  mean_overlap:
    mean: 0.0001347696739400548
    stderr: 3.811769126099183e-05
    samples: 301
  particle_pressure:
    mean: 9186.985599063553
    stderr: 2688.2275573150755
    samples: 301
  shear_stress:
    mean: 2781.074435755042
    stderr: 772.5911082921778
    samples: 301
  stress_contact:
    xx:
      mean: -9468.552437880253
      stderr: 2782.862892072908
      samples: 301
    xy:
      mean: 2770.3998813946687
      stderr: 772.523906394835
      samples: 301
    xz:
      mean: -62.45656144616593
      stderr: 31.161062997253634
      samples: 301
    yy:
      mean: -9428.340888403613
      stderr: 2703.912589589716
      samples: 301
    yz:
      mean: 33.23945021114121
      stderr: 39.17114588264243
      samples: 301
    zz:
      mean: -8664.077925442913
      stderr: 2578.4595946736467
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.03544128208258324
      stderr: 0.0019478804108367606
      samples: 301
    xy:
      mean: -0.002485844865569719
      stderr: 0.0002722095963668629
      samples: 301
    xz:
      mean: 0.00037636415729057425
      stderr: 0.00023325431605989854
      samples: 301
    yy:
      mean: -0.03326453496704277
      stderr: 0.0027437550356127307
      samples: 301
    yz:
      mean: -0.0003395755926705338
      stderr: 0.00021252090007620566
      samples: 301
    zz:
      mean: -0.029514489743914653
      stderr: 0.0025381393110674084
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6837882590728299
      stderr: 0.2508664792253289
      samples: 301
    xy:
      mean: 8.133290205237246
      stderr: 0.11807608584775985
      samples: 301
    xz:
      mean: -0.027118554771901702
      stderr: 0.112595072504597
      samples: 301
    yy:
      mean: 0.22006794012024877
      stderr: 0.20934333182038217
      samples: 301
    yz:
      mean: 0.03579168214460583
      stderr: 0.1045494074391491
      samples: 301
    zz:
      mean: 0.5763951618561031
      stderr: 0.20424539570886147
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
      mean: 1.5437499999999924
      stderr: 4.2305179100438405e-15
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
      mean: -9469.271667421412
      stderr: 2782.7700003807477
      samples: 301
    xy:
      mean: 2781.074435755042
      stderr: 772.5911082921778
      samples: 301
    xz:
      mean: -62.48330363678056
      stderr: 31.159680240181856
      samples: 301
    yy:
      mean: -9428.15408499846
      stderr: 2703.891581163254
      samples: 301
    yz:
      mean: 33.27490231769315
      stderr: 39.18287943509621
      samples: 301
    zz:
      mean: -8663.5310447708
      stderr: 2578.3580492979313
      samples: 301
run:
  dt: 3.4646768544048565e-06
  events: 301
  final_strain: 7.000002929147812
  output: results/point-0017.h5
  particle_steps_per_second: 1499453.0163574326
  particles: 500
  seed: 1
  status: complete
  steps: 1928235
  wall_seconds: 642.979466167

