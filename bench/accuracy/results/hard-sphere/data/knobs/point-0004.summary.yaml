coordination:
  Z:
    mean: 3.6488637873754137
    stderr: 0.019643060923289792
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1716863642140045
    stderr: 0.0176923442852661
    samples: 301
  Z_s0_s0:
    mean: 2.0011074197120706
    stderr: 0.013239207107061838
    samples: 301
  Z_s0_s1:
    mean: 1.1705789445019341
    stderr: 0.008501962027746106
    samples: 301
  Z_s1:
    mean: 4.952199137204345
    stderr: 0.03179427643925249
    samples: 301
  Z_s1_s0:
    mean: 3.197252937967968
    stderr: 0.02322177688175431
    samples: 301
  Z_s1_s1:
    mean: 1.7549461992363768
    stderr: 0.027856401927282767
    samples: 301
  Z_sliding:
    mean: 0.9255415282392023
    stderr: 0.005772255184097071
    samples: 301
  Z_sticking:
    mean: 2.723322259136213
    stderr: 0.02243025735626324
    samples: 301
  Z_within_gap_min:
    mean: 4.185833887043189
    stderr: 0.01219632649673644
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 912.2159468438538
    stderr: 4.91076523082244
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.6488637873754137
    stderr: 0.019643060923289792
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1716863642140045
    stderr: 0.0176923442852661
    samples: 301
  Z_s0_s0:
    mean: 2.0011074197120706
    stderr: 0.013239207107061838
    samples: 301
  Z_s0_s1:
    mean: 1.1705789445019341
    stderr: 0.008501962027746106
    samples: 301
  Z_s1:
    mean: 4.952199137204345
    stderr: 0.03179427643925249
    samples: 301
  Z_s1_s0:
    mean: 3.197252937967968
    stderr: 0.02322177688175431
    samples: 301
  Z_s1_s1:
    mean: 1.7549461992363768
    stderr: 0.027856401927282767
    samples: 301
  Z_sliding:
    mean: 0.9255415282392023
    stderr: 0.005772255184097071
    samples: 301
  Z_sticking:
    mean: 2.723322259136213
    stderr: 0.02243025735626324
    samples: 301
  Z_within_gap_min:
    mean: 4.185833887043189
    stderr: 0.01219632649673644
    samples: 301
  Z_without_rattlers:
    mean: 4.050465990046074
    stderr: 0.01739709416744122
    samples: 301
  contacts:
    mean: 912.2159468438538
    stderr: 4.91076523082244
    samples: 301
  rattler_fraction:
    mean: 0.12376744186046515
    stderr: 0.002263565913894942
    samples: 301
force_distribution:
  contacts:
    mean: 909.8360655737705
    stderr: 4.730968796444741
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.25290351615723916
    stderr: 0.0032036217472591767
    samples: 61
  fraction_sticking:
    mean: 0.7470964838427608
    stderr: 0.0032036217472591767
    samples: 61
  mean_normal_force:
    mean: 3789.328843385266
    stderr: 312.3877806360882
    samples: 61
  mean_tangential_force:
    mean: 971.0886145554305
    stderr: 57.394453638343386
    samples: 61
  outside_fraction:
    mean: 0.002181580970609645
    stderr: 0.0002249435797165259
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003359523731321659
    stderr: 0.00015002919512649738
    samples: 61
  theta_second_moment:
    mean: 1.775583966799788
    stderr: 0.01251574440849265
    samples: 61
  theta_second_moment_run: 2.1586313819215883
  underflow_fraction:
    mean: 0.0015041247141238728
    stderr: 0.0001591555189760791
    samples: 61
force_distribution_contact:
  contacts:
    mean: 909.8360655737705
    stderr: 4.730968796444741
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.25290351615723916
    stderr: 0.0032036217472591767
    samples: 61
  fraction_sticking:
    mean: 0.7470964838427608
    stderr: 0.0032036217472591767
    samples: 61
  mean_normal_force:
    mean: 3789.6202913914963
    stderr: 229.71721251927647
    samples: 61
  mean_tangential_force:
    mean: 971.0886145554305
    stderr: 57.394453638343386
    samples: 61
  outside_fraction:
    mean: 0.0006962130558255327
    stderr: 0.0001813759474671999
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003359523731321659
    stderr: 0.00015002919512649738
    samples: 61
  theta_second_moment:
    mean: 1.7750617596164633
    stderr: 0.012537186120606565
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1045.8196721311476
    stderr: 2.9326230073308777
    samples: 61
  fraction_frictionless:
    mean: 0.13027183836077558
    stderr: 0.002700463330738869
    samples: 61
  fraction_sliding:
    mean: 0.21965627604837784
    stderr: 0.0026793436711917583
    samples: 61
  fraction_sticking:
    mean: 0.6500718855908467
    stderr: 0.004283407661787688
    samples: 61
  mean_normal_force:
    mean: 3322.749445894213
    stderr: 210.04998601461466
    samples: 61
  mean_tangential_force:
    mean: 851.5021141663536
    stderr: 52.57402098720587
    samples: 61
  outside_fraction:
    mean: 0.08161084648464492
    stderr: 0.002018334311578079
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012957403052121382
    stderr: 0.0002316938132847109
    samples: 61
  theta_second_moment:
    mean: 2.0450852447022707
    stderr: 0.01733749668321012
    samples: 61
  theta_second_moment_run: 2.4826307499909825
  underflow_fraction:
    mean: 0.07997011323371236
    stderr: 0.0019538679859601063
    samples: 61
