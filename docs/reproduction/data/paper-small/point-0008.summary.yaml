coordination:
  Z:
    mean: 5.715348837209304
    stderr: 0.018665418020707595
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 5.042027485794165
    stderr: 0.017455996826733725
    samples: 301
  Z_s0_s0:
    mean: 3.1841584517909323
    stderr: 0.016721624442243652
    samples: 301
  Z_s0_s1:
    mean: 1.8578690340032316
    stderr: 0.007421851484088767
    samples: 301
  Z_s1:
    mean: 7.554420588089454
    stderr: 0.026713999019118893
    samples: 301
  Z_s1_s0:
    mean: 5.074478107799877
    stderr: 0.020271624202809604
    samples: 301
  Z_s1_s1:
    mean: 2.4799424802895818
    stderr: 0.034268389062420246
    samples: 301
  Z_sliding:
    mean: 5.714990033222594
    stderr: 0.01862708189790625
    samples: 301
  Z_sticking:
    mean: 0.00035880398671096357
    stderr: 7.115945078207073e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.319906976744191
    stderr: 0.008249202141868356
    samples: 301
  Z_without_rattlers:
    mean: 5.878501242035991
    stderr: 0.017108277328943683
    samples: 301
  contacts:
    mean: 1428.8372093023256
    stderr: 4.666354505176906
    samples: 301
  rattler_fraction:
    mean: 0.07058471760797337
    stderr: 0.0027539506748747392
    samples: 301
coordination_frictional:
  Z:
    mean: 5.715348837209304
    stderr: 0.018665418020707595
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 5.042027485794165
    stderr: 0.017455996826733725
    samples: 301
  Z_s0_s0:
    mean: 3.1841584517909323
    stderr: 0.016721624442243652
    samples: 301
  Z_s0_s1:
    mean: 1.8578690340032316
    stderr: 0.007421851484088767
    samples: 301
  Z_s1:
    mean: 7.554420588089454
    stderr: 0.026713999019118893
    samples: 301
  Z_s1_s0:
    mean: 5.074478107799877
    stderr: 0.020271624202809604
    samples: 301
  Z_s1_s1:
    mean: 2.4799424802895818
    stderr: 0.034268389062420246
    samples: 301
  Z_sliding:
    mean: 5.714990033222594
    stderr: 0.01862708189790625
    samples: 301
  Z_sticking:
    mean: 0.00035880398671096357
    stderr: 7.115945078207073e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.319906976744191
    stderr: 0.008249202141868356
    samples: 301
  Z_without_rattlers:
    mean: 5.869551515512772
    stderr: 0.016692091089108664
    samples: 301
  contacts:
    mean: 1428.8372093023256
    stderr: 4.666354505176906
    samples: 301
  rattler_fraction:
    mean: 0.0289966777408638
    stderr: 0.0007176352530905767
    samples: 301
force_distribution:
  contacts:
    mean: 1431.5737704918033
    stderr: 6.616203335773291
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999340611491728
    stderr: 3.0093255785337496e-05
    samples: 61
  fraction_sticking:
    mean: 6.593885082724055e-05
    stderr: 3.0093255785337214e-05
    samples: 61
  mean_normal_force:
    mean: 91939.92624693719
    stderr: 9699.49710791455
    samples: 61
  mean_tangential_force:
    mean: 9.193606092873516
    stderr: 0.9698520669786987
    samples: 61
  outside_fraction:
    mean: 0.00028882309428586195
    stderr: 6.219508620697261e-05
    samples: 61
  tangential_outside_fraction:
    mean: 9.190063393372891e-05
    stderr: 3.4797273265233195e-05
    samples: 61
  theta_second_moment:
    mean: 1.5906663805412262
    stderr: 0.005683797185662521
    samples: 61
  theta_second_moment_run: 2.317166682751813
  underflow_fraction:
    mean: 0.00019692246035213305
    stderr: 5.7492084976203345e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1431.5737704918033
    stderr: 6.616203335773291
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999340611491728
    stderr: 3.0093255785337496e-05
    samples: 61
  fraction_sticking:
    mean: 6.593885082724055e-05
    stderr: 3.0093255785337214e-05
    samples: 61
  mean_normal_force:
    mean: 91940.19714083151
    stderr: 9699.6348256358
    samples: 61
  mean_tangential_force:
    mean: 9.193606092873516
    stderr: 0.9698520669786987
    samples: 61
  outside_fraction:
    mean: 9.190063393372891e-05
    stderr: 3.4797273265233195e-05
    samples: 61
  tangential_outside_fraction:
    mean: 9.190063393372891e-05
    stderr: 3.4797273265233195e-05
    samples: 61
  theta_second_moment:
    mean: 1.5906663992590457
    stderr: 0.005683899051298217
    samples: 61
  theta_second_moment_run: 2.317171491846748
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1579.311475409836
    stderr: 2.8283827837422755
    samples: 61
  fraction_frictionless:
    mean: 0.09373529609023148
    stderr: 0.0027051764358193365
    samples: 61
  fraction_sliding:
    mean: 0.9062033695692454
    stderr: 0.0026955629412413412
    samples: 61
  fraction_sticking:
    mean: 6.133434052308803e-05
    stderr: 2.8033390573118858e-05
    samples: 61
  mean_normal_force:
    mean: 84218.88201981927
    stderr: 9074.631699993166
    samples: 61
  mean_tangential_force:
    mean: 8.42152899754282
    stderr: 0.9073391797402647
    samples: 61
  outside_fraction:
    mean: 0.05423575658300621
    stderr: 0.0017700524937390202
    samples: 61
  tangential_outside_fraction:
    mean: 0.00021880291159828203
    stderr: 5.5306110928845044e-05
    samples: 61
  theta_second_moment:
    mean: 1.7560949821141976
    stderr: 0.007804434786384527
    samples: 61
  theta_second_moment_run: 2.5563393301519217
  underflow_fraction:
    mean: 0.05401695367140793
    stderr: 0.0017483016186744477
    samples: 61
