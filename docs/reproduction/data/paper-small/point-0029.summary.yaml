coordination:
  Z:
    mean: 3.333780730897009
    stderr: 0.014694842918395224
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.877993210246355
    stderr: 0.012304307174951094
    samples: 301
  Z_s0_s0:
    mean: 1.7847793330065538
    stderr: 0.009403512115684277
    samples: 301
  Z_s0_s1:
    mean: 1.0932138772398023
    stderr: 0.007409056699679041
    samples: 301
  Z_s1:
    mean: 4.578692914166711
    stderr: 0.031226507104310672
    samples: 301
  Z_s1_s0:
    mean: 2.9859423811176673
    stderr: 0.020236677254347284
    samples: 301
  Z_s1_s1:
    mean: 1.5927505330490406
    stderr: 0.020690613662146924
    samples: 301
  Z_sliding:
    mean: 1.0108837209302328
    stderr: 0.009049002432493713
    samples: 301
  Z_sticking:
    mean: 2.32289700996678
    stderr: 0.019995785754361332
    samples: 301
  Z_within_gap_min:
    mean: 4.223016611295681
    stderr: 0.013548568452600798
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 833.4451827242525
    stderr: 3.673710729598807
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.333780730897009
    stderr: 0.014694842918395224
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.877993210246355
    stderr: 0.012304307174951094
    samples: 301
  Z_s0_s0:
    mean: 1.7847793330065538
    stderr: 0.009403512115684277
    samples: 301
  Z_s0_s1:
    mean: 1.0932138772398023
    stderr: 0.007409056699679041
    samples: 301
  Z_s1:
    mean: 4.578692914166711
    stderr: 0.031226507104310672
    samples: 301
  Z_s1_s0:
    mean: 2.9859423811176673
    stderr: 0.020236677254347284
    samples: 301
  Z_s1_s1:
    mean: 1.5927505330490406
    stderr: 0.020690613662146924
    samples: 301
  Z_sliding:
    mean: 1.0108837209302328
    stderr: 0.009049002432493713
    samples: 301
  Z_sticking:
    mean: 2.32289700996678
    stderr: 0.019995785754361332
    samples: 301
  Z_within_gap_min:
    mean: 4.223016611295681
    stderr: 0.013548568452600798
    samples: 301
  Z_without_rattlers:
    mean: 3.757082424792739
    stderr: 0.01501753099584722
    samples: 301
  contacts:
    mean: 833.4451827242525
    stderr: 3.673710729598807
    samples: 301
  rattler_fraction:
    mean: 0.15188039867109646
    stderr: 0.0021141271565489864
    samples: 301
force_distribution:
  contacts:
    mean: 834.7213114754098
    stderr: 4.020516451855394
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.30505030628166624
    stderr: 0.0032555718261460223
    samples: 61
  fraction_sticking:
    mean: 0.6949496937183334
    stderr: 0.0032555718261460236
    samples: 61
  mean_normal_force:
    mean: 951.6806304983859
    stderr: 49.85678506383283
    samples: 61
  mean_tangential_force:
    mean: 254.94743343990427
    stderr: 12.82851599106672
    samples: 61
  outside_fraction:
    mean: 0.0011641028831649845
    stderr: 0.00019352624022862203
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005065671639307459
    stderr: 0.00012523539790866892
    samples: 61
  theta_second_moment:
    mean: 1.8227207237183711
    stderr: 0.008850476233716624
    samples: 61
  theta_second_moment_run: 2.040187273700959
  underflow_fraction:
    mean: 0.0005613109094849825
    stderr: 0.0001085997744495717
    samples: 61
force_distribution_contact:
  contacts:
    mean: 834.7213114754098
    stderr: 4.020516451855394
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.30505030628166624
    stderr: 0.0032555718261460223
    samples: 61
  fraction_sticking:
    mean: 0.6949496937183334
    stderr: 0.0032555718261460236
    samples: 61
  mean_normal_force:
    mean: 951.7823698429199
    stderr: 49.90844697463174
    samples: 61
  mean_tangential_force:
    mean: 254.94743343990427
    stderr: 12.82851599106672
    samples: 61
  outside_fraction:
    mean: 0.0006027919736800016
    stderr: 0.0001371692750144579
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005065671639307459
    stderr: 0.00012523539790866892
    samples: 61
  theta_second_moment:
    mean: 1.8227276508010706
    stderr: 0.008864826911779453
    samples: 61
  theta_second_moment_run: 2.040398659684885
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1055.9180327868853
    stderr: 3.2013547781115443
    samples: 61
  fraction_frictionless:
    mean: 0.20957582704657876
    stderr: 0.0028927327652753443
    samples: 61
  fraction_sliding:
    mean: 0.24102160533547454
    stderr: 0.0026245490628853682
    samples: 61
  fraction_sticking:
    mean: 0.5494025676179468
    stderr: 0.0033126631998413435
    samples: 61
  mean_normal_force:
    mean: 755.4777008003117
    stderr: 40.619186463763725
    samples: 61
  mean_tangential_force:
    mean: 202.34610436800747
    stderr: 10.457495997633897
    samples: 61
  outside_fraction:
    mean: 0.12762756724467017
    stderr: 0.0024897682628251035
    samples: 61
  tangential_outside_fraction:
    mean: 0.0026202824466494204
    stderr: 0.00026925770773690013
    samples: 61
  theta_second_moment:
    mean: 2.3120996383252854
    stderr: 0.016475551050093504
    samples: 61
  theta_second_moment_run: 2.5827459662882575
  underflow_fraction:
    mean: 0.12440983527468626
    stderr: 0.00233838095310039
    samples: 61
