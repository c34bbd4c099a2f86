coordination:
  Z:
    mean: 2.6022251655629165
    stderr: 0.02428787723929851
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.243965548438461
    stderr: 0.020476095697146687
    samples: 151
  Z_s0_s0:
    mean: 1.4085332754315496
    stderr: 0.017579674099290482
    samples: 151
  Z_s0_s1:
    mean: 0.8354322730069128
    stderr: 0.006648245485467607
    samples: 151
  Z_s1:
    mean: 3.5807551645744797
    stderr: 0.034332807977954474
    samples: 151
  Z_s1_s0:
    mean: 2.2818523277651477
    stderr: 0.018158640654336883
    samples: 151
  Z_s1_s1:
    mean: 1.2989028368093312
    stderr: 0.04693675703166595
    samples: 151
  Z_sliding:
    mean: 0.032211920529801305
    stderr: 0.001054598409230233
    samples: 151
  Z_sticking:
    mean: 2.5700132450331137
    stderr: 0.02476986257751838
    samples: 151
  Z_within_gap_min:
    mean: 3.302728476821189
    stderr: 0.01906296495362452
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 650.5562913907285
    stderr: 6.071969309824603
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 2.6022251655629165
    stderr: 0.02428787723929851
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.243965548438461
    stderr: 0.020476095697146687
    samples: 151
  Z_s0_s0:
    mean: 1.4085332754315496
    stderr: 0.017579674099290482
    samples: 151
  Z_s0_s1:
    mean: 0.8354322730069128
    stderr: 0.006648245485467607
    samples: 151
  Z_s1:
    mean: 3.5807551645744797
    stderr: 0.034332807977954474
    samples: 151
  Z_s1_s0:
    mean: 2.2818523277651477
    stderr: 0.018158640654336883
    samples: 151
  Z_s1_s1:
    mean: 1.2989028368093312
    stderr: 0.04693675703166595
    samples: 151
  Z_sliding:
    mean: 0.032211920529801305
    stderr: 0.001054598409230233
    samples: 151
  Z_sticking:
    mean: 2.5700132450331137
    stderr: 0.02476986257751838
    samples: 151
  Z_within_gap_min:
    mean: 3.302728476821189
    stderr: 0.01906296495362452
    samples: 151
  Z_without_rattlers:
    mean: 3.1332544812471035
    stderr: 0.01750274650449816
    samples: 151
  contacts:
    mean: 650.5562913907285
    stderr: 6.071969309824603
    samples: 151
  rattler_fraction:
    mean: 0.2431258278145696
    stderr: 0.005642458071228148
    samples: 151
force_distribution:
  contacts:
    mean: 651.4516129032259
    stderr: 5.675662716126775
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.012846480627941467
    stderr: 0.0006328280649295871
    samples: 31
  fraction_sticking:
    mean: 0.9871535193720586
    stderr: 0.0006328280649295877
    samples: 31
  mean_normal_force:
    mean: 258.5743565762577
    stderr: 11.863237405785089
    samples: 31
  mean_tangential_force:
    mean: 115.72356951438643
    stderr: 5.075834189200067
    samples: 31
  outside_fraction:
    mean: 0.002718697629362003
    stderr: 0.0004085608380632612
    samples: 31
  tangential_outside_fraction:
    mean: 0.0011013327265603924
    stderr: 0.0006259453169853682
    samples: 31
  theta_second_moment:
    mean: 1.880309041011584
    stderr: 0.03211136824893969
    samples: 31
  theta_second_moment_run: 1.9496969334545702
  underflow_fraction:
    mean: 0.0008942111535675044
    stderr: 0.0002542343564537666
    samples: 31
force_distribution_contact:
  contacts:
    mean: 651.4516129032259
    stderr: 5.675662716126775
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.012846480627941467
    stderr: 0.0006328280649295871
    samples: 31
  fraction_sticking:
    mean: 0.9871535193720586
    stderr: 0.0006328280649295877
    samples: 31
  mean_normal_force:
    mean: 258.56938061692864
    stderr: 11.842966416810679
    samples: 31
  mean_tangential_force:
    mean: 115.72356951438643
    stderr: 5.075834189200067
    samples: 31
  outside_fraction:
    mean: 0.0018244864757944994
    stderr: 0.0004164117135952863
    samples: 31
  tangential_outside_fraction:
    mean: 0.0011013327265603924
    stderr: 0.0006259453169853682
    samples: 31
  theta_second_moment:
    mean: 1.880024260224953
    stderr: 0.03227055574272816
    samples: 31
  theta_second_moment_run: 1.948890759982583
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 825.7741935483871
    stderr: 4.255239107063495
    samples: 31
  fraction_frictionless:
    mean: 0.21121476636279696
    stderr: 0.0035713396892475273
    samples: 31
  fraction_sliding:
    mean: 0.010131458590804563
    stderr: 0.0004983632805244297
    samples: 31
  fraction_sticking:
    mean: 0.7786537750463982
    stderr: 0.0035722630008677195
    samples: 31
  mean_normal_force:
    mean: 204.5931117930036
    stderr: 9.8961291351892
    samples: 31
  mean_tangential_force:
    mean: 91.4587593492359
    stderr: 4.226689154769897
    samples: 31
  outside_fraction:
    mean: 0.13299066616686656
    stderr: 0.0029825440831552225
    samples: 31
  tangential_outside_fraction:
    mean: 0.003832876082673627
    stderr: 0.00043120031282763756
    samples: 31
  theta_second_moment:
    mean: 2.392425523817345
    stderr: 0.0466321729627725
    samples: 31
  theta_second_moment_run: 2.4758888783882766
  underflow_fraction:
    mean: 0.12748817314619001
    stderr: 0.0027847955285550167
    samples: 31
