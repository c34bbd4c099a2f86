coordination:
  Z:
    mean: 3.1195348837209314
    stderr: 0.02136386610161873
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.682660712016411
    stderr: 0.018435241228546183
    samples: 301
  Z_s0_s0:
    mean: 1.6580977797142493
    stderr: 0.017494226353672485
    samples: 301
  Z_s0_s1:
    mean: 1.0245629323021628
    stderr: 0.016536391411925772
    samples: 301
  Z_s1:
    mean: 4.3127882183765545
    stderr: 0.045705868719299166
    samples: 301
  Z_s1_s0:
    mean: 2.798433083750684
    stderr: 0.04516656161764787
    samples: 301
  Z_s1_s1:
    mean: 1.514355134625874
    stderr: 0.014974601167762898
    samples: 301
  Z_sliding:
    mean: 0.2985780730897009
    stderr: 0.0023828873195702186
    samples: 301
  Z_sticking:
    mean: 2.8209568106312277
    stderr: 0.02982242016225503
    samples: 301
  Z_within_gap_min:
    mean: 4.141249169435216
    stderr: 0.010625872154934927
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 779.8837209302326
    stderr: 5.34096652540467
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.1195348837209314
    stderr: 0.02136386610161873
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.682660712016411
    stderr: 0.018435241228546183
    samples: 301
  Z_s0_s0:
    mean: 1.6580977797142493
    stderr: 0.017494226353672485
    samples: 301
  Z_s0_s1:
    mean: 1.0245629323021628
    stderr: 0.016536391411925772
    samples: 301
  Z_s1:
    mean: 4.3127882183765545
    stderr: 0.045705868719299166
    samples: 301
  Z_s1_s0:
    mean: 2.798433083750684
    stderr: 0.04516656161764787
    samples: 301
  Z_s1_s1:
    mean: 1.514355134625874
    stderr: 0.014974601167762898
    samples: 301
  Z_sliding:
    mean: 0.2985780730897009
    stderr: 0.0023828873195702186
    samples: 301
  Z_sticking:
    mean: 2.8209568106312277
    stderr: 0.02982242016225503
    samples: 301
  Z_within_gap_min:
    mean: 4.141249169435216
    stderr: 0.010625872154934927
    samples: 301
  Z_without_rattlers:
    mean: 3.6502320663505814
    stderr: 0.022011028208789574
    samples: 301
  contacts:
    mean: 779.8837209302326
    stderr: 5.34096652540467
    samples: 301
  rattler_fraction:
    mean: 0.17766112956810645
    stderr: 0.004388254318464611
    samples: 301
force_distribution:
  contacts:
    mean: 779.5737704918033
    stderr: 3.4147269463674235
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.09562171299952713
    stderr: 0.003396717149896227
    samples: 61
  fraction_sticking:
    mean: 0.9043782870004727
    stderr: 0.003396717149896213
    samples: 61
  mean_normal_force:
    mean: 3173.797081731859
    stderr: 147.4117525949585
    samples: 61
  mean_tangential_force:
    mean: 1040.8693293508218
    stderr: 48.500400322082484
    samples: 61
  outside_fraction:
    mean: 0.001848686018223072
    stderr: 0.00019481943337539348
    samples: 61
  tangential_outside_fraction:
    mean: 0.0008479226150997612
    stderr: 0.0002053387336391455
    samples: 61
  theta_second_moment:
    mean: 1.718761416016622
    stderr: 0.01160543100767976
    samples: 61
  theta_second_moment_run: 1.9349506883866288
  underflow_fraction:
    mean: 0.0013179565761923322
    stderr: 0.00017092494340071048
    samples: 61
force_distribution_contact:
  contacts:
    mean: 779.5737704918033
    stderr: 3.4147269463674235
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.09562171299952713
    stderr: 0.003396717149896227
    samples: 61
  fraction_sticking:
    mean: 0.9043782870004727
    stderr: 0.003396717149896213
    samples: 61
  mean_normal_force:
    mean: 3174.1704483008134
    stderr: 147.45146736123982
    samples: 61
  mean_tangential_force:
    mean: 1040.8693293508218
    stderr: 48.500400322082484
    samples: 61
  outside_fraction:
    mean: 0.0005082109768893238
    stderr: 0.000118029354392479
    samples: 61
  tangential_outside_fraction:
    mean: 0.0008479226150997612
    stderr: 0.0002053387336391455
    samples: 61
  theta_second_moment:
    mean: 1.718682526719379
    stderr: 0.011596397911684011
    samples: 61
  theta_second_moment_run: 1.9350025562531583
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1034.2622950819673
    stderr: 3.628553309717238
    samples: 61
  fraction_frictionless:
    mean: 0.24625621123244384
    stderr: 0.0029494285172184825
    samples: 61
  fraction_sliding:
    mean: 0.0719675293799668
    stderr: 0.0012544053348414528
    samples: 61
  fraction_sticking:
    mean: 0.6817762593875892
    stderr: 0.003355330104591428
    samples: 61
  mean_normal_force:
    mean: 2408.4645678372176
    stderr: 118.2234754471984
    samples: 61
  mean_tangential_force:
    mean: 789.7081731160026
    stderr: 38.91298892544668
    samples: 61
  outside_fraction:
    mean: 0.13880970832170697
    stderr: 0.0019285385983817628
    samples: 61
  tangential_outside_fraction:
    mean: 0.003091203245527215
    stderr: 0.0003623846455255687
    samples: 61
  theta_second_moment:
    mean: 2.284124956226034
    stderr: 0.023958218197959853
    samples: 61
  theta_second_moment_run: 2.5673019475432954
  underflow_fraction:
    mean: 0.1356561685994093
    stderr: 0.0017984677452650586
    samples: 61