mobilization:
  contacts:
    mean: 834.7213114754098
    stderr: 4.020516451855394
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.305070009938665
    stderr: 0.0032565126087364116
    samples: 61
  sliding_fraction:
    mean: 0.30505030628166624
    stderr: 0.0032555718261460223
    samples: 61
  sticking_fraction:
    mean: 0.6949496937183334
    stderr: 0.0032555718261460236
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 3.72821e-05)
  contact_stiffness: 10446138.270684475
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.04461e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000128679 d_s (1.28679 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 409 times so far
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
    mean: -4.0550716136072
    stderr: 6.7862377122009905
    samples: 301
  N2:
    mean: -101.91162301339318
    stderr: 9.826693236011605
    samples: 301
  eta_s:
    mean: 246.02685615790747
    stderr: 12.426454593791904
    samples: 301
  eta_s_contact:
    mean: 238.36833852794751
    stderr: 12.450350574963636
    samples: 301
  eta_s_kinetic:
    mean: -0.0004249604764704079
    stderr: 0.00013604386552280683
    samples: 301
  eta_s_lubrication:
    mean: 5.258942590436369
    stderr: 0.05136185527403726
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
    mean: 0.0005358549094827763
    stderr: 3.2260218333256964e-05
    samples: 301
  mean_overlap:
    mean: 9.260926048233318e-05
    stderr: 5.105767842210687e-06
    samples: 301
  particle_pressure:
    mean: 463.7297362504207
    stderr: 27.297845388101447
    samples: 301
  shear_stress:
    mean: 246.02685615790747
    stderr: 12.426454593791904
    samples: 301
  stress_contact:
    xx:
      mean: -499.62041912453805
      stderr: 27.378670723765087
      samples: 301
    xy:
      mean: 238.36833852794751
      stderr: 12.450350574963636
      samples: 301
    xz:
      mean: 4.124047077302503
      stderr: 2.405416573808312
      samples: 301
    yy:
      mean: -496.66005670885204
      stderr: 31.352604563524974
      samples: 301
    yz:
      mean: -3.506884922097364
      stderr: 3.2287115160664075
      samples: 301
    zz:
      mean: -394.8882709014933
      stderr: 23.740683475223953
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.014030024901076138
      stderr: 0.0004550723164360701
      samples: 301
    xy:
      mean: -0.0004249604764704079
      stderr: 0.00013604386552280683
      samples: 301
    xz:
      mean: 7.145479453995135e-05
      stderr: 0.00015040990159524337
      samples: 301
    yy:
      mean: -0.01364284682277579
      stderr: 0.00043461051168232904
      samples: 301
    yz:
      mean: 0.00014916739242782986
      stderr: 0.00015086586778621875
      samples: 301
    zz:
      mean: -0.010901199973065302
      stderr: 0.00040139893824309733
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7692091811834143
      stderr: 0.1291878428105561
      samples: 301
    xy:
      mean: 5.258942590436369
      stderr: 0.05136185527403726
      samples: 301
    xz:
      mean: 0.032302562169571024
      stderr: 0.06051687707053564
      samples: 301
    yy:
      mean: 0.32511283865945834
      stderr: 0.10691210436132322
      samples: 301
    yz:
      mean: 0.023679275252965246
      stderr: 0.051502507050130854
      samples: 301
    zz:
      mean: 0.4622083978440502
      stderr: 0.1018581563909687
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
      mean: -500.4036583306224
      stderr: 27.384408231743933
      samples: 301
    xy:
      mean: 246.02685615790747
      stderr: 12.426454593791904
      samples: 301
    xz:
      mean: 4.156421094266615
      stderr: 2.414865737763569
      samples: 301
    yy:
      mean: -496.3485867170155
      stderr: 31.385926470861122
      samples: 301
    yz:
      mean: -3.4830564794519705
      stderr: 3.2320584025821373
      samples: 301
    zz:
      mean: -394.4369637036222
      stderr: 23.727536150953146
      samples: 301
run:
  dt: 9.946866670758467e-06
  events: 301
  final_strain: 7.000004227261738
  output: results/point-0029.h5
  particle_steps_per_second: 2791349.8734442564
  particles: 500
  seed: 1
  status: complete
  steps: 683933
  wall_seconds: 122.509364825

