coordination:
  Z:
    mean: 3.163788079470201
    stderr: 0.019916314601321237
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.712789056562807
    stderr: 0.026731824540760046
    samples: 151
  Z_s0_s0:
    mean: 1.6988021568414589
    stderr: 0.021411329802282823
    samples: 151
  Z_s0_s1:
    mean: 1.013986899721348
    stderr: 0.011221890245587372
    samples: 151
  Z_s1:
    mean: 4.395621231590392
    stderr: 0.030226419321654617
    samples: 151
  Z_s1_s0:
    mean: 2.7695463081941294
    stderr: 0.030650834551380405
    samples: 151
  Z_s1_s1:
    mean: 1.626074923396263
    stderr: 0.02112662031141265
    samples: 151
  Z_sliding:
    mean: 0.02458278145695366
    stderr: 0.0007502380852945321
    samples: 151
  Z_sticking:
    mean: 3.1392052980132448
    stderr: 0.019546829007539117
    samples: 151
  Z_within_gap_min:
    mean: 3.9499072847682135
    stderr: 0.016013505195892244
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 790.9470198675497
    stderr: 4.979078650330316
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.163788079470201
    stderr: 0.019916314601321237
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.712789056562807
    stderr: 0.026731824540760046
    samples: 151
  Z_s0_s0:
    mean: 1.6988021568414589
    stderr: 0.021411329802282823
    samples: 151
  Z_s0_s1:
    mean: 1.013986899721348
    stderr: 0.011221890245587372
    samples: 151
  Z_s1:
    mean: 4.395621231590392
    stderr: 0.030226419321654617
    samples: 151
  Z_s1_s0:
    mean: 2.7695463081941294
    stderr: 0.030650834551380405
    samples: 151
  Z_s1_s1:
    mean: 1.626074923396263
    stderr: 0.02112662031141265
    samples: 151
  Z_sliding:
    mean: 0.02458278145695366
    stderr: 0.0007502380852945321
    samples: 151
  Z_sticking:
    mean: 3.1392052980132448
    stderr: 0.019546829007539117
    samples: 151
  Z_within_gap_min:
    mean: 3.9499072847682135
    stderr: 0.016013505195892244
    samples: 151
  Z_without_rattlers:
    mean: 3.6568804562391346
    stderr: 0.013416001409764873
    samples: 151
  contacts:
    mean: 790.9470198675497
    stderr: 4.979078650330316
    samples: 151
  rattler_fraction:
    mean: 0.16422516556291392
    stderr: 0.004804280331631165
    samples: 151
force_distribution:
  contacts:
    mean: 791.2903225806451
    stderr: 5.053944174302036
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.008081686963403601
    stderr: 0.0006252942345350293
    samples: 31
  fraction_sticking:
    mean: 0.9919183130365966
    stderr: 0.0006252942345350295
    samples: 31
  mean_normal_force:
    mean: 5346.459841405012
    stderr: 687.8918196663842
    samples: 31
  mean_tangential_force:
    mean: 2034.8947700860483
    stderr: 286.54636615272204
    samples: 31
  outside_fraction:
    mean: 0.0023267130767346904
    stderr: 0.0003603387339208799
    samples: 31
  tangential_outside_fraction:
    mean: 0.0007283927596695487
    stderr: 0.00027285382867755023
    samples: 31
  theta_second_moment:
    mean: 1.752113908087907
    stderr: 0.014064819279007122
    samples: 31
  theta_second_moment_run: 2.5912615763387867
  underflow_fraction:
    mean: 0.001672583185174638
    stderr: 0.00027886562156268543
    samples: 31
force_distribution_contact:
  contacts:
    mean: 791.2903225806451
    stderr: 5.053944174302036
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.008081686963403601
    stderr: 0.0006252942345350293
    samples: 31
  fraction_sticking:
    mean: 0.9919183130365966
    stderr: 0.0006252942345350295
    samples: 31
  mean_normal_force:
    mean: 5346.602397414307
    stderr: 687.9221884545998
    samples: 31
  mean_tangential_force:
    mean: 2034.8947700860483
    stderr: 286.54636615272204
    samples: 31
  outside_fraction:
    mean: 0.0006541298915600516
    stderr: 0.0002649432138056969
    samples: 31
  tangential_outside_fraction:
    mean: 0.0007283927596695487
    stderr: 0.00027285382867755023
    samples: 31
  theta_second_moment:
    mean: 1.7522218354222352
    stderr: 0.014045634012180336
    samples: 31
  theta_second_moment_run: 2.5913017607174074
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 987.7096774193549
    stderr: 4.025364922221177
    samples: 31
  fraction_frictionless:
    mean: 0.19898347260294016
    stderr: 0.0036391894786385543
    samples: 31
  fraction_sliding:
    mean: 0.0064448618122673555
    stderr: 0.000492755377834808
    samples: 31
  fraction_sticking:
    mean: 0.7945716655847929
    stderr: 0.0038531788691972585
    samples: 31
  mean_normal_force:
    mean: 4330.584735359166
    stderr: 577.2732611125377
    samples: 31
  mean_tangential_force:
    mean: 1646.276325616489
    stderr: 236.59601013823075
    samples: 31
  outside_fraction:
    mean: 0.11489651029394718
    stderr: 0.002819129784423511
    samples: 31
  tangential_outside_fraction:
    mean: 0.002713053121543572
    stderr: 0.0004133599550856291
    samples: 31
  theta_second_moment:
    mean: 2.1905919635748856
    stderr: 0.021447558695432488
    samples: 31
  theta_second_moment_run: 3.236445229306763
  underflow_fraction:
    mean: 0.11232199560203414
    stderr: 0.002715709632749826
    samples: 31
