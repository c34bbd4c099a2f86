coordination:
  Z:
    mean: 3.0322918435501216
    stderr: 0.008474733471260201
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.606582935917981
    stderr: 0.0063035030898532214
    samples: 151
  Z_s0_s0:
    mean: 1.6140887764755856
    stderr: 0.004121254204163229
    samples: 151
  Z_s0_s1:
    mean: 0.992494159442396
    stderr: 0.004016547255608622
    samples: 151
  Z_s1:
    mean: 4.200437086092713
    stderr: 0.022334492190244703
    samples: 151
  Z_s1_s0:
    mean: 2.7234039735099334
    stderr: 0.011021405669390092
    samples: 151
  Z_s1_s1:
    mean: 1.477033112582781
    stderr: 0.016490431730129432
    samples: 151
  Z_sliding:
    mean: 0.033275315560083764
    stderr: 0.0004126396442285465
    samples: 151
  Z_sticking:
    mean: 2.9990165279900385
    stderr: 0.008432582788784598
    samples: 151
  Z_within_gap_min:
    mean: 3.7630681496575527
    stderr: 0.006883414344187622
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 2838.225165562914
    stderr: 7.932350529099548
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.0322918435501216
    stderr: 0.008474733471260201
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.606582935917981
    stderr: 0.0063035030898532214
    samples: 151
  Z_s0_s0:
    mean: 1.6140887764755856
    stderr: 0.004121254204163229
    samples: 151
  Z_s0_s1:
    mean: 0.992494159442396
    stderr: 0.004016547255608622
    samples: 151
  Z_s1:
    mean: 4.200437086092713
    stderr: 0.022334492190244703
    samples: 151
  Z_s1_s0:
    mean: 2.7234039735099334
    stderr: 0.011021405669390092
    samples: 151
  Z_s1_s1:
    mean: 1.477033112582781
    stderr: 0.016490431730129432
    samples: 151
  Z_sliding:
    mean: 0.033275315560083764
    stderr: 0.0004126396442285465
    samples: 151
  Z_sticking:
    mean: 2.9990165279900385
    stderr: 0.008432582788784598
    samples: 151
  Z_within_gap_min:
    mean: 3.7630681496575527
    stderr: 0.006883414344187622
    samples: 151
  Z_without_rattlers:
    mean: 3.506813364501095
    stderr: 0.008614881520015522
    samples: 151
  contacts:
    mean: 2838.225165562914
    stderr: 7.932350529099548
    samples: 151
  rattler_fraction:
    mean: 0.17324673119375109
    stderr: 0.0009969939810014553
    samples: 151
force_distribution:
  contacts:
    mean: 2842.935483870968
    stderr: 7.436170751750184
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.011083695105780656
    stderr: 0.00031478025518205617
    samples: 31
  fraction_sticking:
    mean: 0.9889163048942194
    stderr: 0.00031478025518205725
    samples: 31
  mean_normal_force:
    mean: 1421.8283901544714
    stderr: 70.29816342955425
    samples: 31
  mean_tangential_force:
    mean: 587.2096350017495
    stderr: 27.916091188232098
    samples: 31
  outside_fraction:
    mean: 0.001575948028416128
    stderr: 0.00015040635504762914
    samples: 31
  tangential_outside_fraction:
    mean: 0.0008141343866162489
    stderr: 0.00015513525445162363
    samples: 31
  theta_second_moment:
    mean: 1.7780344995029669
    stderr: 0.011745427901168972
    samples: 31
  theta_second_moment_run: 1.833490038020458
  underflow_fraction:
    mean: 0.0007798257241884063
    stderr: 9.64059615420836e-05
    samples: 31
force_distribution_contact:
  contacts:
    mean: 2842.935483870968
    stderr: 7.436170751750184
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.011083695105780656
    stderr: 0.00031478025518205617
    samples: 31
  fraction_sticking:
    mean: 0.9889163048942194
    stderr: 0.00031478025518205725
    samples: 31
  mean_normal_force:
    mean: 1421.7383146381467
    stderr: 70.26256405976679
    samples: 31
  mean_tangential_force:
    mean: 587.2096350017495
    stderr: 27.916091188232098
    samples: 31
  outside_fraction:
    mean: 0.0008073542208419723
    stderr: 0.00013513837787948774
    samples: 31
  tangential_outside_fraction:
    mean: 0.0008141343866162489
    stderr: 0.00015513525445162363
    samples: 31
  theta_second_moment:
    mean: 1.7780021154393455
    stderr: 0.011698319739488268
    samples: 31
  theta_second_moment_run: 1.8334135920839203
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 3526.6774193548385
    stderr: 6.135648361309226
    samples: 31
  fraction_frictionless:
    mean: 0.1938637516522134
    stderr: 0.0019813544687441956
    samples: 31
  fraction_sliding:
    mean: 0.008936801799936079
    stderr: 0.00025688738623679523
    samples: 31
  fraction_sticking:
    mean: 0.7971994465478507
    stderr: 0.001950813302101874
    samples: 31
  mean_normal_force:
    mean: 1147.90429455876
    stderr: 58.43091337146125
    samples: 31
  mean_tangential_force:
    mean: 474.00665177072744
    stderr: 16.1407203835045
    samples: 31
  outside_fraction:
    mean: 0.11286731673944551
    stderr: 0.0016788254901679448
    samples: 31
  tangential_outside_fraction:
    mean: 0.0024266850236485714
    stderr: 0.00028157906792730095
    samples: 31
  theta_second_moment:
    mean: 2.2074692788405517
    stderr: 0.017635606395333896
    samples: 31
  theta_second_moment_run: 2.275891141577537
  underflow_fraction:
    mean: 0.11004024052200197
    stderr: 0.0015861059202614337
    samples: 31
