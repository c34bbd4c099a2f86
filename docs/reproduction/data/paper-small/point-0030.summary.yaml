coordination:
  Z:
    mean: 3.5150166112956827
    stderr: 0.016037869337375513
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.066472414356515
    stderr: 0.01605443998247557
    samples: 301
  Z_s0_s0:
    mean: 1.9256031806546487
    stderr: 0.012848986511503
    samples: 301
  Z_s0_s1:
    mean: 1.140869233701868
    stderr: 0.00579626680089561
    samples: 301
  Z_s1:
    mean: 4.740144790995194
    stderr: 0.02487862412450608
    samples: 301
  Z_s1_s0:
    mean: 3.116105518917043
    stderr: 0.015831594396476065
    samples: 301
  Z_s1_s1:
    mean: 1.6240392720781471
    stderr: 0.016979018763976953
    samples: 301
  Z_sliding:
    mean: 0.9616212624584709
    stderr: 0.007065744797877204
    samples: 301
  Z_sticking:
    mean: 2.5533953488372103
    stderr: 0.016527903473824997
    samples: 301
  Z_within_gap_min:
    mean: 4.407986710963458
    stderr: 0.011838332247319281
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 878.7541528239203
    stderr: 4.009467334343872
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.5150166112956827
    stderr: 0.016037869337375513
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.066472414356515
    stderr: 0.01605443998247557
    samples: 301
  Z_s0_s0:
    mean: 1.9256031806546487
    stderr: 0.012848986511503
    samples: 301
  Z_s0_s1:
    mean: 1.140869233701868
    stderr: 0.00579626680089561
    samples: 301
  Z_s1:
    mean: 4.740144790995194
    stderr: 0.02487862412450608
    samples: 301
  Z_s1_s0:
    mean: 3.116105518917043
    stderr: 0.015831594396476065
    samples: 301
  Z_s1_s1:
    mean: 1.6240392720781471
    stderr: 0.016979018763976953
    samples: 301
  Z_sliding:
    mean: 0.9616212624584709
    stderr: 0.007065744797877204
    samples: 301
  Z_sticking:
    mean: 2.5533953488372103
    stderr: 0.016527903473824997
    samples: 301
  Z_within_gap_min:
    mean: 4.407986710963458
    stderr: 0.011838332247319281
    samples: 301
  Z_without_rattlers:
    mean: 3.9032937923167994
    stderr: 0.01266089676766131
    samples: 301
  contacts:
    mean: 878.7541528239203
    stderr: 4.009467334343872
    samples: 301
  rattler_fraction:
    mean: 0.12895016611295687
    stderr: 0.0049929578642449205
    samples: 301
force_distribution:
  contacts:
    mean: 880.5901639344262
    stderr: 3.273955600306171
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.270932693155722
    stderr: 0.0031044620373810385
    samples: 61
  fraction_sticking:
    mean: 0.7290673068442785
    stderr: 0.0031044620373810385
    samples: 61
  mean_normal_force:
    mean: 2027.3154682147726
    stderr: 119.32309479130183
    samples: 61
  mean_tangential_force:
    mean: 526.903083532188
    stderr: 29.328168637461673
    samples: 61
  outside_fraction:
    mean: 0.0008084479224555635
    stderr: 0.0001777068519258741
    samples: 61
  tangential_outside_fraction:
    mean: 0.00046979718908765205
    stderr: 0.00012927790635470216
    samples: 61
  theta_second_moment:
    mean: 1.7745205130063992
    stderr: 0.01373897096457138
    samples: 61
  theta_second_moment_run: 2.1165504316961683
  underflow_fraction:
    mean: 0.000395291242919873
    stderr: 0.00010100206037477691
    samples: 61
force_distribution_contact:
  contacts:
    mean: 880.5901639344262
    stderr: 3.273955600306171
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.270932693155722
    stderr: 0.0031044620373810385
    samples: 61
  fraction_sticking:
    mean: 0.7290673068442785
    stderr: 0.0031044620373810385
    samples: 61
  mean_normal_force:
    mean: 2027.2583384233164
    stderr: 119.31519271926898
    samples: 61
  mean_tangential_force:
    mean: 526.903083532188
    stderr: 29.328168637461673
    samples: 61
  outside_fraction:
    mean: 0.00041315667953569066
    stderr: 0.00012936928867601116
    samples: 61
  tangential_outside_fraction:
    mean: 0.00046979718908765205
    stderr: 0.00012927790635470216
    samples: 61
  theta_second_moment:
    mean: 1.7743884538650407
    stderr: 0.013740435743915376
    samples: 61
  theta_second_moment_run: 2.116355521437461
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1100.8688524590164
    stderr: 3.5428938751439114
    samples: 61
  fraction_frictionless:
    mean: 0.20011611653736758
    stderr: 0.002230024496776551
    samples: 61
  fraction_sliding:
    mean: 0.21644471724692133
    stderr: 0.00215227804663076
    samples: 61
  fraction_sticking:
    mean: 0.5834391662157111
    stderr: 0.0037581790356931437
    samples: 61
  mean_normal_force:
    mean: 1632.3541944921299
    stderr: 99.78167570290827
    samples: 61
  mean_tangential_force:
    mean: 424.11189494177665
    stderr: 24.552812590618288
    samples: 61
  outside_fraction:
    mean: 0.11875751980587844
    stderr: 0.0019167350965139255
    samples: 61
  tangential_outside_fraction:
    mean: 0.0022788526863256496
    stderr: 0.0002916420508145382
    samples: 61
  theta_second_moment:
    mean: 2.2221722186524673
    stderr: 0.02421648914421561
    samples: 61
  theta_second_moment_run: 2.647304349015769
  underflow_fraction:
    mean: 0.1162401735692925
    stderr: 0.0017909960060883637
    samples: 61
