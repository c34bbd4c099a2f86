coordination:
  Z:
    mean: 4.9948438538205995
    stderr: 0.028566458915859842
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.394014487228364
    stderr: 0.02772724316672261
    samples: 301
  Z_s0_s0:
    mean: 2.8043497993936417
    stderr: 0.02180111596669361
    samples: 301
  Z_s0_s1:
    mean: 1.5896646878347218
    stderr: 0.009730069523465388
    samples: 301
  Z_s1:
    mean: 6.635915108841181
    stderr: 0.038090829520589904
    samples: 301
  Z_s1_s0:
    mean: 4.341919968264985
    stderr: 0.026576160041704003
    samples: 301
  Z_s1_s1:
    mean: 2.2939951405761874
    stderr: 0.02506317618811414
    samples: 301
  Z_sliding:
    mean: 4.9947906976744205
    stderr: 0.028568305392438823
    samples: 301
  Z_sticking:
    mean: 5.3156146179401995e-05
    stderr: 2.644484882675404e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.923787375415285
    stderr: 0.015490952799290898
    samples: 301
  Z_without_rattlers:
    mean: 2.0770464488982916
    stderr: 0.31413806892175433
    samples: 301
  contacts:
    mean: 1248.7109634551496
    stderr: 7.1416147289649565
    samples: 301
  rattler_fraction:
    mean: 0.7194219269102995
    stderr: 0.0440660960222423
    samples: 301
coordination_frictional:
  Z:
    mean: 4.9948438538205995
    stderr: 0.028566458915859842
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.394014487228364
    stderr: 0.02772724316672261
    samples: 301
  Z_s0_s0:
    mean: 2.8043497993936417
    stderr: 0.02180111596669361
    samples: 301
  Z_s0_s1:
    mean: 1.5896646878347218
    stderr: 0.009730069523465388
    samples: 301
  Z_s1:
    mean: 6.635915108841181
    stderr: 0.038090829520589904
    samples: 301
  Z_s1_s0:
    mean: 4.341919968264985
    stderr: 0.026576160041704003
    samples: 301
  Z_s1_s1:
    mean: 2.2939951405761874
    stderr: 0.02506317618811414
    samples: 301
  Z_sliding:
    mean: 4.9947906976744205
    stderr: 0.028568305392438823
    samples: 301
  Z_sticking:
    mean: 5.3156146179401995e-05
    stderr: 2.644484882675404e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.923787375415285
    stderr: 0.015490952799290898
    samples: 301
  Z_without_rattlers:
    mean: 5.206794932003816
    stderr: 0.02497312277129971
    samples: 301
  contacts:
    mean: 1248.7109634551496
    stderr: 7.1416147289649565
    samples: 301
  rattler_fraction:
    mean: 0.04859800664451834
    stderr: 0.0014039547218784862
    samples: 301
force_distribution:
  contacts:
    mean: 1247.2459016393443
    stderr: 6.962277771818356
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
    mean: 668.4872491388944
    stderr: 18.76469295588078
    samples: 61
  mean_tangential_force:
    mean: 0.06681455030280475
    stderr: 0.0018674342030603956
    samples: 61
  outside_fraction:
    mean: 0.005282725948214077
    stderr: 0.00029393242326365395
    samples: 61
  tangential_outside_fraction:
    mean: 2.5983770088354804e-05
    stderr: 1.82208764190095e-05
    samples: 61
  theta_second_moment:
    mean: 1.5806979945897657
    stderr: 0.006012936914880803
    samples: 61
  theta_second_moment_run: 1.6245337623451919
  underflow_fraction:
    mean: 0.005256742178125722
    stderr: 0.0002929920845156296
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1247.2459016393443
    stderr: 6.962277771818356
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
    mean: 668.1455030280478
    stderr: 18.67434203060392
    samples: 61
  mean_tangential_force:
    mean: 0.06681455030280475
    stderr: 0.0018674342030603956
    samples: 61
  outside_fraction:
    mean: 2.5983770088354804e-05
    stderr: 1.82208764190095e-05
    samples: 61
  tangential_outside_fraction:
    mean: 2.5983770088354804e-05
    stderr: 1.82208764190095e-05
    samples: 61
  theta_second_moment:
    mean: 1.5797728206909556
    stderr: 0.00598230311048501
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1478.1639344262296
    stderr: 3.5324825308484353
    samples: 61
  fraction_frictionless:
    mean: 0.15639744475968637
    stderr: 0.00317062995362975
    samples: 61
  fraction_sliding:
    mean: 0.8436025552403135
    stderr: 0.003170629953629751
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 565.6107816050547
    stderr: 17.670859320947233
    samples: 61
  mean_tangential_force:
    mean: 0.056538624969756326
    stderr: 0.0017590517267130096
    samples: 61
  outside_fraction:
    mean: 0.10190031243134272
    stderr: 0.0026791687738310956
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003792273083315872
    stderr: 8.402099861703944e-05
    samples: 61
  theta_second_moment:
    mean: 1.885467621959143
    stderr: 0.013563566737767938
    samples: 61
  theta_second_moment_run: 1.9347706730419865
  underflow_fraction:
    mean: 0.1015100234208364
    stderr: 0.0026518113219815512
    samples: 61
