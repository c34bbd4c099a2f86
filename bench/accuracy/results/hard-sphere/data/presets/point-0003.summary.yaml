coordination:
  Z:
    mean: 3.461966777408639
    stderr: 0.04645440039682745
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.9805838461957412
    stderr: 0.04217919372906127
    samples: 301
  Z_s0_s0:
    mean: 1.858794909500209
    stderr: 0.030711324351349552
    samples: 301
  Z_s0_s1:
    mean: 1.121788936695532
    stderr: 0.01788016828304172
    samples: 301
  Z_s1:
    mean: 4.776788813408046
    stderr: 0.06303410360398363
    samples: 301
  Z_s1_s0:
    mean: 3.063990677840036
    stderr: 0.04883687754920349
    samples: 301
  Z_s1_s1:
    mean: 1.7127981355680073
    stderr: 0.021502556471503478
    samples: 301
  Z_sliding:
    mean: 0.851481727574751
    stderr: 0.004871326983122977
    samples: 301
  Z_sticking:
    mean: 2.6104850498338887
    stderr: 0.04444574406795634
    samples: 301
  Z_within_gap_min:
    mean: 4.478405315614618
    stderr: 0.025420510877359703
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 865.4916943521595
    stderr: 11.613600099206865
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.461966777408639
    stderr: 0.04645440039682745
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.9805838461957412
    stderr: 0.04217919372906127
    samples: 301
  Z_s0_s0:
    mean: 1.858794909500209
    stderr: 0.030711324351349552
    samples: 301
  Z_s0_s1:
    mean: 1.121788936695532
    stderr: 0.01788016828304172
    samples: 301
  Z_s1:
    mean: 4.776788813408046
    stderr: 0.06303410360398363
    samples: 301
  Z_s1_s0:
    mean: 3.063990677840036
    stderr: 0.04883687754920349
    samples: 301
  Z_s1_s1:
    mean: 1.7127981355680073
    stderr: 0.021502556471503478
    samples: 301
  Z_sliding:
    mean: 0.851481727574751
    stderr: 0.004871326983122977
    samples: 301
  Z_sticking:
    mean: 2.6104850498338887
    stderr: 0.04444574406795634
    samples: 301
  Z_within_gap_min:
    mean: 4.478405315614618
    stderr: 0.025420510877359703
    samples: 301
  Z_without_rattlers:
    mean: 3.9625605940233917
    stderr: 0.0348184639926216
    samples: 301
  contacts:
    mean: 865.4916943521595
    stderr: 11.613600099206865
    samples: 301
  rattler_fraction:
    mean: 0.1566511627906977
    stderr: 0.0058480513777578545
    samples: 301
force_distribution:
  contacts:
    mean: 867.2459016393443
    stderr: 12.136922188122279
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.24663322807387295
    stderr: 0.003965769664661851
    samples: 61
  fraction_sticking:
    mean: 0.7533667719261271
    stderr: 0.003965769664661847
    samples: 61
  mean_normal_force:
    mean: 944.951927118954
    stderr: 119.3536872065631
    samples: 61
  mean_tangential_force:
    mean: 237.43271277774048
    stderr: 28.890023335906367
    samples: 61
  outside_fraction:
    mean: 0.002761999137672124
    stderr: 0.0002885998097942666
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005139763151610245
    stderr: 0.0001246076537940764
    samples: 61
  theta_second_moment:
    mean: 1.7606460023788668
    stderr: 0.0109781730212661
    samples: 61
  theta_second_moment_run: 2.5854405715210365
  underflow_fraction:
    mean: 0.0023799937589493816
    stderr: 0.00025536893174392633
    samples: 61
force_distribution_contact:
  contacts:
    mean: 867.2459016393443
    stderr: 12.136922188122279
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.24663322807387295
    stderr: 0.003965769664661851
    samples: 61
  fraction_sticking:
    mean: 0.7533667719261271
    stderr: 0.003965769664661847
    samples: 61
  mean_normal_force:
    mean: 945.1751826790514
    stderr: 119.29771388826414
    samples: 61
  mean_tangential_force:
    mean: 237.43271277774048
    stderr: 28.890023335906367
    samples: 61
  outside_fraction:
    mean: 0.0004028887451214066
    stderr: 9.459070111480998e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005139763151610245
    stderr: 0.0001246076537940764
    samples: 61
  theta_second_moment:
    mean: 1.7605749639920025
    stderr: 0.011042019009503693
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1118.032786885246
    stderr: 4.7489116248618854
    samples: 61
  fraction_frictionless:
    mean: 0.22520224191424154
    stderr: 0.00748974648995044
    samples: 61
  fraction_sliding:
    mean: 0.19058292102195049
    stderr: 0.001784944865093614
    samples: 61
  fraction_sticking:
    mean: 0.5842148370638083
    stderr: 0.008266075611302168
    samples: 61
  mean_normal_force:
    mean: 756.9363779846312
    stderr: 105.40787460862389
    samples: 61
  mean_tangential_force:
    mean: 190.16665109434652
    stderr: 25.55461633096964
    samples: 61
  outside_fraction:
    mean: 0.13770864318948808
    stderr: 0.004757578347577543
    samples: 61
  tangential_outside_fraction:
    mean: 0.0028871166065490214
    stderr: 0.00031333555633663456
    samples: 61
  theta_second_moment:
    mean: 2.2906685704799545
    stderr: 0.026258794838520148
    samples: 61
  theta_second_moment_run: 3.339289867861313
  underflow_fraction:
    mean: 0.13437536443325893
    stderr: 0.004472148150782266
    samples: 61