mobilization:
  contacts:
    mean: 1431.5737704918033
    stderr: 6.616203335773291
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999340611491728
    stderr: 3.0093255785337496e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999340611491728
    stderr: 3.0093255785337496e-05
    samples: 61
  sticking_fraction:
    mean: 6.593885082724055e-05
    stderr: 3.0093255785337214e-05
    samples: 61
physics:
  box: 8.42238 x 8.42238 x 8.42238 (Lees-Edwards offset 1.33254e-05)
  contact_stiffness: 3.0e+08
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3e+08 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000414879 d_s (4.14879 x the target, k_n at its bound: widen forces.contact.auto_stiffness.smallest/largest)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 3443 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00974312 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.643"
rheology:
  N1:
    mean: 445.44215759631925
    stderr: 525.3188215110289
    samples: 301
  N2:
    mean: -1649.0834560490623
    stderr: 619.0800289081386
    samples: 301
  eta_s:
    mean: 11860.417011194282
    stderr: 715.0351824479569
    samples: 301
  eta_s_contact:
    mean: 11849.21099641342
    stderr: 715.1909783068244
    samples: 301
  eta_s_kinetic:
    mean: -0.08080952258755653
    stderr: 0.016536567776561917
    samples: 301
  eta_s_lubrication:
    mean: 8.67932430345453
    stderr: 0.7657747204906824
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.6075000000000046
    stderr: 2.4357527360858474e-15
    samples: 301
  max_overlap:
    mean: 0.0014267182345232671
    stderr: 9.08519793798499e-05
    samples: 301
  mean_overlap:
    mean: 0.00028761498200444136
    stderr: 1.8394098371614298e-05
    samples: 301
  particle_pressure:
    mean: 81452.25022264656
    stderr: 5387.53139397117
    samples: 301
  shear_stress:
    mean: 11860.417011194282
    stderr: 715.0351824479569
    samples: 301
  stress_contact:
    xx:
      mean: -81701.68968262053
      stderr: 5409.145011691407
      samples: 301
    xy:
      mean: 11849.21099641342
      stderr: 715.1909783068244
      samples: 301
    xz:
      mean: 220.0518123999758
      stderr: 259.40378366525573
      samples: 301
    yy:
      mean: -82151.09400736788
      stderr: 5420.427360289513
      samples: 301
    yz:
      mean: -271.8053713034566
      stderr: 197.63935396917395
      samples: 301
    zz:
      mean: -80500.72808690305
      stderr: 5355.212701709818
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.9351579026958616
      stderr: 0.07158646233122488
      samples: 301
    xy:
      mean: -0.08080952258755653
      stderr: 0.016536567776561917
      samples: 301
    xz:
      mean: 0.002139792966859255
      stderr: 0.009797932756665758
      samples: 301
    yy:
      mean: -0.9349659869327719
      stderr: 0.07530708665301988
      samples: 301
    yz:
      mean: 0.005905000081321273
      stderr: 0.008493722645804674
      samples: 301
    zz:
      mean: -0.8898380463110881
      stderr: 0.06313667908338365
      samples: 301
  stress_lubrication:
    xx:
      mean: -2.3584290755476753
      stderr: 1.0492624426555932
      samples: 301
    xy:
      mean: 8.67932430345453
      stderr: 0.7657747204906824
      samples: 301
    xz:
      mean: -1.3151902489957872
      stderr: 0.7317243447902811
      samples: 301
    yy:
      mean: 1.6035461597413783
      stderr: 1.2707416748040488
      samples: 301
    yz:
      mean: -0.13716768864863982
      stderr: 0.7441806864467211
      samples: 301
    zz:
      mean: 0.27595380339560005
      stderr: 1.162769185276164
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
      mean: 1.6075000000000046
      stderr: 2.4357527360858474e-15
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
      mean: -81704.98326959874
      stderr: 5409.485043120973
      samples: 301
    xy:
      mean: 11860.417011194282
      stderr: 715.0351824479569
      samples: 301
    xz:
      mean: 218.7387619439465
      stderr: 259.6674467543556
      samples: 301
    yy:
      mean: -82150.42542719506
      stderr: 5420.461991321023
      samples: 301
    yz:
      mean: -271.93663399202387
      stderr: 197.6170985102785
      samples: 301
    zz:
      mean: -80501.34197114602
      stderr: 5355.286071927886
      samples: 301
run:
  dt: 1.8561093322772359e-06
  events: 301
  final_strain: 7.000001582216457
  output: results/point-0008.h5
  particle_steps_per_second: 1499862.4564342664
  particles: 500
  seed: 1
  status: complete
  steps: 3655322
  wall_seconds: 1218.552402695

