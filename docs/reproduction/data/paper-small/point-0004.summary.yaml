coordination:
  Z:
    mean: 4.702923588039866
    stderr: 0.015251896285332831
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.1328268249732245
    stderr: 0.014852147497307188
    samples: 301
  Z_s0_s0:
    mean: 2.5975527839805386
    stderr: 0.011476121514634743
    samples: 301
  Z_s0_s1:
    mean: 1.5352740409926835
    stderr: 0.007920385972960069
    samples: 301
  Z_s1:
    mean: 6.260053552833842
    stderr: 0.03125093302977967
    samples: 301
  Z_s1_s0:
    mean: 4.1933604403233025
    stderr: 0.02163329303062223
    samples: 301
  Z_s1_s1:
    mean: 2.0666931125105363
    stderr: 0.02092944252220062
    samples: 301
  Z_sliding:
    mean: 4.702923588039866
    stderr: 0.015251896285332828
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 5.61390033222591
    stderr: 0.013250899802493697
    samples: 301
  Z_without_rattlers:
    mean: 0.10126463914882308
    stderr: 0.053062968110042734
    samples: 301
  contacts:
    mean: 1175.7308970099668
    stderr: 3.812974071333209
    samples: 301
  rattler_fraction:
    mean: 0.9859933554817275
    stderr: 0.007376502691668036
    samples: 301
coordination_frictional:
  Z:
    mean: 4.702923588039866
    stderr: 0.015251896285332831
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.1328268249732245
    stderr: 0.014852147497307188
    samples: 301
  Z_s0_s0:
    mean: 2.5975527839805386
    stderr: 0.011476121514634743
    samples: 301
  Z_s0_s1:
    mean: 1.5352740409926835
    stderr: 0.007920385972960069
    samples: 301
  Z_s1:
    mean: 6.260053552833842
    stderr: 0.03125093302977967
    samples: 301
  Z_s1_s0:
    mean: 4.1933604403233025
    stderr: 0.02163329303062223
    samples: 301
  Z_s1_s1:
    mean: 2.0666931125105363
    stderr: 0.02092944252220062
    samples: 301
  Z_sliding:
    mean: 4.702923588039866
    stderr: 0.015251896285332828
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 5.61390033222591
    stderr: 0.013250899802493697
    samples: 301
  Z_without_rattlers:
    mean: 4.91777785877558
    stderr: 0.014505130478446733
    samples: 301
  contacts:
    mean: 1175.7308970099668
    stderr: 3.812974071333209
    samples: 301
  rattler_fraction:
    mean: 0.055481727574750825
    stderr: 0.001325334238816183
    samples: 301
force_distribution:
  contacts:
    mean: 1174.4590163934427
    stderr: 4.887620906530271
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 778.6721571468106
    stderr: 26.611632788272804
    samples: 61
  mean_tangential_force:
    mean: 0.0778641924367193
    stderr: 0.002660647110261236
    samples: 61
  outside_fraction:
    mean: 0.0005892569425442756
    stderr: 0.00012339966866957054
    samples: 61
  tangential_outside_fraction:
    mean: 0.0001381881506915799
    stderr: 5.595878240129258e-05
    samples: 61
  theta_second_moment:
    mean: 1.6358237895877816
    stderr: 0.007627994937709416
    samples: 61
  theta_second_moment_run: 1.739930756324315
  underflow_fraction:
    mean: 0.00045106879185269577
    stderr: 0.00010876249829005939
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1174.4590163934427
    stderr: 4.887620906530271
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 778.6419243671928
    stderr: 26.606471102612353
    samples: 61
  mean_tangential_force:
    mean: 0.0778641924367193
    stderr: 0.002660647110261236
    samples: 61
  outside_fraction:
    mean: 0.0001381881506915799
    stderr: 5.595878240129258e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0001381881506915799
    stderr: 5.595878240129258e-05
    samples: 61
  theta_second_moment:
    mean: 1.635806517011746
    stderr: 0.007627132406378066
    samples: 61
  theta_second_moment_run: 1.7399115160196656
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1402.6065573770493
    stderr: 2.8118872071725116
    samples: 61
  fraction_frictionless:
    mean: 0.162788133774512
    stderr: 0.0023941659246050763
    samples: 61
  fraction_sliding:
    mean: 0.837211866225488
    stderr: 0.0023941659246050754
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 654.2124348252712
    stderr: 23.659601317290434
    samples: 61
  mean_tangential_force:
    mean: 0.06543630834947606
    stderr: 0.0023647858763081314
    samples: 61
  outside_fraction:
    mean: 0.10472877872306664
    stderr: 0.0018308673414959775
    samples: 61
  tangential_outside_fraction:
    mean: 0.000797622502006044
    stderr: 0.00011398072272888557
    samples: 61
  theta_second_moment:
    mean: 1.9629651665353884
    stderr: 0.013210804797374527
    samples: 61
  theta_second_moment_run: 2.0847963910564666
  underflow_fraction:
    mean: 0.10393115622106062
    stderr: 0.0017994524391285551
    samples: 61
