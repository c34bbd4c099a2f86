coordination:
  Z:
    mean: 5.211574750830559
    stderr: 0.022200323703353442
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.61200370350199
    stderr: 0.022160983914241147
    samples: 301
  Z_s0_s0:
    mean: 2.960532287638653
    stderr: 0.02571542009482381
    samples: 301
  Z_s0_s1:
    mean: 1.651471415863335
    stderr: 0.027968749059353513
    samples: 301
  Z_s1:
    mean: 6.84920910398175
    stderr: 0.02903160556693109
    samples: 301
  Z_s1_s0:
    mean: 4.510735359746116
    stderr: 0.07639225489345863
    samples: 301
  Z_s1_s1:
    mean: 2.3384737442356314
    stderr: 0.018759354349415617
    samples: 301
  Z_sliding:
    mean: 5.21154817275747
    stderr: 0.022199984923747525
    samples: 301
  Z_sticking:
    mean: 2.6578073089700997e-05
    stderr: 1.876218700735101e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.437980066445191
    stderr: 0.011724469687525869
    samples: 301
  Z_without_rattlers:
    mean: 4.382010941732419
    stderr: 0.24918065438327294
    samples: 301
  contacts:
    mean: 1302.8936877076412
    stderr: 5.550080925838334
    samples: 301
  rattler_fraction:
    mean: 0.346418604651163
    stderr: 0.03957134876271324
    samples: 301
coordination_frictional:
  Z:
    mean: 5.211574750830559
    stderr: 0.022200323703353442
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.61200370350199
    stderr: 0.022160983914241147
    samples: 301
  Z_s0_s0:
    mean: 2.960532287638653
    stderr: 0.02571542009482381
    samples: 301
  Z_s0_s1:
    mean: 1.651471415863335
    stderr: 0.027968749059353513
    samples: 301
  Z_s1:
    mean: 6.84920910398175
    stderr: 0.02903160556693109
    samples: 301
  Z_s1_s0:
    mean: 4.510735359746116
    stderr: 0.07639225489345863
    samples: 301
  Z_s1_s1:
    mean: 2.3384737442356314
    stderr: 0.018759354349415617
    samples: 301
  Z_sliding:
    mean: 5.21154817275747
    stderr: 0.022199984923747525
    samples: 301
  Z_sticking:
    mean: 2.6578073089700997e-05
    stderr: 1.876218700735101e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.437980066445191
    stderr: 0.011724469687525869
    samples: 301
  Z_without_rattlers:
    mean: 5.360346976282999
    stderr: 0.021003659299318526
    samples: 301
  contacts:
    mean: 1302.8936877076412
    stderr: 5.550080925838334
    samples: 301
  rattler_fraction:
    mean: 0.03449833887043192
    stderr: 0.0007860539581053212
    samples: 301
force_distribution:
  contacts:
    mean: 1302.9180327868853
    stderr: 4.952026415373943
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
    mean: 1854.416727462376
    stderr: 111.16062941488418
    samples: 61
  mean_tangential_force:
    mean: 0.18544652853056987
    stderr: 0.01111688949372854
    samples: 61
  outside_fraction:
    mean: 0.00039297462791129233
    stderr: 7.667568383980777e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.00011496903446415824
    stderr: 4.439140406854993e-05
    samples: 61
  theta_second_moment:
    mean: 1.6054410578187512
    stderr: 0.006697012778834091
    samples: 61
  theta_second_moment_run: 1.8876243736794633
  underflow_fraction:
    mean: 0.0002780055934471341
    stderr: 5.9680868063929316e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1302.9180327868853
    stderr: 4.952026415373943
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
    mean: 1854.4652853056973
    stderr: 111.16889493728543
    samples: 61
  mean_tangential_force:
    mean: 0.18544652853056987
    stderr: 0.01111688949372854
    samples: 61
  outside_fraction:
    mean: 0.00011496903446415824
    stderr: 4.439140406854993e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.00011496903446415824
    stderr: 4.439140406854993e-05
    samples: 61
  theta_second_moment:
    mean: 1.605422502914425
    stderr: 0.006704094931207959
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1606.5245901639344
    stderr: 3.2710987606860003
    samples: 61
  fraction_frictionless:
    mean: 0.1890924629342392
    stderr: 0.002244092363775006
    samples: 61
  fraction_sliding:
    mean: 0.8109075370657608
    stderr: 0.0022440923637750054
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 1515.0892378080832
    stderr: 87.29106861578252
    samples: 61
  mean_tangential_force:
    mean: 0.15151811631201803
    stderr: 0.008729678430137416
    samples: 61
  outside_fraction:
    mean: 0.11190648664121074
    stderr: 0.0015508528405660592
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007377425325030944
    stderr: 0.0001377218631880792
    samples: 61
  theta_second_moment:
    mean: 1.9827565638574813
    stderr: 0.011104711634342443
    samples: 61
  theta_second_moment_run: 2.32891068091833
  underflow_fraction:
    mean: 0.11116874410870763
    stderr: 0.0015177107957295487
    samples: 61
