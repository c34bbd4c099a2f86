coordination:
  Z:
    mean: 4.590538205980065
    stderr: 0.023973032894136076
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.022139317030661
    stderr: 0.022049998553659703
    samples: 301
  Z_s0_s0:
    mean: 2.528329974765354
    stderr: 0.01715704141414796
    samples: 301
  Z_s0_s1:
    mean: 1.493809342265308
    stderr: 0.009622778735072448
    samples: 301
  Z_s1:
    mean: 6.143030693707544
    stderr: 0.031533511799154174
    samples: 301
  Z_s1_s0:
    mean: 4.080106113948529
    stderr: 0.026283112067436706
    samples: 301
  Z_s1_s1:
    mean: 2.0629245797590117
    stderr: 0.017492657336922686
    samples: 301
  Z_sliding:
    mean: 4.590511627906975
    stderr: 0.023975843754179226
    samples: 301
  Z_sticking:
    mean: 2.6578073089700997e-05
    stderr: 1.8762187007350988e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.59658471760797
    stderr: 0.015391377414212383
    samples: 301
  Z_without_rattlers:
    mean: 0.016717222783956858
    stderr: 0.016717222783956924
    samples: 301
  contacts:
    mean: 1147.6345514950167
    stderr: 5.993258223534037
    samples: 301
  rattler_fraction:
    mean: 0.9977076411960133
    stderr: 0.0022923588039867014
    samples: 301
coordination_frictional:
  Z:
    mean: 4.590538205980065
    stderr: 0.023973032894136076
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.022139317030661
    stderr: 0.022049998553659703
    samples: 301
  Z_s0_s0:
    mean: 2.528329974765354
    stderr: 0.01715704141414796
    samples: 301
  Z_s0_s1:
    mean: 1.493809342265308
    stderr: 0.009622778735072448
    samples: 301
  Z_s1:
    mean: 6.143030693707544
    stderr: 0.031533511799154174
    samples: 301
  Z_s1_s0:
    mean: 4.080106113948529
    stderr: 0.026283112067436706
    samples: 301
  Z_s1_s1:
    mean: 2.0629245797590117
    stderr: 0.017492657336922686
    samples: 301
  Z_sliding:
    mean: 4.590511627906975
    stderr: 0.023975843754179226
    samples: 301
  Z_sticking:
    mean: 2.6578073089700997e-05
    stderr: 1.8762187007350988e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.59658471760797
    stderr: 0.015391377414212383
    samples: 301
  Z_without_rattlers:
    mean: 4.836058524550526
    stderr: 0.021202542025569433
    samples: 301
  contacts:
    mean: 1147.6345514950167
    stderr: 5.993258223534037
    samples: 301
  rattler_fraction:
    mean: 0.06440531561461792
    stderr: 0.001602354251122169
    samples: 301
force_distribution:
  contacts:
    mean: 1149.8852459016393
    stderr: 8.884120031259602
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999857324259156
    stderr: 1.426757408437789e-05
    samples: 61
  fraction_sticking:
    mean: 1.4267574084378433e-05
    stderr: 1.4267574084378447e-05
    samples: 61
  mean_normal_force:
    mean: 904.6124483152144
    stderr: 41.68334579420553
    samples: 61
  mean_tangential_force:
    mean: 0.09068499077835003
    stderr: 0.004169480685954539
    samples: 61
  outside_fraction:
    mean: 0.0012905008558522545
    stderr: 0.00013715042776793083
    samples: 61
  tangential_outside_fraction:
    mean: 0.000132165013780498
    stderr: 5.1111093886077934e-05
    samples: 61
  theta_second_moment:
    mean: 1.6278085018408346
    stderr: 0.006710676807362436
    samples: 61
  theta_second_moment_run: 1.8262256697670085
  underflow_fraction:
    mean: 0.0011583358420717566
    stderr: 0.00012449041080025928
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1149.8852459016393
    stderr: 8.884120031259602
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999857324259156
    stderr: 1.426757408437789e-05
    samples: 61
  fraction_sticking:
    mean: 1.4267574084378433e-05
    stderr: 1.4267574084378447e-05
    samples: 61
  mean_normal_force:
    mean: 906.851173575138
    stderr: 41.694632855049726
    samples: 61
  mean_tangential_force:
    mean: 0.09068499077835003
    stderr: 0.004169480685954539
    samples: 61
  outside_fraction:
    mean: 0.000132165013780498
    stderr: 5.1111093886077934e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.000132165013780498
    stderr: 5.1111093886077934e-05
    samples: 61
  theta_second_moment:
    mean: 1.6278655356012655
    stderr: 0.006686653794764311
    samples: 61
  theta_second_moment_run: 1.8252998429520109
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1398.5737704918033
    stderr: 5.7592953206069915
    samples: 61
  fraction_frictionless:
    mean: 0.1779847820272164
    stderr: 0.0022256812009470686
    samples: 61
  fraction_sliding:
    mean: 0.8220034326078499
    stderr: 0.002225358554735479
    samples: 61
  fraction_sticking:
    mean: 1.1785364933825177e-05
    stderr: 1.1785364933825177e-05
    samples: 61
  mean_normal_force:
    mean: 748.9431797806499
    stderr: 36.090289682487374
    samples: 61
  mean_tangential_force:
    mean: 0.07493166992392916
    stderr: 0.0036051065827062433
    samples: 61
  outside_fraction:
    mean: 0.10387408017536959
    stderr: 0.0018434741138870806
    samples: 61
  tangential_outside_fraction:
    mean: 0.000800960957381786
    stderr: 0.00012382796582859548
    samples: 61
  theta_second_moment:
    mean: 1.9816593796111035
    stderr: 0.011386909607747773
    samples: 61
  theta_second_moment_run: 2.2197988637366355
  underflow_fraction:
    mean: 0.10308485396574937
    stderr: 0.0018261495216721456
    samples: 61
