coordination:
  Z:
    mean: 2.8164916943521607
    stderr: 0.014607107253965608
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.466995261695987
    stderr: 0.014861312053680369
    samples: 301
  Z_s0_s0:
    mean: 1.598623894849591
    stderr: 0.011945856443854715
    samples: 301
  Z_s0_s1:
    mean: 0.868371366846395
    stderr: 0.012480623781101428
    samples: 301
  Z_s1:
    mean: 3.7710864283235015
    stderr: 0.024915673071102127
    samples: 301
  Z_s1_s0:
    mean: 2.371820300490903
    stderr: 0.03408886793942607
    samples: 301
  Z_s1_s1:
    mean: 1.3992661278325977
    stderr: 0.047634241511596474
    samples: 301
  Z_sliding:
    mean: 2.1697009966777427
    stderr: 0.011021426934080841
    samples: 301
  Z_sticking:
    mean: 0.6467906976744185
    stderr: 0.012413001994654007
    samples: 301
  Z_within_gap_min:
    mean: 3.7823521594684393
    stderr: 0.015400881044643818
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 704.1229235880398
    stderr: 3.6517768134914026
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.8164916943521607
    stderr: 0.014607107253965608
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.466995261695987
    stderr: 0.014861312053680369
    samples: 301
  Z_s0_s0:
    mean: 1.598623894849591
    stderr: 0.011945856443854715
    samples: 301
  Z_s0_s1:
    mean: 0.868371366846395
    stderr: 0.012480623781101428
    samples: 301
  Z_s1:
    mean: 3.7710864283235015
    stderr: 0.024915673071102127
    samples: 301
  Z_s1_s0:
    mean: 2.371820300490903
    stderr: 0.03408886793942607
    samples: 301
  Z_s1_s1:
    mean: 1.3992661278325977
    stderr: 0.047634241511596474
    samples: 301
  Z_sliding:
    mean: 2.1697009966777427
    stderr: 0.011021426934080841
    samples: 301
  Z_sticking:
    mean: 0.6467906976744185
    stderr: 0.012413001994654007
    samples: 301
  Z_within_gap_min:
    mean: 3.7823521594684393
    stderr: 0.015400881044643818
    samples: 301
  Z_without_rattlers:
    mean: 3.2806613710477266
    stderr: 0.015132321734018923
    samples: 301
  contacts:
    mean: 704.1229235880398
    stderr: 3.6517768134914026
    samples: 301
  rattler_fraction:
    mean: 0.22714285714285715
    stderr: 0.0029614546716851724
    samples: 301
force_distribution:
  contacts:
    mean: 704.0983606557377
    stderr: 4.195954436511128
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.7694741256047952
    stderr: 0.003768578652430087
    samples: 61
  fraction_sticking:
    mean: 0.2305258743952048
    stderr: 0.0037685786524300885
    samples: 61
  mean_normal_force:
    mean: 88.57065516378866
    stderr: 2.8655906146991725
    samples: 61
  mean_tangential_force:
    mean: 14.79062939013483
    stderr: 0.46127823244833094
    samples: 61
  outside_fraction:
    mean: 0.00424913199155898
    stderr: 0.0004376519314728089
    samples: 61
  tangential_outside_fraction:
    mean: 0.0015474515788910736
    stderr: 0.00022249590696832644
    samples: 61
  theta_second_moment:
    mean: 1.9700390825731207
    stderr: 0.020658936777461077
    samples: 61
  theta_second_moment_run: 2.0747323577911603
  underflow_fraction:
    mean: 0.0012948746257740395
    stderr: 0.0001814214612369671
    samples: 61
force_distribution_contact:
  contacts:
    mean: 704.0983606557377
    stderr: 4.195954436511128
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.7694741256047952
    stderr: 0.003768578652430087
    samples: 61
  fraction_sticking:
    mean: 0.2305258743952048
    stderr: 0.0037685786524300885
    samples: 61
  mean_normal_force:
    mean: 88.57727524161996
    stderr: 2.866124190627061
    samples: 61
  mean_tangential_force:
    mean: 14.79062939013483
    stderr: 0.46127823244833094
    samples: 61
  outside_fraction:
    mean: 0.0029302552535990685
    stderr: 0.00044726344200031866
    samples: 61
  tangential_outside_fraction:
    mean: 0.0015474515788910736
    stderr: 0.00022249590696832644
    samples: 61
  theta_second_moment:
    mean: 1.9706234311274706
    stderr: 0.02083841978247614
    samples: 61
  theta_second_moment_run: 2.0756153226521086
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 946.5409836065573
    stderr: 3.2803584130594707
    samples: 61
  fraction_frictionless:
    mean: 0.2562950413135583
    stderr: 0.00295273385017547
    samples: 61
  fraction_sliding:
    mean: 0.5721195040636367
    stderr: 0.0028156821078500786
    samples: 61
  fraction_sticking:
    mean: 0.17158545462280525
    stderr: 0.0031705163516703213
    samples: 61
  mean_normal_force:
    mean: 66.11947605467658
    stderr: 2.2930609127121895
    samples: 61
  mean_tangential_force:
    mean: 11.026633870769045
    stderr: 0.36677875329651827
    samples: 61
  outside_fraction:
    mean: 0.17739785593784932
    stderr: 0.002668252465697097
    samples: 61
  tangential_outside_fraction:
    mean: 0.006448067846096133
    stderr: 0.0004942308459239769
    samples: 61
  theta_second_moment:
    mean: 2.697956902576126
    stderr: 0.029056646692043653
    samples: 61
  theta_second_moment_run: 2.8280547672671723
  underflow_fraction:
    mean: 0.16897761332003347
    stderr: 0.0024171409177730563
    samples: 61