mobilization:
  contacts:
    mean: 909.8360655737705
    stderr: 4.730968796444741
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.2529230787379348
    stderr: 0.003207937361021259
    samples: 61
  sliding_fraction:
    mean: 0.25290351615723916
    stderr: 0.0032036217472591767
    samples: 61
  sticking_fraction:
    mean: 0.7470964838427608
    stderr: 0.0032036217472591767
    samples: 61
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 4.56889e-06)
  contact_stiffness: 1.0e+07
  contact_time: 0.000101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 1.31274e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 528 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.00098e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "6.56372e-06"
  timestep_changes: 0 changes
  timestep_limit: 6.56372e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: -43.56881052076474
    stderr: 32.37883344391139
    samples: 301
  N2:
    mean: -283.57458855239855
    stderr: 23.825468732014357
    samples: 301
  eta_s:
    mean: 929.4204359823736
    stderr: 67.38230755536235
    samples: 301
  eta_s_contact:
    mean: 919.5618190164807
    stderr: 67.39753887203494
    samples: 301
  eta_s_kinetic:
    mean: -0.0024759755425642796
    stderr: 0.00021981323794489034
    samples: 301
  eta_s_lubrication:
    mean: 7.423592941435246
    stderr: 0.19085701098805957
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4374999999999998
    stderr: 3.8459253727671276e-16
    samples: 301
  max_overlap:
    mean: 0.0021775132354104865
    stderr: 0.00019371504194747906
    samples: 301
  mean_overlap:
    mean: 0.000385339531226394
    stderr: 2.9312923726458496e-05
    samples: 301
  particle_pressure:
    mean: 2084.049917612585
    stderr: 170.98970210364024
    samples: 301
  shear_stress:
    mean: 929.4204359823736
    stderr: 67.38230755536235
    samples: 301
  stress_contact:
    xx:
      mean: -2206.3538324469787
      stderr: 181.96654153429705
      samples: 301
    xy:
      mean: 919.5618190164807
      stderr: 67.39753887203494
      samples: 301
    xz:
      mean: -26.21687975710925
      stderr: 13.63943688114019
      samples: 301
    yy:
      mean: -2164.3540103866467
      stderr: 170.28810107087875
      samples: 301
    yz:
      mean: 11.17739995782635
      stderr: 12.82702072466218
      samples: 301
    zz:
      mean: -1881.1607276610284
      stderr: 162.35518331502092
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.024570293561217763
      stderr: 0.0014649249504613217
      samples: 301
    xy:
      mean: -0.0024759755425642796
      stderr: 0.00021981323794489034
      samples: 301
    xz:
      mean: -0.00042348001431201853
      stderr: 0.00022307044745524467
      samples: 301
    yy:
      mean: -0.022850062683979325
      stderr: 0.0009076742696759792
      samples: 301
    yz:
      mean: 5.407942257774486e-05
      stderr: 0.00018537186157652005
      samples: 301
    zz:
      mean: -0.0198804552319384
      stderr: 0.0007522512235372367
      samples: 301
  stress_lubrication:
    xx:
      mean: -1.2422514033541177
      stderr: 0.33998571911805325
      samples: 301
    xy:
      mean: 7.423592941435246
      stderr: 0.19085701098805957
      samples: 301
    xz:
      mean: 0.12429418389901079
      stderr: 0.13906365612443428
      samples: 301
    yy:
      mean: 0.3250168262001256
      stderr: 0.35000492172690734
      samples: 301
    yz:
      mean: -0.04918646619501558
      stderr: 0.13678639435092857
      samples: 301
    zz:
      mean: 0.703353045528419
      stderr: 0.32207048708502756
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
      mean: 1.4374999999999998
      stderr: 3.8459253727671276e-16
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
      mean: -2207.620654143894
      stderr: 181.95006063639218
      samples: 301
    xy:
      mean: 929.4204359823736
      stderr: 67.38230755536235
      samples: 301
    xz:
      mean: -26.093009053224513
      stderr: 13.657150037695194
      samples: 301
    yy:
      mean: -2164.05184362313
      stderr: 170.38978557552903
      samples: 301
    yz:
      mean: 11.128267571053906
      stderr: 12.887757478567016
      samples: 301
    zz:
      mean: -1880.477255070732
      stderr: 162.35857679217438
      samples: 301
run:
  dt: 6.563716828730398e-06
  events: 301
  final_strain: 7.000000522619279
  output: /work/runs/hs-work/knobs/point-0004.h5
  particle_steps_per_second: 1449784.668090571
  particles: 500
  seed: 1
  status: complete
  steps: 1066469
  wall_seconds: 367.802551466

