coordination:
  Z:
    mean: 3.894490066225167
    stderr: 0.03163872615534333
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.39729671045489
    stderr: 0.04174481272598824
    samples: 151
  Z_s0_s0:
    mean: 2.129844750841386
    stderr: 0.034715301406676315
    samples: 151
  Z_s0_s1:
    mean: 1.2674519596135054
    stderr: 0.013169019960575516
    samples: 151
  Z_s1:
    mean: 5.252495799149946
    stderr: 0.03547825501307789
    samples: 151
  Z_s1_s0:
    mean: 3.4618463971533067
    stderr: 0.035969114220676446
    samples: 151
  Z_s1_s1:
    mean: 1.7906494019966392
    stderr: 0.025844453837176505
    samples: 151
  Z_sliding:
    mean: 0.8277086092715232
    stderr: 0.008427485947856011
    samples: 151
  Z_sticking:
    mean: 3.0667814569536422
    stderr: 0.03607846348912324
    samples: 151
  Z_within_gap_min:
    mean: 4.670278145695364
    stderr: 0.01761593218866721
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 973.6225165562914
    stderr: 7.909681538835823
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.894490066225167
    stderr: 0.03163872615534333
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.39729671045489
    stderr: 0.04174481272598824
    samples: 151
  Z_s0_s0:
    mean: 2.129844750841386
    stderr: 0.034715301406676315
    samples: 151
  Z_s0_s1:
    mean: 1.2674519596135054
    stderr: 0.013169019960575516
    samples: 151
  Z_s1:
    mean: 5.252495799149946
    stderr: 0.03547825501307789
    samples: 151
  Z_s1_s0:
    mean: 3.4618463971533067
    stderr: 0.035969114220676446
    samples: 151
  Z_s1_s1:
    mean: 1.7906494019966392
    stderr: 0.025844453837176505
    samples: 151
  Z_sliding:
    mean: 0.8277086092715232
    stderr: 0.008427485947856011
    samples: 151
  Z_sticking:
    mean: 3.0667814569536422
    stderr: 0.03607846348912324
    samples: 151
  Z_within_gap_min:
    mean: 4.670278145695364
    stderr: 0.01761593218866721
    samples: 151
  Z_without_rattlers:
    mean: 4.240750360404241
    stderr: 0.02429806091066901
    samples: 151
  contacts:
    mean: 973.6225165562914
    stderr: 7.909681538835823
    samples: 151
  rattler_fraction:
    mean: 0.10015894039735097
    stderr: 0.004304514759444762
    samples: 151
force_distribution:
  contacts:
    mean: 973.9354838709677
    stderr: 7.7420698913063974
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.21499950326403247
    stderr: 0.003794872852968331
    samples: 31
  fraction_sticking:
    mean: 0.7850004967359677
    stderr: 0.0037948728529683304
    samples: 31
  mean_normal_force:
    mean: 15580.352490308065
    stderr: 2567.7314492730584
    samples: 31
  mean_tangential_force:
    mean: 3804.5338850767153
    stderr: 627.6088301789588
    samples: 31
  outside_fraction:
    mean: 0.0007752499017656454
    stderr: 0.00018269952078188732
    samples: 31
  tangential_outside_fraction:
    mean: 0.0005636594987266382
    stderr: 0.00014894086210811503
    samples: 31
  theta_second_moment:
    mean: 1.7879254281126324
    stderr: 0.015612218492670308
    samples: 31
  theta_second_moment_run: 3.197955154614946
  underflow_fraction:
    mean: 0.00020406440070055735
    stderr: 7.612501609870648e-05
    samples: 31
force_distribution_contact:
  contacts:
    mean: 973.9354838709677
    stderr: 7.7420698913063974
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.21499950326403247
    stderr: 0.003794872852968331
    samples: 31
  fraction_sticking:
    mean: 0.7850004967359677
    stderr: 0.0037948728529683304
    samples: 31
  mean_normal_force:
    mean: 15579.792580225205
    stderr: 2567.726209020652
    samples: 31
  mean_tangential_force:
    mean: 3804.5338850767153
    stderr: 627.6088301789588
    samples: 31
  outside_fraction:
    mean: 0.0005711855010650881
    stderr: 0.00015316573362380084
    samples: 31
  tangential_outside_fraction:
    mean: 0.0005636594987266382
    stderr: 0.00014894086210811503
    samples: 31
  theta_second_moment:
    mean: 1.7878735863600164
    stderr: 0.015611812076910061
    samples: 31
  theta_second_moment_run: 3.1980149218939653
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1167.5806451612902
    stderr: 3.6036941003533114
    samples: 31
  fraction_frictionless:
    mean: 0.16608528745917836
    stderr: 0.004871369939961127
    samples: 31
  fraction_sliding:
    mean: 0.17894590614517117
    stderr: 0.002630197553758261
    samples: 31
  fraction_sticking:
    mean: 0.6549688063956505
    stderr: 0.006310476995879532
    samples: 31
  mean_normal_force:
    mean: 13282.5390299273
    stderr: 2304.118694592734
    samples: 31
  mean_tangential_force:
    mean: 3243.6839776647553
    stderr: 563.6709021756953
    samples: 31
  outside_fraction:
    mean: 0.09531414863235624
    stderr: 0.0034062381249003897
    samples: 31
  tangential_outside_fraction:
    mean: 0.0020783886889725618
    stderr: 0.00028131451256603227
    samples: 31
  theta_second_moment:
    mean: 2.147490806406477
    stderr: 0.027111378348829953
    samples: 31
  theta_second_moment_run: 3.83327633970157
  underflow_fraction:
    mean: 0.09329190542970645
    stderr: 0.0032059842025472184
    samples: 31
