coordination:
  Z:
    mean: 4.395534883720933
    stderr: 0.04659195549232168
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.8642412359530156
    stderr: 0.0494323525642637
    samples: 301
  Z_s0_s0:
    mean: 2.465987691302217
    stderr: 0.037486847975963654
    samples: 301
  Z_s0_s1:
    mean: 1.3982535446507998
    stderr: 0.009707661833488054
    samples: 301
  Z_s1:
    mean: 5.846680220161648
    stderr: 0.039522855864248474
    samples: 301
  Z_s1_s0:
    mean: 3.819110427926808
    stderr: 0.026514956948183795
    samples: 301
  Z_s1_s1:
    mean: 2.027569792234839
    stderr: 0.016808516857110323
    samples: 301
  Z_sliding:
    mean: 2.330564784053153
    stderr: 0.010989012883219858
    samples: 301
  Z_sticking:
    mean: 2.0649700996677742
    stderr: 0.050188471660903414
    samples: 301
  Z_within_gap_min:
    mean: 5.153674418604654
    stderr: 0.032280666129388604
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 1098.8837209302326
    stderr: 11.64798887308046
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 4.395534883720933
    stderr: 0.04659195549232168
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.8642412359530156
    stderr: 0.0494323525642637
    samples: 301
  Z_s0_s0:
    mean: 2.465987691302217
    stderr: 0.037486847975963654
    samples: 301
  Z_s0_s1:
    mean: 1.3982535446507998
    stderr: 0.009707661833488054
    samples: 301
  Z_s1:
    mean: 5.846680220161648
    stderr: 0.039522855864248474
    samples: 301
  Z_s1_s0:
    mean: 3.819110427926808
    stderr: 0.026514956948183795
    samples: 301
  Z_s1_s1:
    mean: 2.027569792234839
    stderr: 0.016808516857110323
    samples: 301
  Z_sliding:
    mean: 2.330564784053153
    stderr: 0.010989012883219858
    samples: 301
  Z_sticking:
    mean: 2.0649700996677742
    stderr: 0.050188471660903414
    samples: 301
  Z_within_gap_min:
    mean: 5.153674418604654
    stderr: 0.032280666129388604
    samples: 301
  Z_without_rattlers:
    mean: 4.64704390751393
    stderr: 0.035193247132117085
    samples: 301
  contacts:
    mean: 1098.8837209302326
    stderr: 11.64798887308046
    samples: 301
  rattler_fraction:
    mean: 0.0676810631229235
    stderr: 0.0042914680531951415
    samples: 301
force_distribution:
  contacts:
    mean: 1103.360655737705
    stderr: 6.22622333632988
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.5332694126206045
    stderr: 0.004718202818085976
    samples: 61
  fraction_sticking:
    mean: 0.46673058737939543
    stderr: 0.004718202818085977
    samples: 61
  mean_normal_force:
    mean: 4079.680767373156
    stderr: 390.5738208101801
    samples: 61
  mean_tangential_force:
    mean: 574.8277376058984
    stderr: 53.19214272674872
    samples: 61
  outside_fraction:
    mean: 0.0009181317119452325
    stderr: 0.00015417919620961792
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007525706337065219
    stderr: 0.0001240999818705045
    samples: 61
  theta_second_moment:
    mean: 1.8220001487450128
    stderr: 0.008853903932576544
    samples: 61
  theta_second_moment_run: 2.808801449619696
  underflow_fraction:
    mean: 0.00010436558304386354
    stderr: 3.743958906212066e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1103.360655737705
    stderr: 6.22622333632988
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.5332694126206045
    stderr: 0.004718202818085976
    samples: 61
  fraction_sticking:
    mean: 0.46673058737939543
    stderr: 0.004718202818085977
    samples: 61
  mean_normal_force:
    mean: 4080.003457225756
    stderr: 390.5925706883053
    samples: 61
  mean_tangential_force:
    mean: 574.8277376058984
    stderr: 53.19214272674872
    samples: 61
  outside_fraction:
    mean: 0.0008137661289013689
    stderr: 0.00015150707167074358
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007525706337065219
    stderr: 0.0001240999818705045
    samples: 61
  theta_second_moment:
    mean: 1.8219929017831171
    stderr: 0.008850925723655085
    samples: 61
  theta_second_moment_run: 2.8087892965191887
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1290.1803278688524
    stderr: 4.421435606880336
    samples: 61
  fraction_frictionless:
    mean: 0.14497270562457953
    stderr: 0.00292887861605059
    samples: 61
  fraction_sliding:
    mean: 0.45545488347213187
    stderr: 0.0032348248864756068
    samples: 61
  fraction_sticking:
    mean: 0.39957241090328854
    stderr: 0.0049241119866335736
    samples: 61
  mean_normal_force:
    mean: 3530.8751397837154
    stderr: 348.58209765766844
    samples: 61
  mean_tangential_force:
    mean: 497.4202734703422
    stderr: 47.5375765149959
    samples: 61
  outside_fraction:
    mean: 0.09018557240621779
    stderr: 0.001877925445470861
    samples: 61
  tangential_outside_fraction:
    mean: 0.001959692489171003
    stderr: 0.00019491929835515674
    samples: 61
  theta_second_moment:
    mean: 2.133272402841002
    stderr: 0.013667500839401872
    samples: 61
  theta_second_moment_run: 3.284942598801431
  underflow_fraction:
    mean: 0.08804650699161766
    stderr: 0.001793917956978182
    samples: 61
