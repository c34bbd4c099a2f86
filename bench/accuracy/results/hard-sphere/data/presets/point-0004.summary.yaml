coordination:
  Z:
    mean: 3.6076943521594673
    stderr: 0.028642144380039217
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1300128896392687
    stderr: 0.03188811423397449
    samples: 301
  Z_s0_s0:
    mean: 1.9675398943412676
    stderr: 0.04067925997043188
    samples: 301
  Z_s0_s1:
    mean: 1.162472995298004
    stderr: 0.011167462313326207
    samples: 301
  Z_s1:
    mean: 4.9124064065056805
    stderr: 0.020393280892801166
    samples: 301
  Z_s1_s0:
    mean: 3.1751128080527575
    stderr: 0.03050217318415966
    samples: 301
  Z_s1_s1:
    mean: 1.7372935984529192
    stderr: 0.01898688677167578
    samples: 301
  Z_sliding:
    mean: 0.9270697674418604
    stderr: 0.00675672882300545
    samples: 301
  Z_sticking:
    mean: 2.680624584717608
    stderr: 0.021498728338723076
    samples: 301
  Z_within_gap_min:
    mean: 4.482312292358804
    stderr: 0.01728350524962454
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 901.9235880398671
    stderr: 7.160536095009811
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.6076943521594673
    stderr: 0.028642144380039217
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1300128896392687
    stderr: 0.03188811423397449
    samples: 301
  Z_s0_s0:
    mean: 1.9675398943412676
    stderr: 0.04067925997043188
    samples: 301
  Z_s0_s1:
    mean: 1.162472995298004
    stderr: 0.011167462313326207
    samples: 301
  Z_s1:
    mean: 4.9124064065056805
    stderr: 0.020393280892801166
    samples: 301
  Z_s1_s0:
    mean: 3.1751128080527575
    stderr: 0.03050217318415966
    samples: 301
  Z_s1_s1:
    mean: 1.7372935984529192
    stderr: 0.01898688677167578
    samples: 301
  Z_sliding:
    mean: 0.9270697674418604
    stderr: 0.00675672882300545
    samples: 301
  Z_sticking:
    mean: 2.680624584717608
    stderr: 0.021498728338723076
    samples: 301
  Z_within_gap_min:
    mean: 4.482312292358804
    stderr: 0.01728350524962454
    samples: 301
  Z_without_rattlers:
    mean: 4.003308837502533
    stderr: 0.013423798352232846
    samples: 301
  contacts:
    mean: 901.9235880398671
    stderr: 7.160536095009811
    samples: 301
  rattler_fraction:
    mean: 0.125421926910299
    stderr: 0.00463748144326245
    samples: 301
force_distribution:
  contacts:
    mean: 905.9672131147541
    stderr: 7.320730403069334
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2573079689719377
    stderr: 0.003248047870953891
    samples: 61
  fraction_sticking:
    mean: 0.742692031028062
    stderr: 0.00324804787095389
    samples: 61
  mean_normal_force:
    mean: 3339.207183950827
    stderr: 231.6886869428551
    samples: 61
  mean_tangential_force:
    mean: 851.5002588328381
    stderr: 56.889630413911206
    samples: 61
  outside_fraction:
    mean: 0.0009268417544217584
    stderr: 0.000174980600467321
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005716015977156848
    stderr: 0.00012601958828980842
    samples: 61
  theta_second_moment:
    mean: 1.7779167021551676
    stderr: 0.01019596257152955
    samples: 61
  theta_second_moment_run: 2.155675012179806
  underflow_fraction:
    mean: 0.0005486698826194532
    stderr: 9.61668380987974e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 905.9672131147541
    stderr: 7.320730403069334
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2573079689719377
    stderr: 0.003248047870953891
    samples: 61
  fraction_sticking:
    mean: 0.742692031028062
    stderr: 0.00324804787095389
    samples: 61
  mean_normal_force:
    mean: 3339.1539116312915
    stderr: 231.69265432761202
    samples: 61
  mean_tangential_force:
    mean: 851.5002588328381
    stderr: 56.889630413911206
    samples: 61
  outside_fraction:
    mean: 0.00037817187180230516
    stderr: 0.0001078694234119854
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005716015977156848
    stderr: 0.00012601958828980842
    samples: 61
  theta_second_moment:
    mean: 1.7780266350047988
    stderr: 0.01020521800295323
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1119.5901639344263
    stderr: 4.970039876550543
    samples: 61
  fraction_frictionless:
    mean: 0.19095308735095773
    stderr: 0.003389144202332489
    samples: 61
  fraction_sliding:
    mean: 0.20796309914275524
    stderr: 0.0022410619763398895
    samples: 61
  fraction_sticking:
    mean: 0.6010838135062871
    stderr: 0.0043169727165130786
    samples: 61
  mean_normal_force:
    mean: 2723.646547813652
    stderr: 196.90345188406775
    samples: 61
  mean_tangential_force:
    mean: 694.4871856321682
    stderr: 48.502066067098326
    samples: 61
  outside_fraction:
    mean: 0.11282991381792598
    stderr: 0.0023794342728955115
    samples: 61
  tangential_outside_fraction:
    mean: 0.0023377200835325873
    stderr: 0.0002331089597245202
    samples: 61
  theta_second_moment:
    mean: 2.2002367948669352
    stderr: 0.014701165611829454
    samples: 61
  theta_second_moment_run: 2.6648868467470312
  underflow_fraction:
    mean: 0.11051567602594439
    stderr: 0.002256848206175527
    samples: 61