mobilization:
  contacts:
    mean: 973.9354838709677
    stderr: 7.7420698913063974
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.21499950326403247
    stderr: 0.003794872852968331
    samples: 31
  sliding_fraction:
    mean: 0.21499950326403247
    stderr: 0.003794872852968331
    samples: 31
  sticking_fraction:
    mean: 0.7850004967359677
    stderr: 0.0037948728529683304
    samples: 31
physics:
  box: 8.692 x 8.692 x 8.692 (Lees-Edwards offset 9.77244e-06)
  contact_stiffness: 44478953.682725765
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.4479e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000123519 d_s"
  contact_time: 1.20511e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 375 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.6934e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.20511e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.20511e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.585"
rheology:
  N1:
    mean: -469.39734559748075
    stderr: 219.45563627684456
    samples: 151
  N2:
    mean: -1523.376017193021
    stderr: 255.64721919479086
    samples: 151
  eta_s:
    mean: 4095.3371236532703
    stderr: 556.653558735722
    samples: 151
  eta_s_contact:
    mean: 4086.761325141388
    stderr: 556.6679343858342
    samples: 151
  eta_s_kinetic:
    mean: -0.0004129262186404815
    stderr: 2.7267676540138962e-05
    samples: 151
  eta_s_lubrication:
    mean: 6.11371143809868
    stderr: 0.20863473460659696
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.4625000000000037
    stderr: 2.3075552236602768e-15
    samples: 151
  max_overlap:
    mean: 0.002115032952244569
    stderr: 0.0003042991384782669
    samples: 151
  mean_overlap:
    mean: 0.0003756122830119876
    stderr: 5.5805281030124565e-05
    samples: 151
  particle_pressure:
    mean: 9965.237576668695
    stderr: 1407.577774777321
    samples: 151
  shear_stress:
    mean: 4095.3371236532703
    stderr: 556.653558735722
    samples: 151
  stress_contact:
    xx:
      mean: -10784.87596165987
      stderr: 1748.8530786001622
      samples: 151
    xy:
      mean: 4086.761325141388
      stderr: 556.6679343858342
      samples: 151
    xz:
      mean: 88.19234393677526
      stderr: 81.16958593401783
      samples: 151
    yy:
      mean: -10316.757192250809
      stderr: 1452.2025345819488
      samples: 151
    yz:
      mean: 37.13002061419109
      stderr: 51.75560985851013
      samples: 151
    zz:
      mean: -8793.211415864263
      stderr: 1222.514062096654
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0025530961579732503
      stderr: 0.0001067992791186259
      samples: 151
    xy:
      mean: -0.0004129262186404815
      stderr: 2.7267676540138962e-05
      samples: 151
    xz:
      mean: 8.333788807658921e-05
      stderr: 2.4490397727571046e-05
      samples: 151
    yy:
      mean: -0.0026117099531236805
      stderr: 0.00014238178733216812
      samples: 151
    yz:
      mean: -2.098921367893992e-06
      stderr: 2.3073415161110125e-05
      samples: 151
    zz:
      mean: -0.002284940916081465
      stderr: 0.00012525188399550096
      samples: 151
  stress_lubrication:
    xx:
      mean: -1.0826313753332562
      stderr: 0.3332359332750341
      samples: 151
    xy:
      mean: 6.11371143809868
      stderr: 0.20863473460659696
      samples: 151
    xz:
      mean: 0.010196858532238983
      stderr: 0.15693745920031996
      samples: 151
    yy:
      mean: 0.19600342687816588
      stderr: 0.3701846140931595
      samples: 151
    yz:
      mean: -0.1157778020913374
      stderr: 0.20094086863142743
      samples: 151
    zz:
      mean: 0.025917464328527845
      stderr: 0.32423409211327897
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
      mean: 1.4625000000000037
      stderr: 2.3075552236602768e-15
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
      mean: -10785.961146131356
      stderr: 1748.932003627922
      samples: 151
    xy:
      mean: 4095.3371236532703
      stderr: 556.653558735722
      samples: 151
    xz:
      mean: 88.20262413319566
      stderr: 81.14930578883849
      samples: 151
    yy:
      mean: -10316.563800533875
      stderr: 1452.1592592387742
      samples: 151
    yz:
      mean: 37.014240713178395
      stderr: 51.75122116973151
      samples: 151
    zz:
      mean: -8793.187783340856
      stderr: 1222.5227972709738
      samples: 151
run:
  dt: 1.2051106074455518e-06
  events: 151
  final_strain: 4.000001124222585
  output: results-low-stokes/point-0009.h5
  particle_steps_per_second: 1774469.083590594
  particles: 500
  seed: 1
  status: complete
  steps: 3561213
  wall_seconds: 1003.45873392

