coordination:
  Z:
    mean: 5.130219269102989
    stderr: 0.015323071338909965
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.516338979358423
    stderr: 0.018459380594984337
    samples: 301
  Z_s0_s0:
    mean: 2.8280050106203376
    stderr: 0.01510070419340988
    samples: 301
  Z_s0_s1:
    mean: 1.6883339687380872
    stderr: 0.010444713963567632
    samples: 301
  Z_s1:
    mean: 6.80693707542024
    stderr: 0.02257128834927816
    samples: 301
  Z_s1_s0:
    mean: 4.611419645956264
    stderr: 0.028528099333326503
    samples: 301
  Z_s1_s1:
    mean: 2.1955174294639734
    stderr: 0.02230024338944549
    samples: 301
  Z_sliding:
    mean: 5.130205980066444
    stderr: 0.01532361159981043
    samples: 301
  Z_sticking:
    mean: 1.3289036544850499e-05
    stderr: 1.3289036544850404e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.928079734219272
    stderr: 0.009923423517668785
    samples: 301
  Z_without_rattlers:
    mean: 3.928211745737783
    stderr: 0.21102768988212106
    samples: 301
  contacts:
    mean: 1282.5548172757476
    stderr: 3.8307678347274923
    samples: 301
  rattler_fraction:
    mean: 0.42116279069767437
    stderr: 0.03199483526653934
    samples: 301
coordination_frictional:
  Z:
    mean: 5.130219269102989
    stderr: 0.015323071338909965
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.516338979358423
    stderr: 0.018459380594984337
    samples: 301
  Z_s0_s0:
    mean: 2.8280050106203376
    stderr: 0.01510070419340988
    samples: 301
  Z_s0_s1:
    mean: 1.6883339687380872
    stderr: 0.010444713963567632
    samples: 301
  Z_s1:
    mean: 6.80693707542024
    stderr: 0.02257128834927816
    samples: 301
  Z_s1_s0:
    mean: 4.611419645956264
    stderr: 0.028528099333326503
    samples: 301
  Z_s1_s1:
    mean: 2.1955174294639734
    stderr: 0.02230024338944549
    samples: 301
  Z_sliding:
    mean: 5.130205980066444
    stderr: 0.01532361159981043
    samples: 301
  Z_sticking:
    mean: 1.3289036544850499e-05
    stderr: 1.3289036544850404e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.928079734219272
    stderr: 0.009923423517668785
    samples: 301
  Z_without_rattlers:
    mean: 5.3103893994711004
    stderr: 0.012806408097400156
    samples: 301
  contacts:
    mean: 1282.5548172757476
    stderr: 3.8307678347274923
    samples: 301
  rattler_fraction:
    mean: 0.04118936877076414
    stderr: 0.0009891543345826002
    samples: 301
force_distribution:
  contacts:
    mean: 1282.295081967213
    stderr: 4.852487630989328
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999871221974681
    stderr: 1.287780253177638e-05
    samples: 61
  fraction_sticking:
    mean: 1.287780253177598e-05
    stderr: 1.2877802531775978e-05
    samples: 61
  mean_normal_force:
    mean: 2693.1469826222337
    stderr: 161.15035956299093
    samples: 61
  mean_tangential_force:
    mean: 0.26933474065038054
    stderr: 0.016114580207485227
    samples: 61
  outside_fraction:
    mean: 0.00034313888543766204
    stderr: 7.831062147471842e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0001256595349007045
    stderr: 4.46125346911761e-05
    samples: 61
  theta_second_moment:
    mean: 1.6068259718041848
    stderr: 0.0052725448258471325
    samples: 61
  theta_second_moment_run: 1.9534271905392029
  underflow_fraction:
    mean: 0.00021747935053695758
    stderr: 5.85746491911021e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1282.295081967213
    stderr: 4.852487630989328
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999871221974681
    stderr: 1.287780253177638e-05
    samples: 61
  fraction_sticking:
    mean: 1.287780253177598e-05
    stderr: 1.2877802531775978e-05
    samples: 61
  mean_normal_force:
    mean: 2693.3518780283994
    stderr: 161.14529720071565
    samples: 61
  mean_tangential_force:
    mean: 0.26933474065038054
    stderr: 0.016114580207485227
    samples: 61
  outside_fraction:
    mean: 0.0001256595349007045
    stderr: 4.46125346911761e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0001256595349007045
    stderr: 4.46125346911761e-05
    samples: 61
  theta_second_moment:
    mean: 1.6067375074357744
    stderr: 0.005261768014203546
    samples: 61
  theta_second_moment_run: 1.9532444605526489
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1481.8032786885246
    stderr: 2.753023144264964
    samples: 61
  fraction_frictionless:
    mean: 0.1347758127087712
    stderr: 0.0020474043974807567
    samples: 61
  fraction_sliding:
    mean: 0.865213058002279
    stderr: 0.002047525375981419
    samples: 61
  fraction_sticking:
    mean: 1.1129288949729001e-05
    stderr: 1.1129288949729006e-05
    samples: 61
  mean_normal_force:
    mean: 2345.4178909057578
    stderr: 145.44092734176397
    samples: 61
  mean_tangential_force:
    mean: 0.23453127183820272
    stderr: 0.014543300008903873
    samples: 61
  outside_fraction:
    mean: 0.08246761761999814
    stderr: 0.0015789908578705567
    samples: 61
  tangential_outside_fraction:
    mean: 0.00043108650008665407
    stderr: 9.080065050575926e-05
    samples: 61
  theta_second_moment:
    mean: 1.8594473690300968
    stderr: 0.008321180792817665
    samples: 61
  theta_second_moment_run: 2.258363756489454
  underflow_fraction:
    mean: 0.08203651613121
    stderr: 0.0015381656415887025
    samples: 61
