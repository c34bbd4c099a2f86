coordination:
  Z:
    mean: 3.4190431893687734
    stderr: 0.041955606724634144
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.9953070820398295
    stderr: 0.024626804874553876
    samples: 301
  Z_s0_s0:
    mean: 1.8967558048762792
    stderr: 0.01848727560640499
    samples: 301
  Z_s0_s1:
    mean: 1.0985512771635528
    stderr: 0.020303305776987572
    samples: 301
  Z_s1:
    mean: 4.576411960132891
    stderr: 0.05264280150606267
    samples: 301
  Z_s1_s0:
    mean: 3.0005206525511983
    stderr: 0.055455297868488386
    samples: 301
  Z_s1_s1:
    mean: 1.5758913075816927
    stderr: 0.01496767124344211
    samples: 301
  Z_sliding:
    mean: 3.4190431893687734
    stderr: 0.041955606724634144
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 4.52309634551495
    stderr: 0.03927456694858788
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 854.7607973421927
    stderr: 10.48890168115857
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.4190431893687734
    stderr: 0.041955606724634144
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.9953070820398295
    stderr: 0.024626804874553876
    samples: 301
  Z_s0_s0:
    mean: 1.8967558048762792
    stderr: 0.01848727560640499
    samples: 301
  Z_s0_s1:
    mean: 1.0985512771635528
    stderr: 0.020303305776987572
    samples: 301
  Z_s1:
    mean: 4.576411960132891
    stderr: 0.05264280150606267
    samples: 301
  Z_s1_s0:
    mean: 3.0005206525511983
    stderr: 0.055455297868488386
    samples: 301
  Z_s1_s1:
    mean: 1.5758913075816927
    stderr: 0.01496767124344211
    samples: 301
  Z_sliding:
    mean: 3.4190431893687734
    stderr: 0.041955606724634144
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 4.52309634551495
    stderr: 0.03927456694858788
    samples: 301
  Z_without_rattlers:
    mean: 3.796223756264516
    stderr: 0.03662841273456371
    samples: 301
  contacts:
    mean: 854.7607973421927
    stderr: 10.48890168115857
    samples: 301
  rattler_fraction:
    mean: 0.14708305647840536
    stderr: 0.003940330423765175
    samples: 301
force_distribution:
  contacts:
    mean: 854.8524590163935
    stderr: 6.435782765709191
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 102.62314124255268
    stderr: 1.9413002753344664
    samples: 61
  mean_tangential_force:
    mean: 0.010262045682262926
    stderr: 0.00019398872423357556
    samples: 61
  outside_fraction:
    mean: 0.0023671385606733484
    stderr: 0.0002758307925659253
    samples: 61
  tangential_outside_fraction:
    mean: 0.001200304969717257
    stderr: 0.00023227627394949128
    samples: 61
  theta_second_moment:
    mean: 1.775263968577573
    stderr: 0.011643938695520245
    samples: 61
  theta_second_moment_run: 1.8232847504639202
  underflow_fraction:
    mean: 0.0011855689539537486
    stderr: 0.00017541407642880514
    samples: 61
force_distribution_contact:
  contacts:
    mean: 854.8524590163935
    stderr: 6.435782765709191
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 102.62045682262915
    stderr: 1.9398872423357494
    samples: 61
  mean_tangential_force:
    mean: 0.010262045682262926
    stderr: 0.00019398872423357556
    samples: 61
  outside_fraction:
    mean: 0.001200304969717257
    stderr: 0.00023227627394949128
    samples: 61
  tangential_outside_fraction:
    mean: 0.001200304969717257
    stderr: 0.00023227627394949128
    samples: 61
  theta_second_moment:
    mean: 1.7748664755400565
    stderr: 0.01166225526019847
    samples: 61
  theta_second_moment_run: 1.8226897902623034
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1130.7868852459017
    stderr: 5.907475152364502
    samples: 61
  fraction_frictionless:
    mean: 0.2440932364623124
    stderr: 0.002824288415802543
    samples: 61
  fraction_sliding:
    mean: 0.7559067635376875
    stderr: 0.0028242884158025433
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 77.56649892948225
    stderr: 1.577286485150073
    samples: 61
  mean_tangential_force:
    mean: 0.0077660833332258445
    stderr: 0.0001561916313408793
    samples: 61
  outside_fraction:
    mean: 0.1643125880226715
    stderr: 0.00221011548725203
    samples: 61
  tangential_outside_fraction:
    mean: 0.004702240149058175
    stderr: 0.00043629226355873995
    samples: 61
  theta_second_moment:
    mean: 2.4067213516649604
    stderr: 0.02193058524331025
    samples: 61
  theta_second_moment_run: 2.465377957521393
  underflow_fraction:
    mean: 0.1595665932515082
    stderr: 0.0019055314287054685
    samples: 61
