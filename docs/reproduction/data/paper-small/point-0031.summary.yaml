coordination:
  Z:
    mean: 3.5447707641196016
    stderr: 0.015086278405988465
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.08572517836719
    stderr: 0.013162729899085871
    samples: 301
  Z_s0_s0:
    mean: 1.9503658115934135
    stderr: 0.010699505116214989
    samples: 301
  Z_s0_s1:
    mean: 1.1353593667737787
    stderr: 0.007138006053820904
    samples: 301
  Z_s1:
    mean: 4.798581841622453
    stderr: 0.03471486116257124
    samples: 301
  Z_s1_s0:
    mean: 3.1010561808895716
    stderr: 0.019496344893271993
    samples: 301
  Z_s1_s1:
    mean: 1.6975256607328808
    stderr: 0.02939073442871762
    samples: 301
  Z_sliding:
    mean: 0.925355481727574
    stderr: 0.0090286901429788
    samples: 301
  Z_sticking:
    mean: 2.619415282392028
    stderr: 0.02050146444280116
    samples: 301
  Z_within_gap_min:
    mean: 4.504850498338868
    stderr: 0.01030578420197041
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 886.1926910299003
    stderr: 3.7715696014971134
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.5447707641196016
    stderr: 0.015086278405988465
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.08572517836719
    stderr: 0.013162729899085871
    samples: 301
  Z_s0_s0:
    mean: 1.9503658115934135
    stderr: 0.010699505116214989
    samples: 301
  Z_s0_s1:
    mean: 1.1353593667737787
    stderr: 0.007138006053820904
    samples: 301
  Z_s1:
    mean: 4.798581841622453
    stderr: 0.03471486116257124
    samples: 301
  Z_s1_s0:
    mean: 3.1010561808895716
    stderr: 0.019496344893271993
    samples: 301
  Z_s1_s1:
    mean: 1.6975256607328808
    stderr: 0.02939073442871762
    samples: 301
  Z_sliding:
    mean: 0.925355481727574
    stderr: 0.0090286901429788
    samples: 301
  Z_sticking:
    mean: 2.619415282392028
    stderr: 0.02050146444280116
    samples: 301
  Z_within_gap_min:
    mean: 4.504850498338868
    stderr: 0.01030578420197041
    samples: 301
  Z_without_rattlers:
    mean: 3.959227695104331
    stderr: 0.01657709139535269
    samples: 301
  contacts:
    mean: 886.1926910299003
    stderr: 3.7715696014971134
    samples: 301
  rattler_fraction:
    mean: 0.13162790697674412
    stderr: 0.0018220916101868367
    samples: 301
force_distribution:
  contacts:
    mean: 887.8032786885246
    stderr: 6.0989517075474975
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2579588110684417
    stderr: 0.003726871956883509
    samples: 61
  fraction_sticking:
    mean: 0.7420411889315586
    stderr: 0.00372687195688351
    samples: 61
  mean_normal_force:
    mean: 3725.4089130200864
    stderr: 627.8885593977278
    samples: 61
  mean_tangential_force:
    mean: 938.6842686739508
    stderr: 146.27257414716203
    samples: 61
  outside_fraction:
    mean: 0.0009319371303192242
    stderr: 0.00015713493196418436
    samples: 61
  tangential_outside_fraction:
    mean: 0.0006517742444423837
    stderr: 0.000138680846428322
    samples: 61
  theta_second_moment:
    mean: 1.773506842381906
    stderr: 0.01125974680151366
    samples: 61
  theta_second_moment_run: 2.6438287052516616
  underflow_fraction:
    mean: 0.0002731437419859324
    stderr: 6.63870731784452e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 887.8032786885246
    stderr: 6.0989517075474975
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2579588110684417
    stderr: 0.003726871956883509
    samples: 61
  fraction_sticking:
    mean: 0.7420411889315586
    stderr: 0.00372687195688351
    samples: 61
  mean_normal_force:
    mean: 3725.447114377214
    stderr: 627.812404528365
    samples: 61
  mean_tangential_force:
    mean: 938.6842686739508
    stderr: 146.27257414716203
    samples: 61
  outside_fraction:
    mean: 0.0006794921795238863
    stderr: 0.00015127325805463934
    samples: 61
  tangential_outside_fraction:
    mean: 0.0006517742444423837
    stderr: 0.000138680846428322
    samples: 61
  theta_second_moment:
    mean: 1.7735599495180987
    stderr: 0.011271684488580415
    samples: 61
  theta_second_moment_run: 2.643751720969913
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1126.7540983606557
    stderr: 2.743263556174756
    samples: 61
  fraction_frictionless:
    mean: 0.21213734311671814
    stderr: 0.004954743531719646
    samples: 61
  fraction_sliding:
    mean: 0.20290018352746395
    stderr: 0.0024614908951451115
    samples: 61
  fraction_sticking:
    mean: 0.584962473355818
    stderr: 0.007444407779286196
    samples: 61
  mean_normal_force:
    mean: 2968.7952949851283
    stderr: 527.9163840618733
    samples: 61
  mean_tangential_force:
    mean: 747.4403126462405
    stderr: 123.33128507270335
    samples: 61
  outside_fraction:
    mean: 0.12272311012411129
    stderr: 0.0022626097132780105
    samples: 61
  tangential_outside_fraction:
    mean: 0.0027208950998493914
    stderr: 0.0002660891589189082
    samples: 61
  theta_second_moment:
    mean: 2.25452237950443
    stderr: 0.019248295824876097
    samples: 61
  theta_second_moment_run: 3.355051437920498
  underflow_fraction:
    mean: 0.11989668761891414
    stderr: 0.0021035207305014946
    samples: 61