mobilization:
  contacts:
    mean: 791.2903225806451
    stderr: 5.053944174302036
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.008081686963403601
    stderr: 0.0006252942345350293
    samples: 31
  sliding_fraction:
    mean: 0.008081686963403601
    stderr: 0.0006252942345350293
    samples: 31
  sticking_fraction:
    mean: 0.9919183130365966
    stderr: 0.0006252942345350295
    samples: 31
physics:
  box: 8.89965 x 8.89965 x 8.89965 (Lees-Edwards offset 1.17354e-05)
  contact_stiffness: 34404238.24238449
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.44042e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000275135 d_s (2.75135 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 1.37024e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 428 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.86282e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.545"
rheology:
  N1:
    mean: 105.76656706097475
    stderr: 33.32906184327061
    samples: 151
  N2:
    mean: -443.254947689924
    stderr: 47.96698779337009
    samples: 151
  eta_s:
    mean: 1002.4647274094127
    stderr: 93.58472784827775
    samples: 151
  eta_s_contact:
    mean: 995.873976306958
    stderr: 93.69526803158371
    samples: 151
  eta_s_kinetic:
    mean: -0.000618562391848274
    stderr: 0.00011307062920401128
    samples: 151
  eta_s_lubrication:
    mean: 4.228869664847537
    stderr: 0.1797171341703836
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.3625000000000032
    stderr: 2.0511601988091347e-15
    samples: 151
  max_overlap:
    mean: 0.0008198618069574671
    stderr: 8.2271223400993e-05
    samples: 151
  mean_overlap:
    mean: 0.00014410023604601157
    stderr: 1.3863363864092342e-05
    samples: 151
  particle_pressure:
    mean: 2211.802203111594
    stderr: 222.67850644785347
    samples: 151
  shear_stress:
    mean: 1002.4647274094127
    stderr: 93.58472784827775
    samples: 151
  stress_contact:
    xx:
      mean: -2288.5166580560176
      stderr: 226.12211436906014
      samples: 151
    xy:
      mean: 995.873976306958
      stderr: 93.69526803158371
      samples: 151
    xz:
      mean: 22.59993375915345
      stderr: 20.88150664273699
      samples: 151
    yy:
      mean: -2395.1122749753963
      stderr: 241.26441522802352
      samples: 151
    yz:
      mean: -16.528641470524672
      stderr: 32.73959663384596
      samples: 151
    zz:
      mean: -1952.0739079379023
      stderr: 202.9900781172271
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0038050485568728865
      stderr: 0.0004746067629781774
      samples: 151
    xy:
      mean: -0.000618562391848274
      stderr: 0.00011307062920401128
      samples: 151
    xz:
      mean: -1.4460546804506619e-05
      stderr: 3.1281331851782274e-05
      samples: 151
    yy:
      mean: -0.0036583075274583595
      stderr: 0.00041319104127991897
      samples: 151
    yz:
      mean: 1.0404814436607216e-05
      stderr: 4.586576270832955e-05
      samples: 151
    zz:
      mean: -0.003380538428302136
      stderr: 0.00044132023847828257
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.5223445296769498
      stderr: 0.3229552420755962
      samples: 151
    xy:
      mean: 4.228869664847537
      stderr: 0.1797171341703836
      samples: 151
    xz:
      mean: 0.19415879343361409
      stderr: 0.19011844614366227
      samples: 151
    yy:
      mean: 0.306558587698526
      stderr: 0.28589809981808484
      samples: 151
    yz:
      mean: -0.07282851554294902
      stderr: 0.14898238758076118
      samples: 151
    zz:
      mean: 0.5228614710284868
      stderr: 0.3338668354667641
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
      mean: 1.3625000000000032
      stderr: 2.0511601988091347e-15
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
      mean: -2289.0428076342505
      stderr: 226.11543986381366
      samples: 151
    xy:
      mean: 1002.4647274094127
      stderr: 93.58472784827775
      samples: 151
    xz:
      mean: 22.79407809204027
      stderr: 21.00797219177372
      samples: 151
    yy:
      mean: -2394.8093746952277
      stderr: 241.19210670204777
      samples: 151
    yz:
      mean: -16.601459581253177
      stderr: 32.6314781940475
      samples: 151
    zz:
      mean: -1951.554427005303
      stderr: 203.00384428336798
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0002.h5
  particle_steps_per_second: 2090228.1856468243
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 717.4735803