mobilization:
  contacts:
    mean: 1174.4590163934427
    stderr: 4.887620906530271
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sliding_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sticking_fraction:
    mean: 0
    stderr: 0
    samples: 61
physics:
  box: 8.52526 x 8.52526 x 8.52526 (Lees-Edwards offset 6.62995e-05)
  contact_stiffness: 8998135.961817058
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 8.99814e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 7.90968e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 562 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.70801e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.62"
rheology:
  N1:
    mean: 2.2532511175170775
    stderr: 5.030882006820496
    samples: 301
  N2:
    mean: -34.97687751419369
    stderr: 3.430597496239241
    samples: 301
  eta_s:
    mean: 183.19686999950056
    stderr: 3.6308061754903944
    samples: 301
  eta_s_contact:
    mean: 172.0072686564133
    stderr: 3.674833594146427
    samples: 301
  eta_s_kinetic:
    mean: -0.001583100976873922
    stderr: 0.000163781099123581
    samples: 301
  eta_s_lubrication:
    mean: 8.641184444064276
    stderr: 0.0885115832264831
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5500000000000076
    stderr: 4.6151104473205536e-15
    samples: 301
  max_overlap:
    mean: 0.00046218535237662326
    stderr: 1.1771771164268806e-05
    samples: 301
  mean_overlap:
    mean: 8.804227053299741e-05
    stderr: 2.1140585224834846e-06
    samples: 301
  particle_pressure:
    mean: 586.0737046260122
    stderr: 15.44726174657364
    samples: 301
  shear_stress:
    mean: 183.19686999950056
    stderr: 3.6308061754903944
    samples: 301
  stress_contact:
    xx:
      mean: -595.4908807317928
      stderr: 15.647251226044204
      samples: 301
    xy:
      mean: 172.0072686564133
      stderr: 3.674833594146427
      samples: 301
    xz:
      mean: -1.2835467356016101
      stderr: 2.270005990408146
      samples: 301
    yy:
      mean: -598.8326059193454
      stderr: 15.811399433443551
      samples: 301
    yz:
      mean: -1.7456598915349797
      stderr: 2.084651378885858
      samples: 301
    zz:
      mean: -563.8148393096837
      stderr: 15.226493157417925
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.024477987747627925
      stderr: 0.00044531300044951583
      samples: 301
    xy:
      mean: -0.001583100976873922
      stderr: 0.000163781099123581
      samples: 301
    xz:
      mean: 0.0002607002410361432
      stderr: 0.00010937436266309103
      samples: 301
    yy:
      mean: -0.02438695930341068
      stderr: 0.0005504959716160375
      samples: 301
    yz:
      mean: 0.00018253023085124256
      stderr: 0.00012483086540813356
      samples: 301
    zz:
      mean: -0.021571302268541682
      stderr: 0.000474058344819566
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7151376661919655
      stderr: 0.14001904858444628
      samples: 301
    xy:
      mean: 8.641184444064276
      stderr: 0.0885115832264831
      samples: 301
    xz:
      mean: -0.029702415247399035
      stderr: 0.09293755719495046
      samples: 301
    yy:
      mean: 0.37324537539963765
      stderr: 0.14812908485062462
      samples: 301
    yz:
      mean: -0.0862100329460624
      stderr: 0.0831869777108712
      samples: 301
    zz:
      mean: 0.3295406228968231
      stderr: 0.1596240720617418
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
      mean: 1.5500000000000076
      stderr: 4.6151104473205536e-15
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
      mean: -596.2304963857324
      stderr: 15.658387391255937
      samples: 301
    xy:
      mean: 183.19686999950056
      stderr: 3.6308061754903944
      samples: 301
    xz:
      mean: -1.3129884506079745
      stderr: 2.293205563829429
      samples: 301
    yy:
      mean: -598.4837475032491
      stderr: 15.82311262126538
      samples: 301
    yz:
      mean: -1.8316873942501917
      stderr: 2.1039151557187252
      samples: 301
    zz:
      mean: -563.5068699890553
      stderr: 15.267007649742217
      samples: 301
run:
  dt: 1.071736214895576e-05
  events: 301
  final_strain: 7.00000777683076
  output: results/point-0004.h5
  particle_steps_per_second: 1589470.9719606992
  particles: 500
  seed: 1
  status: complete
  steps: 643833
  wall_seconds: 202.530593939

