coordination:
  Z:
    mean: 2.8737408637873765
    stderr: 0.015134338239681357
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.464589800845996
    stderr: 0.014012315282958137
    samples: 301
  Z_s0_s0:
    mean: 1.5117186790842914
    stderr: 0.012585264008378042
    samples: 301
  Z_s0_s1:
    mean: 0.9528711217617052
    stderr: 0.007537745214850245
    samples: 301
  Z_s1:
    mean: 3.991272871522781
    stderr: 0.025683196462341098
    samples: 301
  Z_s1_s0:
    mean: 2.602618138543164
    stderr: 0.020588169765934288
    samples: 301
  Z_s1_s1:
    mean: 1.3886547329796204
    stderr: 0.020529640734239338
    samples: 301
  Z_sliding:
    mean: 0.3510830564784053
    stderr: 0.003624987412030796
    samples: 301
  Z_sticking:
    mean: 2.5226578073089705
    stderr: 0.016707676907922766
    samples: 301
  Z_within_gap_min:
    mean: 3.7324518272425222
    stderr: 0.010218137654092886
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 718.4352159468439
    stderr: 3.7835845599203397
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.8737408637873765
    stderr: 0.015134338239681357
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.464589800845996
    stderr: 0.014012315282958137
    samples: 301
  Z_s0_s0:
    mean: 1.5117186790842914
    stderr: 0.012585264008378042
    samples: 301
  Z_s0_s1:
    mean: 0.9528711217617052
    stderr: 0.007537745214850245
    samples: 301
  Z_s1:
    mean: 3.991272871522781
    stderr: 0.025683196462341098
    samples: 301
  Z_s1_s0:
    mean: 2.602618138543164
    stderr: 0.020588169765934288
    samples: 301
  Z_s1_s1:
    mean: 1.3886547329796204
    stderr: 0.020529640734239338
    samples: 301
  Z_sliding:
    mean: 0.3510830564784053
    stderr: 0.003624987412030796
    samples: 301
  Z_sticking:
    mean: 2.5226578073089705
    stderr: 0.016707676907922766
    samples: 301
  Z_within_gap_min:
    mean: 3.7324518272425222
    stderr: 0.010218137654092886
    samples: 301
  Z_without_rattlers:
    mean: 3.3862986250368774
    stderr: 0.013138626753271314
    samples: 301
  contacts:
    mean: 718.4352159468439
    stderr: 3.7835845599203397
    samples: 301
  rattler_fraction:
    mean: 0.20855813953488378
    stderr: 0.0031462266323761742
    samples: 301
force_distribution:
  contacts:
    mean: 715.1311475409836
    stderr: 4.085329669877986
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.12389240997018965
    stderr: 0.0021294535508025294
    samples: 61
  fraction_sticking:
    mean: 0.8761075900298104
    stderr: 0.0021294535508025307
    samples: 61
  mean_normal_force:
    mean: 553.9037447781934
    stderr: 22.734676143911855
    samples: 61
  mean_tangential_force:
    mean: 198.58452838884546
    stderr: 7.537522251739075
    samples: 61
  outside_fraction:
    mean: 0.0013387465434887287
    stderr: 0.00020947315045172799
    samples: 61
  tangential_outside_fraction:
    mean: 0.00043711839239123356
    stderr: 0.00014752995036624176
    samples: 61
  theta_second_moment:
    mean: 1.7675508547697927
    stderr: 0.013449215647598862
    samples: 61
  theta_second_moment_run: 1.8825901038302846
  underflow_fraction:
    mean: 0.0007143023519950462
    stderr: 0.00013671257648934543
    samples: 61
force_distribution_contact:
  contacts:
    mean: 715.1311475409836
    stderr: 4.085329669877986
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.12389240997018965
    stderr: 0.0021294535508025294
    samples: 61
  fraction_sticking:
    mean: 0.8761075900298104
    stderr: 0.0021294535508025307
    samples: 61
  mean_normal_force:
    mean: 553.9680405718925
    stderr: 22.749805026138596
    samples: 61
  mean_tangential_force:
    mean: 198.58452838884546
    stderr: 7.537522251739075
    samples: 61
  outside_fraction:
    mean: 0.0006244441914936823
    stderr: 0.00017288091360993931
    samples: 61
  tangential_outside_fraction:
    mean: 0.00043711839239123356
    stderr: 0.00014752995036624176
    samples: 61
  theta_second_moment:
    mean: 1.7675632630520757
    stderr: 0.013467347827537559
    samples: 61
  theta_second_moment_run: 1.8826281284693704
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 933.9672131147541
    stderr: 2.5820836484972935
    samples: 61
  fraction_frictionless:
    mean: 0.23434216855682435
    stderr: 0.0034471688012201627
    samples: 61
  fraction_sliding:
    mean: 0.09475461864737324
    stderr: 0.0015417208623846176
    samples: 61
  fraction_sticking:
    mean: 0.6709032127958025
    stderr: 0.00390969037852025
    samples: 61
  mean_normal_force:
    mean: 426.42495136618845
    stderr: 19.201492435333158
    samples: 61
  mean_tangential_force:
    mean: 152.73698651047843
    stderr: 6.381792240280694
    samples: 61
  outside_fraction:
    mean: 0.14285305057353623
    stderr: 0.0026268514863378267
    samples: 61
  tangential_outside_fraction:
    mean: 0.003074088990806144
    stderr: 0.0003268477978186259
    samples: 61
  theta_second_moment:
    mean: 2.3151344341600106
    stderr: 0.02429379777882209
    samples: 61
  theta_second_moment_run: 2.4605768978657716
  underflow_fraction:
    mean: 0.13927420307033592
    stderr: 0.002321153143889202
    samples: 61
