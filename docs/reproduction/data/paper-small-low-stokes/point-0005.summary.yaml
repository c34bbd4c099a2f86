coordination:
  Z:
    mean: 3.4525298013245047
    stderr: 0.02871952510224336
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.0055911410270317
    stderr: 0.029687114821808244
    samples: 151
  Z_s0_s0:
    mean: 1.8861506170158868
    stderr: 0.02483989316151146
    samples: 151
  Z_s0_s1:
    mean: 1.1194405240111451
    stderr: 0.007675070509616754
    samples: 151
  Z_s1:
    mean: 4.673272709301175
    stderr: 0.04620035969572419
    samples: 151
  Z_s1_s0:
    mean: 3.057576356627458
    stderr: 0.020963252287460772
    samples: 151
  Z_s1_s1:
    mean: 1.6156963526737171
    stderr: 0.03142263131278188
    samples: 151
  Z_sliding:
    mean: 1.0025165562913907
    stderr: 0.011976322827443724
    samples: 151
  Z_sticking:
    mean: 2.4500132450331136
    stderr: 0.033156312585771244
    samples: 151
  Z_within_gap_min:
    mean: 4.308980132450331
    stderr: 0.018192680781209232
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 863.1324503311258
    stderr: 7.179881275560834
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.4525298013245047
    stderr: 0.02871952510224336
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.0055911410270317
    stderr: 0.029687114821808244
    samples: 151
  Z_s0_s0:
    mean: 1.8861506170158868
    stderr: 0.02483989316151146
    samples: 151
  Z_s0_s1:
    mean: 1.1194405240111451
    stderr: 0.007675070509616754
    samples: 151
  Z_s1:
    mean: 4.673272709301175
    stderr: 0.04620035969572419
    samples: 151
  Z_s1_s0:
    mean: 3.057576356627458
    stderr: 0.020963252287460772
    samples: 151
  Z_s1_s1:
    mean: 1.6156963526737171
    stderr: 0.03142263131278188
    samples: 151
  Z_sliding:
    mean: 1.0025165562913907
    stderr: 0.011976322827443724
    samples: 151
  Z_sticking:
    mean: 2.4500132450331136
    stderr: 0.033156312585771244
    samples: 151
  Z_within_gap_min:
    mean: 4.308980132450331
    stderr: 0.018192680781209232
    samples: 151
  Z_without_rattlers:
    mean: 3.833766465013436
    stderr: 0.016542756449501782
    samples: 151
  contacts:
    mean: 863.1324503311258
    stderr: 7.179881275560834
    samples: 151
  rattler_fraction:
    mean: 0.1341324503311258
    stderr: 0.0051731975492008515
    samples: 151
force_distribution:
  contacts:
    mean: 864.741935483871
    stderr: 9.251513207605232
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.2920267845264627
    stderr: 0.006702106843888398
    samples: 31
  fraction_sticking:
    mean: 0.7079732154735371
    stderr: 0.0067021068438884
    samples: 31
  mean_normal_force:
    mean: 1207.3458707861234
    stderr: 159.2245165584009
    samples: 31
  mean_tangential_force:
    mean: 319.4657450190315
    stderr: 40.53153561871609
    samples: 31
  outside_fraction:
    mean: 0.0009520671558090352
    stderr: 0.0002610015941826533
    samples: 31
  tangential_outside_fraction:
    mean: 0.00029873466860801427
    stderr: 0.00013146316711196975
    samples: 31
  theta_second_moment:
    mean: 1.8256210228396839
    stderr: 0.018780815981482943
    samples: 31
  theta_second_moment_run: 2.1720395306253977
  underflow_fraction:
    mean: 0.00029190840197327044
    stderr: 0.00013208657228338044
    samples: 31
force_distribution_contact:
  contacts:
    mean: 864.741935483871
    stderr: 9.251513207605232
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.2920267845264627
    stderr: 0.006702106843888398
    samples: 31
  fraction_sticking:
    mean: 0.7079732154735371
    stderr: 0.0067021068438884
    samples: 31
  mean_normal_force:
    mean: 1207.4535171241268
    stderr: 159.25548621928868
    samples: 31
  mean_tangential_force:
    mean: 319.4657450190315
    stderr: 40.53153561871609
    samples: 31
  outside_fraction:
    mean: 0.0006601587538357647
    stderr: 0.00018053336494026375
    samples: 31
  tangential_outside_fraction:
    mean: 0.00029873466860801427
    stderr: 0.00013146316711196975
    samples: 31
  theta_second_moment:
    mean: 1.825457764044594
    stderr: 0.018755030157188286
    samples: 31
  theta_second_moment_run: 2.171893114752294
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1075.3225806451612
    stderr: 5.119624538091655
    samples: 31
  fraction_frictionless:
    mean: 0.19597841985648792
    stderr: 0.004258784025454609
    samples: 31
  fraction_sliding:
    mean: 0.23449464837656106
    stderr: 0.004165586052675813
    samples: 31
  fraction_sticking:
    mean: 0.569526931766951
    stderr: 0.00885871714880687
    samples: 31
  mean_normal_force:
    mean: 979.0990973450486
    stderr: 135.5506735065877
    samples: 31
  mean_tangential_force:
    mean: 258.8995707929578
    stderr: 34.57166501453354
    samples: 31
  outside_fraction:
    mean: 0.11714187646238325
    stderr: 0.003362934305459676
    samples: 31
  tangential_outside_fraction:
    mean: 0.0024327122793197857
    stderr: 0.0004059124552287832
    samples: 31
  theta_second_moment:
    mean: 2.2728830542150873
    stderr: 0.028760239857742242
    samples: 31
  theta_second_moment_run: 2.69937318393204
  underflow_fraction:
    mean: 0.11465373364484951
    stderr: 0.0032093846393393957
    samples: 31
