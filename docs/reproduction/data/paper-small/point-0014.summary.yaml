coordination:
  Z:
    mean: 4.657887043189372
    stderr: 0.06318176560891231
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.107192781802011
    stderr: 0.05585920217706961
    samples: 301
  Z_s0_s0:
    mean: 2.6028357206397614
    stderr: 0.03455559132169365
    samples: 301
  Z_s0_s1:
    mean: 1.5043570611622459
    stderr: 0.028406935937018908
    samples: 301
  Z_s1:
    mean: 6.162022115336937
    stderr: 0.0871403174835177
    samples: 301
  Z_s1_s0:
    mean: 4.108915555114797
    stderr: 0.07758909367872277
    samples: 301
  Z_s1_s1:
    mean: 2.0531065602221448
    stderr: 0.026072122162425656
    samples: 301
  Z_sliding:
    mean: 3.336757475083056
    stderr: 0.010619710625204625
    samples: 301
  Z_sticking:
    mean: 1.3211295681063115
    stderr: 0.08129390153993733
    samples: 301
  Z_within_gap_min:
    mean: 5.431308970099667
    stderr: 0.03799901236584398
    samples: 301
  Z_without_rattlers:
    mean: 0.2019301950464872
    stderr: 0.12584637562914122
    samples: 301
  contacts:
    mean: 1164.471760797342
    stderr: 15.795441402228171
    samples: 301
  rattler_fraction:
    mean: 0.9702192691029903
    stderr: 0.018731185730082464
    samples: 301
coordination_frictional:
  Z:
    mean: 4.657887043189372
    stderr: 0.06318176560891231
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.107192781802011
    stderr: 0.05585920217706961
    samples: 301
  Z_s0_s0:
    mean: 2.6028357206397614
    stderr: 0.03455559132169365
    samples: 301
  Z_s0_s1:
    mean: 1.5043570611622459
    stderr: 0.028406935937018908
    samples: 301
  Z_s1:
    mean: 6.162022115336937
    stderr: 0.0871403174835177
    samples: 301
  Z_s1_s0:
    mean: 4.108915555114797
    stderr: 0.07758909367872277
    samples: 301
  Z_s1_s1:
    mean: 2.0531065602221448
    stderr: 0.026072122162425656
    samples: 301
  Z_sliding:
    mean: 3.336757475083056
    stderr: 0.010619710625204625
    samples: 301
  Z_sticking:
    mean: 1.3211295681063115
    stderr: 0.08129390153993733
    samples: 301
  Z_within_gap_min:
    mean: 5.431308970099667
    stderr: 0.03799901236584398
    samples: 301
  Z_without_rattlers:
    mean: 4.874998229904816
    stderr: 0.056145088528259286
    samples: 301
  contacts:
    mean: 1164.471760797342
    stderr: 15.795441402228171
    samples: 301
  rattler_fraction:
    mean: 0.05651162790697674
    stderr: 0.0025350427259599163
    samples: 301
force_distribution:
  contacts:
    mean: 1165.7704918032787
    stderr: 10.162825770224547
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.7208989959403601
    stderr: 0.006036324039649642
    samples: 61
  fraction_sticking:
    mean: 0.2791010040596396
    stderr: 0.006036324039649645
    samples: 61
  mean_normal_force:
    mean: 2008.985428901738
    stderr: 209.6259180508383
    samples: 61
  mean_tangential_force:
    mean: 165.4754486408144
    stderr: 16.501714835706238
    samples: 61
  outside_fraction:
    mean: 0.0008765021450194678
    stderr: 0.00016545819502350903
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004215925121347806
    stderr: 7.373527490350534e-05
    samples: 61
  theta_second_moment:
    mean: 1.7511704429882722
    stderr: 0.010044128920831605
    samples: 61
  theta_second_moment_run: 2.6445878294139256
  underflow_fraction:
    mean: 0.0001939083657700069
    stderr: 6.07806134717254e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1165.7704918032787
    stderr: 10.162825770224547
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.7208989959403601
    stderr: 0.006036324039649642
    samples: 61
  fraction_sticking:
    mean: 0.2791010040596396
    stderr: 0.006036324039649645
    samples: 61
  mean_normal_force:
    mean: 2009.072765086496
    stderr: 209.63798844616127
    samples: 61
  mean_tangential_force:
    mean: 165.4754486408144
    stderr: 16.501714835706238
    samples: 61
  outside_fraction:
    mean: 0.000682593779249461
    stderr: 0.00014025683531869302
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004215925121347806
    stderr: 7.373527490350534e-05
    samples: 61
  theta_second_moment:
    mean: 1.7511331489544353
    stderr: 0.010043729150967387
    samples: 61
  theta_second_moment_run: 2.6446984420294926
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1357.4262295081967
    stderr: 6.134123270239465
    samples: 61
  fraction_frictionless:
    mean: 0.14142754821536727
    stderr: 0.003174478622050285
    samples: 61
  fraction_sliding:
    mean: 0.6182030608128829
    stderr: 0.00338539954034355
    samples: 61
  fraction_sticking:
    mean: 0.24036939097174997
    stderr: 0.006000483329329409
    samples: 61
  mean_normal_force:
    mean: 1748.8797176150927
    stderr: 189.91480370859884
    samples: 61
  mean_tangential_force:
    mean: 143.9819631206461
    stderr: 14.968043899987807
    samples: 61
  outside_fraction:
    mean: 0.08942932419751626
    stderr: 0.002366311753655726
    samples: 61
  tangential_outside_fraction:
    mean: 0.0013824337347027055
    stderr: 0.00014146971501380863
    samples: 61
  theta_second_moment:
    mean: 2.0434208921850874
    stderr: 0.015189497073264344
    samples: 61
  theta_second_moment_run: 3.0805256441587443
  underflow_fraction:
    mean: 0.08765875859866495
    stderr: 0.0022545848164689936
    samples: 61