mobilization:
  contacts:
    mean: 715.1311475409836
    stderr: 4.085329669877986
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.12389240997018965
    stderr: 0.0021294535508025294
    samples: 61
  sliding_fraction:
    mean: 0.12389240997018965
    stderr: 0.0021294535508025294
    samples: 61
  sticking_fraction:
    mean: 0.8761075900298104
    stderr: 0.0021294535508025307
    samples: 61
physics:
  box: 8.98283 x 8.98283 x 8.98283 (Lees-Edwards offset 1.8535e-05)
  contact_stiffness: 5227532.961908996
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 5.22753e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000115273 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 383 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.41491e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.53"
rheology:
  N1:
    mean: 0.08399638356708261
    stderr: 9.062915976553704
    samples: 301
  N2:
    mean: -48.69783771379142
    stderr: 3.7869305964044524
    samples: 301
  eta_s:
    mean: 133.44042895219067
    stderr: 7.4121134434635625
    samples: 301
  eta_s_contact:
    mean: 127.06714725608644
    stderr: 7.3583418855842
    samples: 301
  eta_s_kinetic:
    mean: -0.00015210889886940559
    stderr: 0.00015564747391118603
    samples: 301
  eta_s_lubrication:
    mean: 4.04843380500325
    stderr: 0.054988995401977214
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.324999999999993
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.000587035940752153
    stderr: 1.9923099760363194e-05
    samples: 301
  mean_overlap:
    mean: 0.00010821338650882979
    stderr: 4.645181961957989e-06
    samples: 301
  particle_pressure:
    mean: 220.66991097049686
    stderr: 10.73062648387824
    samples: 301
  shear_stress:
    mean: 133.44042895219067
    stderr: 7.4121134434635625
    samples: 301
  stress_contact:
    xx:
      mean: -236.1930684872361
      stderr: 10.961148448563845
      samples: 301
    xy:
      mean: 127.06714725608644
      stderr: 7.3583418855842
      samples: 301
    xz:
      mean: -3.870095995938204
      stderr: 3.668384947625611
      samples: 301
    yy:
      mean: -237.17363262319287
      stderr: 11.253463127900186
      samples: 301
    yz:
      mean: 1.0947874625035656
      stderr: 2.2609560372541164
      samples: 301
    zz:
      mean: -188.5370233430833
      stderr: 10.576236854355207
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.012208159105906226
      stderr: 0.0006735550851728988
      samples: 301
    xy:
      mean: -0.00015210889886940559
      stderr: 0.00015564747391118603
      samples: 301
    xz:
      mean: 0.00011504140813425964
      stderr: 9.526309276043528e-05
      samples: 301
    yy:
      mean: -0.011625351587853364
      stderr: 0.0002147559164996854
      samples: 301
    yz:
      mean: 5.032785954295369e-05
      stderr: 7.359715678376504e-05
      samples: 301
    zz:
      mean: -0.008902164568589202
      stderr: 0.00023912497219359785
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6412493063740227
      stderr: 0.08610950398306948
      samples: 301
    xy:
      mean: 4.04843380500325
      stderr: 0.054988995401977214
      samples: 301
    xz:
      mean: -0.03929992590007007
      stderr: 0.04146847431590209
      samples: 301
    yy:
      mean: 0.25473563849753217
      stderr: 0.06797465585970783
      samples: 301
    yz:
      mean: 0.0006593931795443
      stderr: 0.057869825867317995
      samples: 301
    zz:
      mean: 0.3132408851601335
      stderr: 0.06374986069591514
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
      mean: 1.324999999999993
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
      mean: -236.84652595271612
      stderr: 10.958210042674246
      samples: 301
    xy:
      mean: 133.44042895219067
      stderr: 7.4121134434635625
      samples: 301
    xz:
      mean: -3.909280880430141
      stderr: 3.720576366503744
      samples: 301
    yy:
      mean: -236.93052233628333
      stderr: 11.270453757065116
      samples: 301
    yz:
      mean: 1.0954971835426557
      stderr: 2.2697915204179235
      samples: 301
    zz:
      mean: -188.23268462249166
      stderr: 10.608013638108654
      samples: 301
run:
  dt: 1.4060986514577333e-05
  events: 301
  final_strain: 7.000002063380618
  output: results/point-0036.h5
  particle_steps_per_second: 2172998.5690107453
  particles: 500
  seed: 1
  status: complete
  steps: 484316
  wall_seconds: 111.43955797

