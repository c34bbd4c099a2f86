coordination:
  Z:
    mean: 2.874697674418604
    stderr: 0.023485453429217772
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.459760724724507
    stderr: 0.020030637494920848
    samples: 301
  Z_s0_s0:
    mean: 1.5193616905397314
    stderr: 0.015516491535239773
    samples: 301
  Z_s0_s1:
    mean: 0.9403990341847754
    stderr: 0.012882235671877877
    samples: 301
  Z_s1:
    mean: 4.008032925075621
    stderr: 0.03816816708248774
    samples: 301
  Z_s1_s0:
    mean: 2.5685525859076725
    stderr: 0.03518580787990531
    samples: 301
  Z_s1_s1:
    mean: 1.4394803391679476
    stderr: 0.018849198077574444
    samples: 301
  Z_sliding:
    mean: 0.009993355481727582
    stderr: 0.0003619191296109299
    samples: 301
  Z_sticking:
    mean: 2.864704318936877
    stderr: 0.02353449905956488
    samples: 301
  Z_within_gap_min:
    mean: 4.0285315614617945
    stderr: 0.013164478118502108
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 718.6744186046511
    stderr: 5.871363357304445
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.874697674418604
    stderr: 0.023485453429217772
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.459760724724507
    stderr: 0.020030637494920848
    samples: 301
  Z_s0_s0:
    mean: 1.5193616905397314
    stderr: 0.015516491535239773
    samples: 301
  Z_s0_s1:
    mean: 0.9403990341847754
    stderr: 0.012882235671877877
    samples: 301
  Z_s1:
    mean: 4.008032925075621
    stderr: 0.03816816708248774
    samples: 301
  Z_s1_s0:
    mean: 2.5685525859076725
    stderr: 0.03518580787990531
    samples: 301
  Z_s1_s1:
    mean: 1.4394803391679476
    stderr: 0.018849198077574444
    samples: 301
  Z_sliding:
    mean: 0.009993355481727582
    stderr: 0.0003619191296109299
    samples: 301
  Z_sticking:
    mean: 2.864704318936877
    stderr: 0.02353449905956488
    samples: 301
  Z_within_gap_min:
    mean: 4.0285315614617945
    stderr: 0.013164478118502108
    samples: 301
  Z_without_rattlers:
    mean: 3.506110106536566
    stderr: 0.02069159557586908
    samples: 301
  contacts:
    mean: 718.6744186046511
    stderr: 5.871363357304445
    samples: 301
  rattler_fraction:
    mean: 0.21282392026578073
    stderr: 0.0037643996329445673
    samples: 301
force_distribution:
  contacts:
    mean: 716.6065573770492
    stderr: 6.267772212470329
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.0038768027171187085
    stderr: 0.0003394281176243225
    samples: 61
  fraction_sticking:
    mean: 0.9961231972828812
    stderr: 0.0003394281176243221
    samples: 61
  mean_normal_force:
    mean: 4769.254067668037
    stderr: 905.4314058638079
    samples: 61
  mean_tangential_force:
    mean: 1730.8669085308802
    stderr: 313.6888391876446
    samples: 61
  outside_fraction:
    mean: 0.0026365092621262022
    stderr: 0.0002720914613001972
    samples: 61
  tangential_outside_fraction:
    mean: 0.0002129136549211243
    stderr: 0.00010961248878461969
    samples: 61
  theta_second_moment:
    mean: 1.6583337647127128
    stderr: 0.011838121932444717
    samples: 61
  theta_second_moment_run: 4.449486264498694
  underflow_fraction:
    mean: 0.002426608433555152
    stderr: 0.0002322960325062171
    samples: 61
force_distribution_contact:
  contacts:
    mean: 716.6065573770492
    stderr: 6.267772212470329
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.0038768027171187085
    stderr: 0.0003394281176243225
    samples: 61
  fraction_sticking:
    mean: 0.9961231972828812
    stderr: 0.0003394281176243221
    samples: 61
  mean_normal_force:
    mean: 4769.015258497839
    stderr: 905.3490996598542
    samples: 61
  mean_tangential_force:
    mean: 1730.8669085308802
    stderr: 313.6888391876446
    samples: 61
  outside_fraction:
    mean: 0.00020990082857104915
    stderr: 8.650559495468242e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0002129136549211243
    stderr: 0.00010961248878461969
    samples: 61
  theta_second_moment:
    mean: 1.6579216591834576
    stderr: 0.011813058362767056
    samples: 61
  theta_second_moment_run: 4.44828611633871
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1007.8852459016393
    stderr: 3.9468337954128034
    samples: 61
  fraction_frictionless:
    mean: 0.2891551954180409
    stderr: 0.004942484422279164
    samples: 61
  fraction_sliding:
    mean: 0.002726377819751565
    stderr: 0.00023392238045517722
    samples: 61
  fraction_sticking:
    mean: 0.7081184267622074
    stderr: 0.0049771232602295636
    samples: 61
  mean_normal_force:
    mean: 3540.8205507109988
    stderr: 734.7603636829976
    samples: 61
  mean_tangential_force:
    mean: 1282.8412547260311
    stderr: 254.9141745321892
    samples: 61
  outside_fraction:
    mean: 0.16255572614113492
    stderr: 0.0032844718459550553
    samples: 61
  tangential_outside_fraction:
    mean: 0.0030804994399666456
    stderr: 0.00037840088839931487
    samples: 61
  theta_second_moment:
    mean: 2.34387715623261
    stderr: 0.024843712246787088
    samples: 61
  theta_second_moment_run: 6.261876533956206
  underflow_fraction:
    mean: 0.15908635575299884
    stderr: 0.003071274461250017
    samples: 61