mobilization:
  contacts:
    mean: 704.0983606557377
    stderr: 4.195954436511128
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.7694741256047952
    stderr: 0.003768578652430087
    samples: 61
  sliding_fraction:
    mean: 0.7694741256047952
    stderr: 0.003768578652430087
    samples: 61
  sticking_fraction:
    mean: 0.2305258743952048
    stderr: 0.0037685786524300885
    samples: 61
physics:
  box: 8.98283 x 8.98283 x 8.98283 (Lees-Edwards offset 6.56528e-05)
  contact_stiffness: 699432.7453327754
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 699433 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00011501 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 262 times so far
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
    mean: -3.096466411730929
    stderr: 0.6444064376584991
    samples: 301
  N2:
    mean: -9.066748248077163
    stderr: 0.6242985970467426
    samples: 301
  eta_s:
    mean: 29.835623661195346
    stderr: 0.6552047914473255
    samples: 301
  eta_s_contact:
    mean: 22.648951649624234
    stderr: 0.6597519279430748
    samples: 301
  eta_s_kinetic:
    mean: 0.0009564696975172355
    stderr: 4.260102075530108e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.860715541873609
    stderr: 0.03471950434471489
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
    mean: 0.0008456676909702035
    stderr: 2.7641396798458896e-05
    samples: 301
  mean_overlap:
    mean: 0.00012613243080517912
    stderr: 3.489127701600109e-06
    samples: 301
  particle_pressure:
    mean: 33.67326697794894
    stderr: 1.0775875274819633
    samples: 301
  shear_stress:
    mean: 29.835623661195346
    stderr: 0.6552047914473255
    samples: 301
  stress_contact:
    xx:
      mean: -37.994757618414134
      stderr: 1.214776955114323
      samples: 301
    xy:
      mean: 22.648951649624234
      stderr: 0.6597519279430748
      samples: 301
    xz:
      mean: -0.22908099414518898
      stderr: 0.7105415858255608
      samples: 301
    yy:
      mean: -35.91503898311696
      stderr: 1.2472779739088027
      samples: 301
    yz:
      mean: 0.2865461314042066
      stderr: 0.5719450960678482
      samples: 301
    zz:
      mean: -26.995301720036004
      stderr: 0.9194746511684104
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.004351457291690653
      stderr: 0.00012716489751078366
      samples: 301
    xy:
      mean: 0.0009564696975172355
      stderr: 4.260102075530108e-05
      samples: 301
    xz:
      mean: -9.641464056907814e-05
      stderr: 5.272061442518112e-05
      samples: 301
    yy:
      mean: -0.004225532212713689
      stderr: 0.00010182482765173585
      samples: 301
    yz:
      mean: 6.56617042958683e-05
      stderr: 5.07295394420418e-05
      samples: 301
    zz:
      mean: -0.002839603444173324
      stderr: 0.00010901924481696093
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7607182594228225
      stderr: 0.058087644856995135
      samples: 301
    xy:
      mean: 4.860715541873609
      stderr: 0.03471950434471489
      samples: 301
    xz:
      mean: 0.014312250889897815
      stderr: 0.05544133790758174
      samples: 301
    yy:
      mean: 0.2559035919319718
      stderr: 0.07162224258957037
      samples: 301
    yz:
      mean: -0.0016766426384015136
      stderr: 0.0401049837338243
      samples: 301
    zz:
      mean: 0.4015286481596066
      stderr: 0.06359370364742646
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
      mean: -38.75982733512862
      stderr: 1.2206180433193283
      samples: 301
    xy:
      mean: 29.835623661195346
      stderr: 0.6552047914473255
      samples: 301
    xz:
      mean: -0.21486515789586022
      stderr: 0.7375445461459323
      samples: 301
    yy:
      mean: -35.66336092339772
      stderr: 1.2842293839228474
      samples: 301
    yz:
      mean: 0.2849351504701011
      stderr: 0.6077809230114842
      samples: 301
    zz:
      mean: -26.59661267532055
      stderr: 0.9128708263532593
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0019.h5
  particle_steps_per_second: 2645741.562992273
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 61.996985002