mobilization:
  contacts:
    mean: 1149.8852459016393
    stderr: 8.884120031259602
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999857324259156
    stderr: 1.426757408437789e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999857324259156
    stderr: 1.426757408437789e-05
    samples: 61
  sticking_fraction:
    mean: 1.4267574084378433e-05
    stderr: 1.4267574084378447e-05
    samples: 61
physics:
  box: 8.52526 x 8.52526 x 8.52526 (Lees-Edwards offset 6.23087e-05)
  contact_damping: "damping ratio 0.385245, restitution 0.269412 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 10061340.07328444
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.00613e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000115278 d_s"
  contact_time: 0.000101353 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact on 3 substeps of 7.11261e-06 (at most 1.01353e-05) per step of 2.13378e-05; drag, lubrication once per step"
  neighbour_list: Verlet list, skin 0.15, built 563 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.70801e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of contact, the inner term)"
  substeps: 3
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.62"
rheology:
  N1:
    mean: -1.6669494360698403
    stderr: 7.812794251862972
    samples: 301
  N2:
    mean: -29.451882647630107
    stderr: 4.072991267245143
    samples: 301
  eta_s:
    mean: 194.48395708035426
    stderr: 7.468734023774861
    samples: 301
  eta_s_contact:
    mean: 185.20552474570877
    stderr: 7.465576229399378
    samples: 301
  eta_s_kinetic:
    mean: -0.001529169598056391
    stderr: 0.00016389425972941713
    samples: 301
  eta_s_lubrication:
    mean: 6.729961504243458
    stderr: 0.09809087717435779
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
    mean: 0.0004508034013403021
    stderr: 1.7349819294210626e-05
    samples: 301
  mean_overlap:
    mean: 8.611443218237849e-05
    stderr: 3.941477731705948e-06
    samples: 301
  particle_pressure:
    mean: 628.0259703662767
    stderr: 32.20542106588427
    samples: 301
  shear_stress:
    mean: 194.48395708035426
    stderr: 7.468734023774861
    samples: 301
  stress_contact:
    xx:
      mean: -638.5118335869375
      stderr: 31.73100754524875
      samples: 301
    xy:
      mean: 185.20552474570877
      stderr: 7.465576229399378
      samples: 301
    xz:
      mean: -6.946781901571002
      stderr: 2.3221266196333694
      samples: 301
    yy:
      mean: -637.7932436103499
      stderr: 32.64967018329141
      samples: 301
    yz:
      mean: 4.384242236157146
      stderr: 4.661600843067447
      samples: 301
    zz:
      mean: -608.2675662443569
      stderr: 32.61549474233128
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.024446007409644196
      stderr: 0.0008195230569792112
      samples: 301
    xy:
      mean: -0.001529169598056391
      stderr: 0.00016389425972941713
      samples: 301
    xz:
      mean: 0.0001655568679945867
      stderr: 0.0002281901123155115
      samples: 301
    yy:
      mean: -0.024429627625221956
      stderr: 0.0011090185512788258
      samples: 301
    yz:
      mean: -0.0001786723737354196
      stderr: 0.00023182239657789906
      samples: 301
    zz:
      mean: -0.021256030100786492
      stderr: 0.0008457409088658764
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.4182846118533747
      stderr: 0.14963000563728626
      samples: 301
    xy:
      mean: 6.729961504243458
      stderr: 0.09809087717435779
      samples: 301
    xz:
      mean: -0.032027888177504356
      stderr: 0.08710510582131657
      samples: 301
    yy:
      mean: 0.5300584678448063
      stderr: 0.14192367078821272
      samples: 301
    yz:
      mean: 0.021205002587101007
      stderr: 0.09873384491044687
      samples: 301
    zz:
      mean: 0.4530901519574218
      stderr: 0.13887188296669606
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
      mean: -638.9545642061998
      stderr: 31.75334731870151
      samples: 301
    xy:
      mean: 194.48395708035426
      stderr: 7.468734023774861
      samples: 301
    xz:
      mean: -6.978644232880512
      stderr: 2.3290117471957057
      samples: 301
    yy:
      mean: -637.2876147701305
      stderr: 32.671090071729814
      samples: 301
    yz:
      mean: 4.405268566370509
      stderr: 4.615377040911952
      samples: 301
    zz:
      mean: -607.8357321225004
      stderr: 32.589127032744194
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-accuracy/point-0000.h5
  particle_steps_per_second: 504228.44940645236
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 325.304929131