mobilization:
  contacts:
    mean: 716.6065573770492
    stderr: 6.267772212470329
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.0038768027171187085
    stderr: 0.0003394281176243225
    samples: 61
  sliding_fraction:
    mean: 0.0038768027171187085
    stderr: 0.0003394281176243225
    samples: 61
  sticking_fraction:
    mean: 0.9961231972828812
    stderr: 0.0003394281176243221
    samples: 61
physics:
  box: 8.84587 x 8.84587 x 8.84587 (Lees-Edwards offset 3.11051e-05)
  contact_stiffness: 67234051.8736155
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 6.72341e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 6 changes over 10 windows of strain 0.1 until strain 1; the last window measured 7.07812e-05 d_s (0.707812 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 662 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.74127e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.555"
rheology:
  N1:
    mean: 57.72421314077949
    stderr: 50.12370481196792
    samples: 301
  N2:
    mean: -452.9893665964405
    stderr: 119.60827808211212
    samples: 301
  eta_s:
    mean: 994.898388603305
    stderr: 163.96390258511119
    samples: 301
  eta_s_contact:
    mean: 987.7875912650165
    stderr: 163.97021998038508
    samples: 301
  eta_s_kinetic:
    mean: -0.008493392403653755
    stderr: 0.001334476768686334
    samples: 301
  eta_s_lubrication:
    mean: 4.731790730692137
    stderr: 0.16972780535251775
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3874999999999922
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0003987431630785664
    stderr: 6.838814753205281e-05
    samples: 301
  mean_overlap:
    mean: 7.717061213894523e-05
    stderr: 1.2931923564151018e-05
    samples: 301
  particle_pressure:
    mean: 2235.1715307524337
    stderr: 427.8442649660175
    samples: 301
  shear_stress:
    mean: 994.898388603305
    stderr: 163.96390258511119
    samples: 301
  stress_contact:
    xx:
      mean: -2347.0060570994115
      stderr: 437.9941201371483
      samples: 301
    xy:
      mean: 987.7875912650165
      stderr: 163.97021998038508
      samples: 301
    xz:
      mean: -17.703159973415353
      stderr: 18.565711743815417
      samples: 301
    yy:
      mean: -2405.466892491509
      stderr: 481.45985002749364
      samples: 301
    yz:
      mean: 6.38456183666177
      stderr: 20.058464952030036
      samples: 301
    zz:
      mean: -1952.884527223902
      stderr: 364.7231083784481
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.052101023795008694
      stderr: 0.007688431916975841
      samples: 301
    xy:
      mean: -0.008493392403653755
      stderr: 0.001334476768686334
      samples: 301
    xz:
      mean: 0.0003538898431762897
      stderr: 0.00029744719967982606
      samples: 301
    yy:
      mean: -0.05266966166724822
      stderr: 0.00670242911681618
      samples: 301
    yz:
      mean: -1.0082067666030927e-05
      stderr: 0.00027054483898924787
      samples: 301
    zz:
      mean: -0.04727678754753727
      stderr: 0.007810756812433569
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6270194008551483
      stderr: 0.2597209143688037
      samples: 301
    xy:
      mean: 4.731790730692137
      stderr: 0.16972780535251775
      samples: 301
    xz:
      mean: -0.05281054198624631
      stderr: 0.14705495921926173
      samples: 301
    yy:
      mean: 0.11017148833711947
      stderr: 0.22463520115762683
      samples: 301
    yz:
      mean: -0.02298319781548957
      stderr: 0.12343656951461189
      samples: 301
    zz:
      mean: 0.51177994305035
      stderr: 0.23129837917056595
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
      mean: 1.3874999999999922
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
      mean: -2347.6851775240607
      stderr: 438.00044239206693
      samples: 301
    xy:
      mean: 994.898388603305
      stderr: 163.96390258511119
      samples: 301
    xz:
      mean: -17.755616625558428
      stderr: 18.538699466668817
      samples: 301
    yy:
      mean: -2405.409390664839
      stderr: 481.45244554136946
      samples: 301
    yz:
      mean: 6.361568556778629
      stderr: 20.08293979892205
      samples: 301
    zz:
      mean: -1952.4200240684
      stderr: 364.7275301063592
      samples: 301
run:
  dt: 3.920753503791445e-06
  events: 301
  final_strain: 7.000003516360394
  output: results/point-0049.h5
  particle_steps_per_second: 1829031.8401709371
  particles: 500
  seed: 1
  status: complete
  steps: 1709174
  wall_seconds: 467.234621744