mobilization:
  contacts:
    mean: 1165.7704918032787
    stderr: 10.162825770224547
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.7208989959403601
    stderr: 0.006036324039649642
    samples: 61
  sliding_fraction:
    mean: 0.7208989959403601
    stderr: 0.006036324039649642
    samples: 61
  sticking_fraction:
    mean: 0.2791010040596396
    stderr: 0.006036324039649645
    samples: 61
physics:
  box: 8.5716 x 8.5716 x 8.5716 (Lees-Edwards offset 3.21717e-06)
  contact_stiffness: 20707110.414568823
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.07071e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 9.49703e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 532 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.20332e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.61"
rheology:
  N1:
    mean: -8.367240883768938
    stderr: 16.444523602044868
    samples: 301
  N2:
    mean: -84.75520876042218
    stderr: 15.429074666296167
    samples: 301
  eta_s:
    mean: 535.2311973645299
    stderr: 121.10470300036285
    samples: 301
  eta_s_contact:
    mean: 524.919216515745
    stderr: 121.1473801377008
    samples: 301
  eta_s_kinetic:
    mean: -0.00036047423007962994
    stderr: 0.0001624577823436454
    samples: 301
  eta_s_lubrication:
    mean: 7.787341323014984
    stderr: 0.08681409152775393
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5249999999999921
    stderr: 4.7433079597461246e-15
    samples: 301
  max_overlap:
    mean: 0.0005879250766226883
    stderr: 0.00013430123547814038
    samples: 301
  mean_overlap:
    mean: 0.0001012545210128914
    stderr: 2.5031275581924313e-05
    samples: 301
  particle_pressure:
    mean: 1542.4573042010318
    stderr: 410.9962322624435
    samples: 301
  shear_stress:
    mean: 535.2311973645299
    stderr: 121.10470300036285
    samples: 301
  stress_contact:
    xx:
      mean: -1575.5894998158124
      stderr: 410.9668381492219
      samples: 301
    xy:
      mean: 524.919216515745
      stderr: 121.1473801377008
      samples: 301
    xz:
      mean: 3.024564662640241
      stderr: 8.220487316923943
      samples: 301
    yy:
      mean: -1568.2924135728458
      stderr: 412.27511783582645
      samples: 301
    yz:
      mean: 12.42432355384104
      stderr: 13.199549867075042
      samples: 301
    zz:
      mean: -1483.6461777043812
      stderr: 409.89510847787636
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.02048656477430868
      stderr: 0.0008736275617394191
      samples: 301
    xy:
      mean: -0.00036047423007962994
      stderr: 0.0001624577823436454
      samples: 301
    xz:
      mean: -0.00015464672531100303
      stderr: 0.000146376265040855
      samples: 301
    yy:
      mean: -0.02012101876331127
      stderr: 0.0007539150390738359
      samples: 301
    yz:
      mean: -0.0001996614685214276
      stderr: 0.0001384920887692282
      samples: 301
    zz:
      mean: -0.01688134289843083
      stderr: 0.001267316389882591
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6772146630988297
      stderr: 0.12085416272709619
      samples: 301
    xy:
      mean: 7.787341323014984
      stderr: 0.08681409152775393
      samples: 301
    xz:
      mean: 0.007421015667701641
      stderr: 0.08269421314688173
      samples: 301
    yy:
      mean: 0.39257443169356093
      stderr: 0.1539320518029628
      samples: 301
    yz:
      mean: 0.057960854230755934
      stderr: 0.08541319938391398
      samples: 301
    zz:
      mean: 0.4983076477859679
      stderr: 0.17547000844314053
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
      mean: 1.5249999999999921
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
      mean: -1576.2872010436843
      stderr: 410.9183527637437
      samples: 301
    xy:
      mean: 535.2311973645299
      stderr: 121.10470300036285
      samples: 301
    xz:
      mean: 3.031831031582634
      stderr: 8.229573538430508
      samples: 301
    yy:
      mean: -1567.9199601599162
      stderr: 412.2469820282293
      samples: 301
    yz:
      mean: 12.482084746603276
      stderr: 13.224190360221717
      samples: 301
    zz:
      mean: -1483.1647513994944
      stderr: 409.88125217314774
      samples: 301
run:
  dt: 7.064874184129825e-06
  events: 301
  final_strain: 7.000000375318542
  output: results/point-0014.h5
  particle_steps_per_second: 1804058.9440762282
  particles: 500
  seed: 1
  status: complete
  steps: 979907
  wall_seconds: 271.583975462