mobilization:
  contacts:
    mean: 905.9672131147541
    stderr: 7.320730403069334
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.2573079689719377
    stderr: 0.003248047870953891
    samples: 61
  sliding_fraction:
    mean: 0.2573079689719377
    stderr: 0.003248047870953891
    samples: 61
  sticking_fraction:
    mean: 0.742692031028062
    stderr: 0.00324804787095389
    samples: 61
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 5.64289e-05)
  contact_stiffness: 18765384.697448004
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.87654e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 100000 in 6 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000118502 d_s"
  contact_time: 0.00101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 512 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.00098e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: -7.796968607178313
    stderr: 26.91143314803388
    samples: 301
  N2:
    mean: -286.3984671575908
    stderr: 39.28489767849226
    samples: 301
  eta_s:
    mean: 784.9342745134624
    stderr: 41.489764580559104
    samples: 301
  eta_s_contact:
    mean: 776.7902671303422
    stderr: 41.477806055902775
    samples: 301
  eta_s_kinetic:
    mean: -0.002801885738869647
    stderr: 0.00021606686048584447
    samples: 301
  eta_s_lubrication:
    mean: 5.709309268858838
    stderr: 0.08742288442117462
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4374999999999998
    stderr: 3.8459253727671276e-16
    samples: 301
  max_overlap:
    mean: 0.0009851346856853658
    stderr: 5.530228370517234e-05
    samples: 301
  mean_overlap:
    mean: 0.00017422715782221767
    stderr: 9.714956106922643e-06
    samples: 301
  particle_pressure:
    mean: 1746.7813124217141
    stderr: 104.53571869141038
    samples: 301
  shear_stress:
    mean: 784.9342745134624
    stderr: 41.489764580559104
    samples: 301
  stress_contact:
    xx:
      mean: -1846.5042070918887
      stderr: 106.61575400105865
      samples: 301
    xy:
      mean: 776.7902671303422
      stderr: 41.477806055902775
      samples: 301
    xz:
      mean: -11.327163263760497
      stderr: 8.230848072846262
      samples: 301
    yy:
      mean: -1839.8129295545295
      stderr: 113.13215970888844
      samples: 301
    yz:
      mean: -3.1319578809583604
      stderr: 14.191269372200797
      samples: 301
    zz:
      mean: -1553.642895066788
      stderr: 95.02831240023072
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.02551185858858151
      stderr: 0.0010264460247719545
      samples: 301
    xy:
      mean: -0.002801885738869647
      stderr: 0.00021606686048584447
      samples: 301
    xz:
      mean: 9.862283747946095e-05
      stderr: 0.0002278167777836566
      samples: 301
    yy:
      mean: -0.02359270978290534
      stderr: 0.0006522183193175023
      samples: 301
    yz:
      mean: 8.495765386698763e-05
      stderr: 0.00018417896389437164
      samples: 301
    zz:
      mean: -0.02041035128754915
      stderr: 0.0006333759822806062
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.915728261886303
      stderr: 0.13699729002952313
      samples: 301
    xy:
      mean: 5.709309268858838
      stderr: 0.08742288442117462
      samples: 301
    xz:
      mean: 0.07487849293075449
      stderr: 0.08108121065614037
      samples: 301
    yy:
      mean: 0.18804365912788418
      stderr: 0.1609589277891376
      samples: 301
    yz:
      mean: 0.06315386428114585
      stderr: 0.07657597312653591
      samples: 301
    zz:
      mean: 0.41329397048028677
      stderr: 0.1500666872286172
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
      mean: 1.4374999999999998
      stderr: 3.8459253727671276e-16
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
      mean: -1847.4454472123628
      stderr: 106.59528437737279
      samples: 301
    xy:
      mean: 784.9342745134624
      stderr: 41.489764580559104
      samples: 301
    xz:
      mean: -11.25218614799226
      stderr: 8.235609747210937
      samples: 301
    yy:
      mean: -1839.6484786051853
      stderr: 113.11602776972472
      samples: 301
    yz:
      mean: -3.068719059023344
      stderr: 14.200798966423783
      samples: 301
    zz:
      mean: -1553.2500114475947
      stderr: 95.0555701529464
      samples: 301
run:
  dt: 7.421393263008212e-06
  events: 301
  final_strain: 7.000006454852773
  output: /work/runs/hs-work/presets/point-0004.h5
  particle_steps_per_second: 1361907.6763335052
  particles: 500
  seed: 1
  status: complete
  steps: 939472
  wall_seconds: 344.910310855