mobilization:
  contacts:
    mean: 1282.295081967213
    stderr: 4.852487630989328
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999871221974681
    stderr: 1.287780253177638e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999871221974681
    stderr: 1.287780253177638e-05
    samples: 61
  sticking_fraction:
    mean: 1.287780253177598e-05
    stderr: 1.2877802531775978e-05
    samples: 61
physics:
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 2.86095e-05)
  contact_stiffness: 24813669.014770135
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.48137e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000179846 d_s (1.79846 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 904 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00997097 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.63"
rheology:
  N1:
    mean: 21.845598454764424
    stderr: 19.37224359005372
    samples: 301
  N2:
    mean: -109.52191030083593
    stderr: 17.05572326179894
    samples: 301
  eta_s:
    mean: 526.403799278306
    stderr: 19.239980206632993
    samples: 301
  eta_s_contact:
    mean: 514.7611617417796
    stderr: 19.27966170849284
    samples: 301
  eta_s_kinetic:
    mean: -0.005742413345947133
    stderr: 0.0005120964050006312
    samples: 301
  eta_s_lubrication:
    mean: 9.073379949872583
    stderr: 0.1480498328945677
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5749999999999922
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.0005508653276242777
    stderr: 2.3212495663864215e-05
    samples: 301
  mean_overlap:
    mean: 0.00010998434392987755
    stderr: 4.2999022970128235e-06
    samples: 301
  particle_pressure:
    mean: 2244.7498321108737
    stderr: 94.23528189702137
    samples: 301
  shear_stress:
    mean: 526.403799278306
    stderr: 19.239980206632993
    samples: 301
  stress_contact:
    xx:
      mean: -2266.0125381214375
      stderr: 95.6876335100245
      samples: 301
    xy:
      mean: 514.7611617417796
      stderr: 19.27966170849284
      samples: 301
    xz:
      mean: -8.984242108432166
      stderr: 11.308301767535855
      samples: 301
    yy:
      mean: -2288.7375440103156
      stderr: 97.18027985448721
      samples: 301
    yz:
      mean: 3.5081780063683468
      stderr: 12.727814959208779
      samples: 301
    zz:
      mean: -2179.832476671347
      stderr: 91.28695985305953
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.06155404499678961
      stderr: 0.00207858398236587
      samples: 301
    xy:
      mean: -0.005742413345947133
      stderr: 0.0005120964050006312
      samples: 301
    xz:
      mean: -0.0001645095434852914
      stderr: 0.0003416774404089907
      samples: 301
    yy:
      mean: -0.05887177061726023
      stderr: 0.0020791614400113186
      samples: 301
    yz:
      mean: -0.0002305643821624002
      stderr: 0.00026482231574823827
      samples: 301
    zz:
      mean: -0.05548951290068788
      stderr: 0.0021686117024743014
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6193110748761889
      stderr: 0.25071349435972234
      samples: 301
    xy:
      mean: 9.073379949872583
      stderr: 0.1480498328945677
      samples: 301
    xz:
      mean: 0.09289540328484024
      stderr: 0.15143555339733455
      samples: 301
    yy:
      mean: 0.2574140848579023
      stderr: 0.2405986774843227
      samples: 301
    yz:
      mean: 0.024254673180437347
      stderr: 0.1431142908719341
      samples: 301
    zz:
      mean: 0.870874789011277
      stderr: 0.22081562888080958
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
      mean: 1.5749999999999922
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
      mean: -2266.6934032413087
      stderr: 95.76804206469667
      samples: 301
    xy:
      mean: 526.403799278306
      stderr: 19.239980206632993
      samples: 301
    xz:
      mean: -8.8915112146908
      stderr: 11.311382815516614
      samples: 301
    yy:
      mean: -2288.5390016960746
      stderr: 97.22122222434756
      samples: 301
    yz:
      mean: 3.532202115166616
      stderr: 12.652294264470138
      samples: 301
    zz:
      mean: -2179.017091395239
      stderr: 91.26185297900294
      samples: 301
run:
  dt: 6.453847352848119e-06
  events: 301
  final_strain: 7.000003373799237
  output: results/point-0005.h5
  particle_steps_per_second: 1156945.630517064
  particles: 500
  seed: 1
  status: complete
  steps: 1083546
  wall_seconds: 468.278703605