mobilization:
  contacts:
    mean: 1103.360655737705
    stderr: 6.22622333632988
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.5332694126206045
    stderr: 0.004718202818085976
    samples: 61
  sliding_fraction:
    mean: 0.5332694126206045
    stderr: 0.004718202818085976
    samples: 61
  sticking_fraction:
    mean: 0.46673058737939543
    stderr: 0.004718202818085977
    samples: 61
physics:
  box: 8.61895 x 8.61895 x 8.61895 (Lees-Edwards offset 4.28783e-05)
  contact_stiffness: 35014735.573497385
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.50147e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 5.83498e-05 d_s (0.583498 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 517 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.63517e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.6"
rheology:
  N1:
    mean: -30.43593902052784
    stderr: 45.12187952860205
    samples: 301
  N2:
    mean: -309.6788421033201
    stderr: 54.01168243950001
    samples: 301
  eta_s:
    mean: 1025.5523782430844
    stderr: 109.70144818176801
    samples: 301
  eta_s_contact:
    mean: 1015.955770145439
    stderr: 109.73284358638813
    samples: 301
  eta_s_kinetic:
    mean: -0.0010398753959834374
    stderr: 0.0001774636991446654
    samples: 301
  eta_s_lubrication:
    mean: 7.097647973041131
    stderr: 0.08699360647593622
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4999999999999998
    stderr: 1.2819751242557092e-16
    samples: 301
  max_overlap:
    mean: 0.0006648008629930752
    stderr: 6.0683633289269144e-05
    samples: 301
  mean_overlap:
    mean: 0.00011249985686816062
    stderr: 1.0282190105441017e-05
    samples: 301
  particle_pressure:
    mean: 2678.009924809891
    stderr: 257.3116739240106
    samples: 301
  shear_stress:
    mean: 1025.5523782430844
    stderr: 109.70144818176801
    samples: 301
  stress_contact:
    xx:
      mean: -2800.7381124275253
      stderr: 264.1723748589134
      samples: 301
    xy:
      mean: 1015.955770145439
      stderr: 109.73284358638813
      samples: 301
    xz:
      mean: 25.08502896597904
      stderr: 22.58725711137453
      samples: 301
    yy:
      mean: -2771.3670054907457
      stderr: 273.21861000580867
      samples: 301
    yz:
      mean: 2.9759902427885323
      stderr: 34.22349182633487
      samples: 301
    zz:
      mean: -2462.1078483993183
      stderr: 237.28496848468393
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.021882535646867523
      stderr: 0.0006650848251980034
      samples: 301
    xy:
      mean: -0.0010398753959834374
      stderr: 0.0001774636991446654
      samples: 301
    xz:
      mean: 0.00013488662670056413
      stderr: 0.0001680329736873867
      samples: 301
    yy:
      mean: -0.02079833141437537
      stderr: 0.001090920194114866
      samples: 301
    yz:
      mean: 4.1987109361775525e-05
      stderr: 0.0001596715108495445
      samples: 301
    zz:
      mean: -0.017722960201532197
      stderr: 0.0008885586453895888
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7668365615110029
      stderr: 0.15974376772018506
      samples: 301
    xy:
      mean: 7.097647973041131
      stderr: 0.08699360647593622
      samples: 301
    xz:
      mean: -0.05080647025755311
      stderr: 0.07986707613528547
      samples: 301
    yy:
      mean: 0.2969113180064509
      stderr: 0.13898178401074937
      samples: 301
    yz:
      mean: -0.0665603511015917
      stderr: 0.07495850675677804
      samples: 301
    zz:
      mean: 0.7135209586869325
      stderr: 0.12525123344020545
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
      mean: 1.4999999999999998
      stderr: 1.2819751242557092e-16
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
      mean: -2801.5268315246817
      stderr: 264.1686306260711
      samples: 301
    xy:
      mean: 1025.5523782430844
      stderr: 109.70144818176801
      samples: 301
    xz:
      mean: 25.03435738234819
      stderr: 22.60364255381358
      samples: 301
    yy:
      mean: -2771.090892504153
      stderr: 273.209289912685
      samples: 301
    yz:
      mean: 2.9094718787962983
      stderr: 34.307517133089966
      samples: 301
    zz:
      mean: -2461.4120504008342
      stderr: 237.33003208070508
      samples: 301
run:
  dt: 5.432988130149102e-06
  events: 301
  final_strain: 7.000004974887373
  output: results/point-0023.h5
  particle_steps_per_second: 1528461.9296698084
  particles: 500
  seed: 1
  status: complete
  steps: 1251406
  wall_seconds: 409.367736189