mobilization:
  contacts:
    mean: 1247.2459016393443
    stderr: 6.962277771818356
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
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 8.47991)
  contact_stiffness: 477717.3287700276
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 477717 holds the mean overlap at 0.001 d_s (within 25%), set from 100000 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00134395 d_s (1.34395 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.00101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.44444e-05 (viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 795 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00997097 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.22222e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.22222e-05 (viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.63"
rheology:
  N1:
    mean: -4.243590297492139
    stderr: 7.708276808300102
    samples: 301
  N2:
    mean: -24.716207071944314
    stderr: 3.512964299216048
    samples: 301
  eta_s:
    mean: 133.5598310861129
    stderr: 3.582635138285965
    samples: 301
  eta_s_contact:
    mean: 127.27307807495336
    stderr: 3.5855848484343986
    samples: 301
  eta_s_kinetic:
    mean: -0.0033710629655329424
    stderr: 0.0003167099775178739
    samples: 301
  eta_s_lubrication:
    mean: 3.715124074124986
    stderr: 0.10776078483864761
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
    mean: 0.006746686893680987
    stderr: 0.00019043276688631336
    samples: 301
  mean_overlap:
    mean: 0.001380729227792109
    stderr: 4.230715589939469e-05
    samples: 301
  particle_pressure:
    mean: 525.2109659364312
    stderr: 18.961043783805984
    samples: 301
  shear_stress:
    mean: 133.5598310861129
    stderr: 3.582635138285965
    samples: 301
  stress_contact:
    xx:
      mean: -535.7163035257082
      stderr: 19.84028355282725
      samples: 301
    xy:
      mean: 127.27307807495336
      stderr: 3.5855848484343986
      samples: 301
    xz:
      mean: -1.5930508586552798
      stderr: 2.5355853629622986
      samples: 301
    yy:
      mean: -532.3183471458524
      stderr: 19.252806084755896
      samples: 301
    yz:
      mean: 2.630776872094835
      stderr: 1.902954731287771
      samples: 301
    zz:
      mean: -507.4025673650123
      stderr: 18.422911241084957
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.04044708117345552
      stderr: 0.0009429103191829407
      samples: 301
    xy:
      mean: -0.0033710629655329424
      stderr: 0.0003167099775178739
      samples: 301
    xz:
      mean: -0.00042853012569536345
      stderr: 0.0002150144387344088
      samples: 301
    yy:
      mean: -0.04079519776148596
      stderr: 0.0011646521754467417
      samples: 301
    yz:
      mean: 0.0001689634812835966
      stderr: 0.000213884447776768
      samples: 301
    zz:
      mean: -0.037489236533510925
      stderr: 0.001135763281799473
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5220112185257092
      stderr: 0.19447396041408904
      samples: 301
    xy:
      mean: 3.715124074124986
      stderr: 0.10776078483864761
      samples: 301
    xz:
      mean: -0.03674282971321284
      stderr: 0.09397818838165997
      samples: 301
    yy:
      mean: 0.3239708156986519
      stderr: 0.22218058094600013
      samples: 301
    yz:
      mean: -0.005627029819356687
      stderr: 0.09126828419358492
      samples: 301
    zz:
      mean: 0.12109214557480787
      stderr: 0.191589584110327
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
      mean: -536.2787618254071
      stderr: 19.82314769405461
      samples: 301
    xy:
      mean: 133.5598310861129
      stderr: 3.582635138285965
      samples: 301
    xz:
      mean: -1.630222218494186
      stderr: 2.555742313112725
      samples: 301
    yy:
      mean: -532.0351715279148
      stderr: 19.272613347254087
      samples: 301
    yz:
      mean: 2.6253188057567587
      stderr: 1.9055597270287739
      samples: 301
    zz:
      mean: -507.3189644559712
      stderr: 18.464830043424598
      samples: 301
run:
  dt: 2.222222222222222e-05
  events: 301
  final_strain: 6.999999999999999
  output: /work/runs/hs-work/presets/point-0000.h5
  particle_steps_per_second: 2811454.0466680876
  particles: 500
  seed: 1
  status: complete
  steps: 315000
  wall_seconds: 56.020833841