mobilization:
  contacts:
    mean: 854.8524590163935
    stderr: 6.435782765709191
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sliding_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sticking_fraction:
    mean: 0
    stderr: 0
    samples: 61
physics:
  box: 8.7169 x 8.7169 x 8.7169 (Lees-Edwards offset 6.37092e-05)
  contact_stiffness: 1e+06
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 0 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000107994 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 287 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.96257e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.58"
rheology:
  N1:
    mean: -1.0180962759612024
    stderr: 1.3196229353779692
    samples: 301
  N2:
    mean: -7.422775238974984
    stderr: 1.015425038509726
    samples: 301
  eta_s:
    mean: 33.65710018936386
    stderr: 1.2338898858349139
    samples: 301
  eta_s_contact:
    mean: 24.350987926785784
    stderr: 1.230700756054971
    samples: 301
  eta_s_kinetic:
    mean: 0.00044778519260710564
    stderr: 5.149220476799546e-05
    samples: 301
  eta_s_lubrication:
    mean: 6.855664477385474
    stderr: 0.03401672298934174
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4499999999999926
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0006111088805483268
    stderr: 4.19540068859891e-05
    samples: 301
  mean_overlap:
    mean: 0.00010172345361671844
    stderr: 4.677526710844366e-06
    samples: 301
  particle_pressure:
    mean: 51.23781433786971
    stderr: 3.0118237056728634
    samples: 301
  shear_stress:
    mean: 33.65710018936386
    stderr: 1.2338898858349139
    samples: 301
  stress_contact:
    xx:
      mean: -53.66721289968927
      stderr: 3.5447133107197324
      samples: 301
    xy:
      mean: 24.350987926785784
      stderr: 1.230700756054971
      samples: 301
    xz:
      mean: -0.1796346685454891
      stderr: 0.29541737541857654
      samples: 301
    yy:
      mean: -53.669488215381236
      stderr: 1.4352157747648229
      samples: 301
    yz:
      mean: -0.4470705423025322
      stderr: 0.3103193953890569
      samples: 301
    zz:
      mean: -46.4405755702558
      stderr: 3.0090168387199148
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.005379166995997794
      stderr: 0.00023582652984505503
      samples: 301
    xy:
      mean: 0.00044778519260710564
      stderr: 5.149220476799546e-05
      samples: 301
    xz:
      mean: 2.9431628087062364e-05
      stderr: 5.0085364257720326e-05
      samples: 301
    yy:
      mean: -0.005506136550542552
      stderr: 0.0003372172913589263
      samples: 301
    yz:
      mean: 7.042084111355436e-05
      stderr: 6.619406707983841e-05
      samples: 301
    zz:
      mean: -0.004054663258898233
      stderr: 9.862594497594958e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7182115348169612
      stderr: 0.09813112034279636
      samples: 301
    xy:
      mean: 6.855664477385474
      stderr: 0.03401672298934174
      samples: 301
    xz:
      mean: 0.022918093412332675
      stderr: 0.04679704907251224
      samples: 301
    yy:
      mean: 0.30228702639082733
      stderr: 0.07049006648492963
      samples: 301
    yz:
      mean: 0.02080569759172727
      stderr: 0.04510913147317967
      samples: 301
    zz:
      mean: 0.4946981469487028
      stderr: 0.07566256679186308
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
      mean: 1.4499999999999926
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
      mean: -54.39080360150222
      stderr: 3.6056587853408106
      samples: 301
    xy:
      mean: 33.65710018936386
      stderr: 1.2338898858349139
      samples: 301
    xz:
      mean: -0.15668714350506932
      stderr: 0.31339908428780283
      samples: 301
    yy:
      mean: -53.37270732554099
      stderr: 1.4442259653126037
      samples: 301
    yz:
      mean: -0.4261944238696913
      stderr: 0.3257512256448048
      samples: 301
    zz:
      mean: -45.94993208656603
      stderr: 3.0531916684825737
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0002.h5
  particle_steps_per_second: 1501682.7502159465
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 109.229462732