mobilization:
  contacts:
    mean: 880.5901639344262
    stderr: 3.273955600306171
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.270932693155722
    stderr: 0.0031044620373810385
    samples: 61
  sliding_fraction:
    mean: 0.270932693155722
    stderr: 0.0031044620373810385
    samples: 61
  sticking_fraction:
    mean: 0.7290673068442785
    stderr: 0.0031044620373810385
    samples: 61
physics:
  box: 8.76758 x 8.76758 x 8.76758 (Lees-Edwards offset 1.7097e-07)
  contact_stiffness: 19781288.968889255
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.97813e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000118535 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 465 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.22867e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.57"
rheology:
  N1:
    mean: -16.272613303235875
    stderr: 13.32029881804086
    samples: 301
  N2:
    mean: -159.71679909301722
    stderr: 21.806088757674395
    samples: 301
  eta_s:
    mean: 479.48133066129293
    stderr: 23.967806185647905
    samples: 301
  eta_s_contact:
    mean: 471.6173677147287
    stderr: 24.00543910436251
    samples: 301
  eta_s_kinetic:
    mean: -0.001197154364941059
    stderr: 0.00019599111774335276
    samples: 301
  eta_s_lubrication:
    mean: 5.4401601009297895
    stderr: 0.0723837138517426
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4250000000000074
    stderr: 4.6151104473205536e-15
    samples: 301
  max_overlap:
    mean: 0.0005632427279431685
    stderr: 2.7391217498834256e-05
    samples: 301
  mean_overlap:
    mean: 9.90988742415653e-05
    stderr: 4.67493173866311e-06
    samples: 301
  particle_pressure:
    mean: 1004.6520720062653
    stderr: 50.26179459837591
    samples: 301
  shear_stress:
    mean: 479.48133066129293
    stderr: 23.967806185647905
    samples: 301
  stress_contact:
    xx:
      mean: -1068.0518367335512
      stderr: 52.6843227503766
      samples: 301
    xy:
      mean: 471.6173677147287
      stderr: 24.00543910436251
      samples: 301
    xz:
      mean: 14.054054528077858
      stderr: 7.9888323538377914
      samples: 301
    yy:
      mean: -1052.6860537182154
      stderr: 51.92790532371177
      samples: 301
    yz:
      mean: -15.495104735462695
      stderr: 8.201238061692191
      samples: 301
    zz:
      mean: -893.0926073477066
      stderr: 47.07906472791859
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.01961759929851593
      stderr: 0.0004378690231460079
      samples: 301
    xy:
      mean: -0.001197154364941059
      stderr: 0.00019599111774335276
      samples: 301
    xz:
      mean: 5.607071360056569e-05
      stderr: 0.00011855586336131682
      samples: 301
    yy:
      mean: -0.018607566561087537
      stderr: 0.0007519946667797501
      samples: 301
    yz:
      mean: -3.099500764236716e-05
      stderr: 0.0001231383795117446
      samples: 301
    zz:
      mean: -0.015239898715099738
      stderr: 0.0005425549600217068
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6679595732449777
      stderr: 0.13113789014042856
      samples: 301
    xy:
      mean: 5.4401601009297895
      stderr: 0.0723837138517426
      samples: 301
    xz:
      mean: -0.05345649561900271
      stderr: 0.0710120146836807
      samples: 301
    yy:
      mean: 0.23786068191715945
      stderr: 0.12086956585058978
      samples: 301
    yz:
      mean: 0.009777494353015555
      stderr: 0.06613050850364256
      samples: 301
    zz:
      mean: 0.35784573657998936
      stderr: 0.11524570005935486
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
      mean: 1.4250000000000074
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
      mean: -1068.7394139060948
      stderr: 52.70786636726281
      samples: 301
    xy:
      mean: 479.48133066129293
      stderr: 23.967806185647905
      samples: 301
    xz:
      mean: 14.000654103172462
      stderr: 7.9797412003827235
      samples: 301
    yy:
      mean: -1052.4668006028585
      stderr: 51.96847168503898
      samples: 301
    yz:
      mean: -15.48535823611733
      stderr: 8.207193673020463
      samples: 301
    zz:
      mean: -892.7500015098424
      stderr: 47.084616316369186
      samples: 301
run:
  dt: 7.228311967481337e-06
  events: 301
  final_strain: 7.0000000194828225
  output: results/point-0030.h5
  particle_steps_per_second: 2432093.3318912117
  particles: 500
  seed: 1
  status: complete
  steps: 937062
  wall_seconds: 192.645156276