mobilization:
  contacts:
    mean: 2842.935483870968
    stderr: 7.436170751750184
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.011083695105780656
    stderr: 0.00031478025518205617
    samples: 31
  sliding_fraction:
    mean: 0.011083695105780656
    stderr: 0.00031478025518205617
    samples: 31
  sticking_fraction:
    mean: 0.9889163048942194
    stderr: 0.00031478025518205725
    samples: 31
physics:
  box: 13.9434 x 13.9434 x 13.9434 (Lees-Edwards offset 1.8387e-05)
  contact_stiffness: 10957407.347094465
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.09574e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000122456 d_s"
  contact_time: 2.42801e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 349 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.37887e-05 of a diameter
  particles: 1872 (1372 of d = 1, 500 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.53"
rheology:
  N1:
    mean: -4.382762162465388
    stderr: 3.673734254909328
    samples: 151
  N2:
    mean: -115.63541407783092
    stderr: 7.157305134848759
    samples: 151
  eta_s:
    mean: 306.1243957683177
    stderr: 15.18108922678722
    samples: 151
  eta_s_contact:
    mean: 299.9778616116216
    stderr: 15.158225436656075
    samples: 151
  eta_s_kinetic:
    mean: -0.00016388887990035435
    stderr: 8.888011840591692e-06
    samples: 151
  eta_s_lubrication:
    mean: 3.8216980455760527
    stderr: 0.04143198977581797
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.3249999999999975
    stderr: 2.3075552236602768e-15
    samples: 151
  max_overlap:
    mean: 0.0008708969921344705
    stderr: 3.2084358776933184e-05
    samples: 151
  mean_overlap:
    mean: 0.00012618231145152526
    stderr: 6.690157164526616e-06
    samples: 151
  particle_pressure:
    mean: 567.3559425498739
    stderr: 31.416019767514626
    samples: 151
  shear_stress:
    mean: 306.1243957683177
    stderr: 15.18108922678722
    samples: 151
  stress_contact:
    xx:
      mean: -608.1473529228394
      stderr: 25.264921271804106
      samples: 151
    xy:
      mean: 299.9778616116216
      stderr: 15.158225436656075
      samples: 151
    xz:
      mean: -1.388609614117651
      stderr: 1.4742067614861125
      samples: 151
    yy:
      mean: -604.6576091235553
      stderr: 35.300467098322045
      samples: 151
    yz:
      mean: 5.38347039699605
      stderr: 2.1123141495953877
      samples: 151
    zz:
      mean: -489.0379404542979
      stderr: 28.94146062781578
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0016348322149105881
      stderr: 7.017279785944006e-05
      samples: 151
    xy:
      mean: -0.00016388887990035435
      stderr: 8.888011840591692e-06
      samples: 151
    xz:
      mean: -7.607281274423828e-06
      stderr: 9.190927512136692e-06
      samples: 151
    yy:
      mean: -0.0016024539201936144
      stderr: 7.356709949096677e-05
      samples: 151
    yz:
      mean: -1.2917249343473418e-06
      stderr: 1.0102886857184393e-05
      samples: 151
    zz:
      mean: -0.0013563360708200656
      stderr: 4.8873408511371104e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.6739342624068719
      stderr: 0.07863879474485425
      samples: 151
    xy:
      mean: 3.8216980455760527
      stderr: 0.04143198977581797
      samples: 151
    xz:
      mean: -0.005872646040590532
      stderr: 0.04451997630961753
      samples: 151
    yy:
      mean: 0.2190517224794201
      stderr: 0.09087220597680015
      samples: 151
    yz:
      mean: 0.002863937544504049
      stderr: 0.04148265846582163
      samples: 151
    zz:
      mean: 0.23455101320358712
      stderr: 0.07034105774394075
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
      mean: 1.3249999999999975
      stderr: 2.3075552236602768e-15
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
      mean: -608.822922017461
      stderr: 25.267208030680937
      samples: 151
    xy:
      mean: 306.1243957683177
      stderr: 15.18108922678722
      samples: 151
    xz:
      mean: -1.3944898674395163
      stderr: 1.4885572856078504
      samples: 151
    yy:
      mean: -604.4401598549962
      stderr: 35.31068626713975
      samples: 151
    yz:
      mean: 5.386333042815614
      stderr: 2.1275016074342368
      samples: 151
    zz:
      mean: -488.804745777165
      stderr: 28.94883111930716
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-finite-size/point-0003.h5
  particle_steps_per_second: 2638172.6969382884
  particles: 1872
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 2128.296995309