mobilization:
  contacts:
    mean: 779.5737704918033
    stderr: 3.4147269463674235
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.09562171299952713
    stderr: 0.003396717149896227
    samples: 61
  sliding_fraction:
    mean: 0.09562171299952713
    stderr: 0.003396717149896227
    samples: 61
  sticking_fraction:
    mean: 0.9043782870004727
    stderr: 0.003396717149896213
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 4.0989e-05)
  contact_stiffness: 42346920.35338232
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.23469e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000179967 d_s (1.79967 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 569 times so far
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
    mean: -19.827749123873268
    stderr: 22.250387507948272
    samples: 301
  N2:
    mean: -256.2901020299452
    stderr: 27.12690899616451
    samples: 301
  eta_s:
    mean: 690.5975376756904
    stderr: 71.18773197549469
    samples: 301
  eta_s_contact:
    mean: 683.3237299221176
    stderr: 71.116718964801
    samples: 301
  eta_s_kinetic:
    mean: -0.004306405523862932
    stderr: 0.0002558309714227965
    samples: 301
  eta_s_lubrication:
    mean: 4.8781141590967
    stderr: 0.09418317474285216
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
    mean: 0.00042088103666158085
    stderr: 5.341484064188262e-05
    samples: 301
  mean_overlap:
    mean: 7.721878205009999e-05
    stderr: 8.945250837726278e-06
    samples: 301
  particle_pressure:
    mean: 1465.377983883954
    stderr: 179.15300780075015
    samples: 301
  shear_stress:
    mean: 690.5975376756904
    stderr: 71.18773197549469
    samples: 301
  stress_contact:
    xx:
      mean: -1563.37241157288
      stderr: 172.34769615726728
      samples: 301
    xy:
      mean: 683.3237299221176
      stderr: 71.116718964801
      samples: 301
    xz:
      mean: 28.048385712825578
      stderr: 11.986830886295563
      samples: 301
    yy:
      mean: -1544.424734638976
      stderr: 199.3029278928959
      samples: 301
    yz:
      mean: -16.68811477724732
      stderr: 20.35750564989485
      samples: 301
    zz:
      mean: -1288.352027294908
      stderr: 166.60398161901105
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.03235226393172434
      stderr: 0.002877793740018135
      samples: 301
    xy:
      mean: -0.004306405523862932
      stderr: 0.0002558309714227965
      samples: 301
    xz:
      mean: -0.00014785801931857382
      stderr: 0.0002347118142600019
      samples: 301
    yy:
      mean: -0.032046865861721535
      stderr: 0.0022295194513312373
      samples: 301
    yz:
      mean: 0.00032636552197233315
      stderr: 0.00020748473178203289
      samples: 301
    zz:
      mean: -0.02837514526499245
      stderr: 0.002451861123287803
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6217534730406512
      stderr: 0.15194461810583632
      samples: 301
    xy:
      mean: 4.8781141590967
      stderr: 0.09418317474285216
      samples: 301
    xz:
      mean: 0.01606996858791696
      stderr: 0.09419663870850158
      samples: 301
    yy:
      mean: 0.25801331885951684
      stderr: 0.13844534215234636
      samples: 301
    yz:
      mean: -0.10011052397640369
      stderr: 0.09447268871671363
      samples: 301
    zz:
      mean: 0.4717362841410224
      stderr: 0.16602373108391003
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
      mean: -1564.0265173098517
      stderr: 172.37233764441226
      samples: 301
    xy:
      mean: 690.5975376756904
      stderr: 71.18773197549469
      samples: 301
    xz:
      mean: 28.06430782339423
      stderr: 12.026065004729817
      samples: 301
    yy:
      mean: -1544.1987681859775
      stderr: 199.25854592962773
      samples: 301
    yz:
      mean: -16.787898935701744
      stderr: 20.319167570853665
      samples: 301
    zz:
      mean: -1287.9086661560327
      stderr: 166.69487097157437
      samples: 301
run:
  dt: 4.940299355639077e-06
  events: 301
  final_strain: 7.000004647580689
  output: results/point-0038.h5
  particle_steps_per_second: 1337304.4085769888
  particles: 500
  seed: 1
  status: complete
  steps: 1367663
  wall_seconds: 511.350666022