mobilization:
  contacts:
    mean: 1302.9180327868853
    stderr: 4.952026415373943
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
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 4.95896e-05)
  contact_stiffness: 1.0e+07
  contact_time: 0.000101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 0.000121802 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 869 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00997097 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.01663e-05"
  timestep_changes: 0 changes
  timestep_limit: 1.01663e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.63"
rheology:
  N1:
    mean: 19.780068745320012
    stderr: 15.072187471242943
    samples: 301
  N2:
    mean: -86.5370601442368
    stderr: 16.168013247358612
    samples: 301
  eta_s:
    mean: 371.7554954136823
    stderr: 21.46292011040113
    samples: 301
  eta_s_contact:
    mean: 362.3428268529848
    stderr: 21.472460066418865
    samples: 301
  eta_s_kinetic:
    mean: -0.005629169099604118
    stderr: 0.0006321159119170218
    samples: 301
  eta_s_lubrication:
    mean: 6.843297729797578
    stderr: 0.08521906182571924
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5749999999999922
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.000955557811719336
    stderr: 6.411182687605562e-05
    samples: 301
  mean_overlap:
    mean: 0.00018902398480587275
    stderr: 1.2181197492943517e-05
    samples: 301
  particle_pressure:
    mean: 1579.8860625010423
    stderr: 107.74600086440458
    samples: 301
  shear_stress:
    mean: 371.7554954136823
    stderr: 21.46292011040113
    samples: 301
  stress_contact:
    xx:
      mean: -1595.1089141080884
      stderr: 106.2405422367944
      samples: 301
    xy:
      mean: 362.3428268529848
      stderr: 21.472460066418865
      samples: 301
    xz:
      mean: -4.542369319214854
      stderr: 9.286512209234141
      samples: 301
    yy:
      mean: -1615.5009273791177
      stderr: 114.30904435642793
      samples: 301
    yz:
      mean: -7.489864691767983
      stderr: 16.10654050396262
      samples: 301
    zz:
      mean: -1528.9743445116637
      stderr: 103.0622312144145
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.05628639667574283
      stderr: 0.0032013025592982363
      samples: 301
    xy:
      mean: -0.005629169099604118
      stderr: 0.0006321159119170218
      samples: 301
    xz:
      mean: -6.85836912482588e-05
      stderr: 0.0002707555816630676
      samples: 301
    yy:
      mean: -0.054212135288969225
      stderr: 0.002912200179855781
      samples: 301
    yz:
      mean: 0.0002504820407972666
      stderr: 0.00027868819908347304
      samples: 301
    zz:
      mean: -0.04991426079147959
      stderr: 0.002817714851618945
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.3798362141435467
      stderr: 0.12055515430608685
      samples: 301
    xy:
      mean: 6.843297729797578
      stderr: 0.08521906182571924
      samples: 301
    xz:
      mean: 0.034616519846710006
      stderr: 0.07639311740910436
      samples: 301
    yy:
      mean: 0.230034050179773
      stderr: 0.12265658079116298
      samples: 301
    yz:
      mean: -0.020737333291804057
      stderr: 0.08264935648510334
      samples: 301
    zz:
      mean: 0.23621345246375763
      stderr: 0.12536063868284322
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
      mean: 1.5749999999999922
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
      mean: -1595.5450367189069
      stderr: 106.25280227881275
      samples: 301
    xy:
      mean: 371.7554954136823
      stderr: 21.46292011040113
      samples: 301
    xz:
      mean: -4.507821383059392
      stderr: 9.271092068564228
      samples: 301
    yy:
      mean: -1615.3251054642276
      stderr: 114.31754854737828
      samples: 301
    yz:
      mean: -7.51035154301899
      stderr: 16.147203318793515
      samples: 301
    zz:
      mean: -1528.7880453199891
      stderr: 103.09362668996894
      samples: 301
run:
  dt: 1.0166329504840938e-05
  events: 301
  final_strain: 7.000005847899218
  output: /work/runs/hs-work/knobs/point-0001.h5
  particle_steps_per_second: 1327719.7329244446
  particles: 500
  seed: 1
  status: complete
  steps: 688548
  wall_seconds: 259.297193122