mobilization:
  contacts:
    mean: 864.741935483871
    stderr: 9.251513207605232
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.2920641202492823
    stderr: 0.006701511665546289
    samples: 31
  sliding_fraction:
    mean: 0.2920267845264627
    stderr: 0.006702106843888398
    samples: 31
  sticking_fraction:
    mean: 0.7079732154735371
    stderr: 0.0067021068438884
    samples: 31
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 1.16303e-05)
  contact_stiffness: 10697152.557608917
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.06972e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 6.90797e-05 d_s (0.690797 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 2.45737e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 237 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.51816e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.56"
rheology:
  N1:
    mean: -11.413049326326412
    stderr: 11.318856808414314
    samples: 151
  N2:
    mean: -95.36661009974603
    stderr: 11.314937547630278
    samples: 151
  eta_s:
    mean: 294.7414331606352
    stderr: 24.367564297953862
    samples: 151
  eta_s_contact:
    mean: 287.0866822740278
    stderr: 24.41265445694251
    samples: 151
  eta_s_kinetic:
    mean: -1.6097873028794167e-05
    stderr: 1.3183445003605097e-05
    samples: 151
  eta_s_lubrication:
    mean: 5.254766984480549
    stderr: 0.09934824727056439
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.400000000000004
    stderr: 1.538370149106851e-15
    samples: 151
  max_overlap:
    mean: 0.0006331895628079457
    stderr: 5.0715417644942106e-05
    samples: 151
  mean_overlap:
    mean: 0.00011012365667564125
    stderr: 9.721196525320769e-06
    samples: 151
  particle_pressure:
    mean: 582.5295424502316
    stderr: 55.826989242121705
    samples: 151
  shear_stress:
    mean: 294.7414331606352
    stderr: 24.367564297953862
    samples: 151
  stress_contact:
    xx:
      mean: -621.2196511420008
      stderr: 62.102860543633206
      samples: 151
    xy:
      mean: 287.0866822740278
      stderr: 24.41265445694251
      samples: 151
    xz:
      mean: -6.47551480205194
      stderr: 7.150163749668205
      samples: 151
    yy:
      mean: -610.746197136847
      stderr: 46.59150681141949
      samples: 151
    yz:
      mean: 7.687760519084941
      stderr: 5.3832719576350385
      samples: 151
    zz:
      mean: -515.6888893858106
      stderr: 51.62520695933344
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.000934296207104047
      stderr: 4.533146985735032e-05
      samples: 151
    xy:
      mean: -1.6097873028794167e-05
      stderr: 1.3183445003605097e-05
      samples: 151
    xz:
      mean: 6.5476136850371206e-06
      stderr: 1.2958046293333333e-05
      samples: 151
    yy:
      mean: -0.0009352748756661068
      stderr: 5.624109555687797e-05
      samples: 151
    yz:
      mean: -6.809859008798031e-06
      stderr: 1.0430653751446172e-05
      samples: 151
    zz:
      mean: -0.0007341298378940359
      stderr: 4.2321304884075035e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.7065265961567738
      stderr: 0.1354802861345267
      samples: 151
    xy:
      mean: 5.254766984480549
      stderr: 0.09934824727056439
      samples: 151
    xz:
      mean: 0.04641871926804304
      stderr: 0.1018563330916769
      samples: 151
    yy:
      mean: 0.23306970368419705
      stderr: 0.14608390481663566
      samples: 151
    yz:
      mean: 0.13601423748588368
      stderr: 0.11339266637165556
      samples: 151
    zz:
      mean: 0.5421709073564801
      stderr: 0.1424111041792123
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
      mean: 1.400000000000004
      stderr: 1.538370149106851e-15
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
      mean: -621.9271120343643
      stderr: 62.14045273733742
      samples: 151
    xy:
      mean: 294.7414331606352
      stderr: 24.367564297953862
      samples: 151
    xz:
      mean: -6.429089535170216
      stderr: 7.165510306653579
      samples: 151
    yy:
      mean: -610.5140627080382
      stderr: 46.62940899167531
      samples: 151
    yz:
      mean: 7.8237679467118255
      stderr: 5.379485351435239
      samples: 151
    zz:
      mean: -515.1474526082922
      stderr: 51.637879690962414
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0005.h5
  particle_steps_per_second: 1105190.8942283734
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 1356.945218995