mobilization:
  contacts:
    mean: 887.8032786885246
    stderr: 6.0989517075474975
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.2579588110684417
    stderr: 0.003726871956883509
    samples: 61
  sliding_fraction:
    mean: 0.2579588110684417
    stderr: 0.003726871956883509
    samples: 61
  sticking_fraction:
    mean: 0.7420411889315586
    stderr: 0.00372687195688351
    samples: 61
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 8.93567e-06)
  contact_stiffness: 46391450.79062181
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.63915e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.00027e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 509 times so far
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
    mean: -15.110440830471015
    stderr: 21.848439015816563
    samples: 301
  N2:
    mean: -291.3195013374062
    stderr: 26.138433132430514
    samples: 301
  eta_s:
    mean: 825.7018296787608
    stderr: 89.11582468785932
    samples: 301
  eta_s_contact:
    mean: 817.6313577184271
    stderr: 89.11807586421367
    samples: 301
  eta_s_kinetic:
    mean: -0.002486062978376117
    stderr: 0.00019143052315701692
    samples: 301
  eta_s_lubrication:
    mean: 5.635458023311612
    stderr: 0.08119548923761678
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
    mean: 0.00043073152019246626
    stderr: 4.978051036818668e-05
    samples: 301
  mean_overlap:
    mean: 7.524022846608826e-05
    stderr: 8.691028126286431e-06
    samples: 301
  particle_pressure:
    mean: 1833.3377890398294
    stderr: 226.52280605400495
    samples: 301
  shear_stress:
    mean: 825.7018296787608
    stderr: 89.11582468785932
    samples: 301
  stress_contact:
    xx:
      mean: -1939.7173645742755
      stderr: 250.15455871943192
      samples: 301
    xy:
      mean: 817.6313577184271
      stderr: 89.11807586421367
      samples: 301
    xz:
      mean: -10.790064521341396
      stderr: 9.815238789483619
      samples: 301
    yy:
      mean: -1925.486446877103
      stderr: 228.74407012321413
      samples: 301
    yz:
      mean: 20.87205266217838
      stderr: 8.126069022004957
      samples: 301
    zz:
      mean: -1634.575426177476
      stderr: 201.12529687585285
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.025651742482873125
      stderr: 0.0008636889473348353
      samples: 301
    xy:
      mean: -0.002486062978376117
      stderr: 0.00019143052315701692
      samples: 301
    xz:
      mean: 0.0001638242843832905
      stderr: 0.00018191990942883376
      samples: 301
    yy:
      mean: -0.02422398466711338
      stderr: 0.0007194429022602671
      samples: 301
    yz:
      mean: -0.00012648258496524345
      stderr: 0.00018467424738573832
      samples: 301
    zz:
      mean: -0.02076713196124111
      stderr: 0.0008808361066049644
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7749003891873985
      stderr: 0.1332452043898156
      samples: 301
    xy:
      mean: 5.635458023311612
      stderr: 0.08119548923761678
      samples: 301
    xz:
      mean: 0.1295950744392008
      stderr: 0.0875622222068795
      samples: 301
    yy:
      mean: 0.10319498629409793
      stderr: 0.16104110571054395
      samples: 301
    yz:
      mean: 0.12138689080745249
      stderr: 0.09723987072657851
      samples: 301
    zz:
      mean: 0.508218771367977
      stderr: 0.15605322750944564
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
      mean: -1940.5179167059437
      stderr: 250.1754446382935
      samples: 301
    xy:
      mean: 825.7018296787608
      stderr: 89.11582468785932
      samples: 301
    xz:
      mean: -10.660305622617814
      stderr: 9.819578080248341
      samples: 301
    yy:
      mean: -1925.4074758754755
      stderr: 228.8266195133728
      samples: 301
    yz:
      mean: 20.993313070400887
      stderr: 8.157709544064742
      samples: 301
    zz:
      mean: -1634.0879745380691
      stderr: 201.13471957895348
      samples: 301
run:
  dt: 4.720034842270181e-06
  events: 301
  final_strain: 7.000001022123078
  output: results/point-0031.h5
  particle_steps_per_second: 2136488.349312972
  particles: 500
  seed: 1
  status: complete
  steps: 1425045
  wall_seconds: 333.501701626