mobilization:
  contacts:
    mean: 867.2459016393443
    stderr: 12.136922188122279
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.24663322807387295
    stderr: 0.003965769664661851
    samples: 61
  sliding_fraction:
    mean: 0.24663322807387295
    stderr: 0.003965769664661851
    samples: 61
  sticking_fraction:
    mean: 0.7533667719261271
    stderr: 0.003965769664661847
    samples: 61
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 0.000111957)
  contact_stiffness: 1383773.2126338226
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.38377e+06 holds the mean overlap at 0.001 d_s (within 25%), set from 100000 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000411927 d_s (0.411927 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.00101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.44444e-05 (viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 476 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.00098e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.22222e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.22222e-05 (viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: -13.262393558737951
    stderr: 12.933148931697078
    samples: 301
  N2:
    mean: -67.64035318948619
    stderr: 18.31176891347545
    samples: 301
  eta_s:
    mean: 230.20035212802276
    stderr: 32.08969198015539
    samples: 301
  eta_s_contact:
    mean: 225.25175780787785
    stderr: 32.079793235154334
    samples: 301
  eta_s_kinetic:
    mean: -0.001364228540553105
    stderr: 0.0002485309203423687
    samples: 301
  eta_s_lubrication:
    mean: 2.512458548685488
    stderr: 0.06587635481243281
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
    mean: 0.0038444126605762688
    stderr: 0.0005201776932012584
    samples: 301
  mean_overlap:
    mean: 0.0006857678693372647
    stderr: 9.061769236356624e-05
    samples: 301
  particle_pressure:
    mean: 503.68252298821056
    stderr: 76.12195868934286
    samples: 301
  shear_stress:
    mean: 230.20035212802276
    stderr: 32.08969198015539
    samples: 301
  stress_contact:
    xx:
      mean: -534.5210297386585
      stderr: 80.97014340284788
      samples: 301
    xy:
      mean: 225.25175780787785
      stderr: 32.079793235154334
      samples: 301
    xz:
      mean: -2.569656984133383
      stderr: 2.746119742720651
      samples: 301
    yy:
      mean: -522.110906150092
      stderr: 82.14140377440833
      samples: 301
    yz:
      mean: 0.699240966275669
      stderr: 4.284731963143548
      samples: 301
    zz:
      mean: -454.4217714346563
      stderr: 65.44726392028078
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.020331349392912663
      stderr: 0.0012099338946838611
      samples: 301
    xy:
      mean: -0.001364228540553105
      stderr: 0.0002485309203423687
      samples: 301
    xz:
      mean: 0.00010098702038206882
      stderr: 0.0001502716526974196
      samples: 301
    yy:
      mean: -0.018887316841223193
      stderr: 0.0010033614452888194
      samples: 301
    yz:
      mean: 0.0003791696481666312
      stderr: 0.00017344155876849632
      samples: 301
    zz:
      mean: -0.015882627249783413
      stderr: 0.001357511613649864
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5295420024795655
      stderr: 0.18028914495604562
      samples: 301
    xy:
      mean: 2.512458548685488
      stderr: 0.06587635481243281
      samples: 301
    xz:
      mean: -0.03804085859726992
      stderr: 0.059821550340825806
      samples: 301
    yy:
      mean: 0.3212839351399821
      stderr: 0.1641205420443438
      samples: 301
    yz:
      mean: -0.0014768932739331927
      stderr: 0.0640440247235582
      samples: 301
    zz:
      mean: 0.26949771959928265
      stderr: 0.14762834903323954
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
      mean: -535.0709030905314
      stderr: 81.02732132101747
      samples: 301
    xy:
      mean: 230.20035212802276
      stderr: 32.08969198015539
      samples: 301
    xz:
      mean: -2.607596855710272
      stderr: 2.7591494720926355
      samples: 301
    yy:
      mean: -521.8085095317929
      stderr: 82.17844252891584
      samples: 301
    yz:
      mean: 0.6981432426499022
      stderr: 4.28949553190938
      samples: 301
    zz:
      mean: -454.1681563423068
      stderr: 65.49206355804505
      samples: 301
run:
  dt: 2.222222222222222e-05
  events: 301
  final_strain: 7.000012806606634
  output: /work/runs/hs-work/presets/point-0003.h5
  particle_steps_per_second: 3517226.5239539295
  particles: 500
  seed: 1
  status: complete
  steps: 315706
  wall_seconds: 44.879964064