mobilization:
  contacts:
    mean: 651.4516129032259
    stderr: 5.675662716126775
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.012846480627941467
    stderr: 0.0006328280649295871
    samples: 31
  sliding_fraction:
    mean: 0.012846480627941467
    stderr: 0.0006328280649295871
    samples: 31
  sticking_fraction:
    mean: 0.9871535193720586
    stderr: 0.0006328280649295877
    samples: 31
physics:
  box: 9.22089 x 9.22089 x 9.22089 (Lees-Edwards offset 1.21597e-05)
  contact_stiffness: 1379836.5335876618
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.37984e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000165296 d_s (1.65296 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 6.84212e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 197 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.01131e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.49"
rheology:
  N1:
    mean: 0.7669222538215811
    stderr: 2.651578032583428
    samples: 151
  N2:
    mean: -28.31987675530676
    stderr: 2.1337985174434624
    samples: 151
  eta_s:
    mean: 64.79960336343122
    stderr: 3.5337942919422822
    samples: 151
  eta_s_contact:
    mean: 59.64919399083787
    stderr: 3.515344793667038
    samples: 151
  eta_s_kinetic:
    mean: 1.84081515410907e-05
    stderr: 8.074986894685421e-06
    samples: 151
  eta_s_lubrication:
    mean: 2.9253909644417937
    stderr: 0.064620993185085
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.2249999999999968
    stderr: 1.922962686383564e-15
    samples: 151
  max_overlap:
    mean: 0.0011870372086759974
    stderr: 4.1355598604297254e-05
    samples: 151
  mean_overlap:
    mean: 0.00019277083503292582
    stderr: 1.1103836818121821e-05
    samples: 151
  particle_pressure:
    mean: 87.09418165926292
    stderr: 5.689473783331061
    samples: 151
  shear_stress:
    mean: 64.79960336343122
    stderr: 3.5337942919422822
    samples: 151
  stress_contact:
    xx:
      mean: -95.53345006399601
      stderr: 6.386493761847456
      samples: 151
    xy:
      mean: 59.64919399083787
      stderr: 3.515344793667038
      samples: 151
    xz:
      mean: -0.8063191937343126
      stderr: 0.713206769904249
      samples: 151
    yy:
      mean: -97.02516951616326
      stderr: 6.185852128164087
      samples: 151
    yz:
      mean: -0.0765791354674815
      stderr: 0.7898971605452388
      samples: 151
    zz:
      mean: -68.66680730937489
      stderr: 4.821075083889905
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0005617999004875209
      stderr: 3.601866512174996e-05
      samples: 151
    xy:
      mean: 1.84081515410907e-05
      stderr: 8.074986894685421e-06
      samples: 151
    xz:
      mean: -9.195489736822402e-06
      stderr: 1.0256256809764013e-05
      samples: 151
    yy:
      mean: -0.0005462465867975151
      stderr: 2.619222306539312e-05
      samples: 151
    yz:
      mean: -3.1888737389797413e-06
      stderr: 9.899873425690468e-06
      samples: 151
    zz:
      mean: -0.00040856381714796916
      stderr: 2.941639898861471e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.48884721125423825
      stderr: 0.08990066791025964
      samples: 151
    xy:
      mean: 2.9253909644417937
      stderr: 0.064620993185085
      samples: 151
    xz:
      mean: -0.011472899901085272
      stderr: 0.04706568018656118
      samples: 151
    yy:
      mean: 0.23593443377767412
      stderr: 0.10047255776966296
      samples: 151
    yz:
      mean: 0.02061918760480182
      stderr: 0.05068948832489269
      samples: 151
    zz:
      mean: 0.19731129952644477
      stderr: 0.09670349635672996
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
      mean: 1.2249999999999968
      stderr: 1.922962686383564e-15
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
      mean: -96.02285907515082
      stderr: 6.3967963590391514
      samples: 151
    xy:
      mean: 64.79960336343122
      stderr: 3.5337942919422822
      samples: 151
    xz:
      mean: -0.8178012891251342
      stderr: 0.7232662785496379
      samples: 151
    yy:
      mean: -96.78978132897234
      stderr: 6.170394780092225
      samples: 151
    yz:
      mean: -0.05596313673641859
      stderr: 0.8045595624046581
      samples: 151
    zz:
      mean: -68.46990457366559
      stderr: 4.884808467271819
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0011.h5
  particle_steps_per_second: 1562748.7915623637
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 959.644639047

