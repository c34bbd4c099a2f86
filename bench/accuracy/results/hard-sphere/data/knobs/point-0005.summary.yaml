coordination:
  Z:
    mean: 3.714431893687708
    stderr: 0.024255338399066843
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.2082493691338505
    stderr: 0.023381515677839356
    samples: 301
  Z_s0_s0:
    mean: 2.0001089265290566
    stderr: 0.017432122877785127
    samples: 301
  Z_s0_s1:
    mean: 1.2081404426047966
    stderr: 0.011607300135938713
    samples: 301
  Z_s1:
    mean: 5.096990132394508
    stderr: 0.0438843117183498
    samples: 301
  Z_s1_s0:
    mean: 3.2998462835325024
    stderr: 0.03170352126681771
    samples: 301
  Z_s1_s1:
    mean: 1.797143848862002
    stderr: 0.03345615300922692
    samples: 301
  Z_sliding:
    mean: 0.9486644518272423
    stderr: 0.009334761463435818
    samples: 301
  Z_sticking:
    mean: 2.7657674418604636
    stderr: 0.031507037961347954
    samples: 301
  Z_within_gap_min:
    mean: 5.007747508305649
    stderr: 0.01350449137331927
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 928.6079734219269
    stderr: 6.063834599766717
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.714431893687708
    stderr: 0.024255338399066843
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.2082493691338505
    stderr: 0.023381515677839356
    samples: 301
  Z_s0_s0:
    mean: 2.0001089265290566
    stderr: 0.017432122877785127
    samples: 301
  Z_s0_s1:
    mean: 1.2081404426047966
    stderr: 0.011607300135938713
    samples: 301
  Z_s1:
    mean: 5.096990132394508
    stderr: 0.0438843117183498
    samples: 301
  Z_s1_s0:
    mean: 3.2998462835325024
    stderr: 0.03170352126681771
    samples: 301
  Z_s1_s1:
    mean: 1.797143848862002
    stderr: 0.03345615300922692
    samples: 301
  Z_sliding:
    mean: 0.9486644518272423
    stderr: 0.009334761463435818
    samples: 301
  Z_sticking:
    mean: 2.7657674418604636
    stderr: 0.031507037961347954
    samples: 301
  Z_within_gap_min:
    mean: 5.007747508305649
    stderr: 0.01350449137331927
    samples: 301
  Z_without_rattlers:
    mean: 4.065476147341167
    stderr: 0.019570696052938413
    samples: 301
  contacts:
    mean: 928.6079734219269
    stderr: 6.063834599766717
    samples: 301
  rattler_fraction:
    mean: 0.11160797342192687
    stderr: 0.00270146903331211
    samples: 301
force_distribution:
  contacts:
    mean: 930.4262295081967
    stderr: 6.0130514243604205
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2561975317354411
    stderr: 0.003711120248358041
    samples: 61
  fraction_sticking:
    mean: 0.7438024682645591
    stderr: 0.0037111202483580416
    samples: 61
  mean_normal_force:
    mean: 3174.400428729135
    stderr: 299.4703682473019
    samples: 61
  mean_tangential_force:
    mean: 807.7438363214035
    stderr: 65.42514459910075
    samples: 61
  outside_fraction:
    mean: 0.0010220167702506974
    stderr: 0.00023341234093718835
    samples: 61
  tangential_outside_fraction:
    mean: 0.00047902914341771755
    stderr: 0.00010712355076390158
    samples: 61
  theta_second_moment:
    mean: 1.7994033684050867
    stderr: 0.016285492339364032
    samples: 61
  theta_second_moment_run: 2.352062856698232
  underflow_fraction:
    mean: 0.00039518823028605415
    stderr: 8.128571233613693e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 930.4262295081967
    stderr: 6.0130514243604205
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2561975317354411
    stderr: 0.003711120248358041
    samples: 61
  fraction_sticking:
    mean: 0.7438024682645591
    stderr: 0.0037111202483580416
    samples: 61
  mean_normal_force:
    mean: 3174.4522264202956
    stderr: 299.46960494325003
    samples: 61
  mean_tangential_force:
    mean: 807.7438363214035
    stderr: 65.42514459910075
    samples: 61
  outside_fraction:
    mean: 0.0006268285399646433
    stderr: 0.00019874442746983104
    samples: 61
  tangential_outside_fraction:
    mean: 0.00047902914341771755
    stderr: 0.00010712355076390158
    samples: 61
  theta_second_moment:
    mean: 1.799407821292258
    stderr: 0.016281212821880164
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1253.049180327869
    stderr: 4.987646415784271
    samples: 61
  fraction_frictionless:
    mean: 0.2576265232749693
    stderr: 0.0035270570237025695
    samples: 61
  fraction_sliding:
    mean: 0.18986999552823364
    stderr: 0.002110997827556043
    samples: 61
  fraction_sticking:
    mean: 0.5525034811967973
    stderr: 0.004618031200067137
    samples: 61
  mean_normal_force:
    mean: 2389.6311731434666
    stderr: 210.42880845203604
    samples: 61
  mean_tangential_force:
    mean: 607.8549661648033
    stderr: 52.07863161484129
    samples: 61
  outside_fraction:
    mean: 0.15047711043708212
    stderr: 0.0026643487801257817
    samples: 61
  tangential_outside_fraction:
    mean: 0.003784964543121541
    stderr: 0.0003586347206794432
    samples: 61
  theta_second_moment:
    mean: 2.4284238863861085
    stderr: 0.0311528818486736
    samples: 61
  theta_second_moment_run: 3.1681234147410007
  underflow_fraction:
    mean: 0.14603749651678957
    stderr: 0.0022651106906302356
    samples: 61
mobilization:
  contacts:
    mean: 930.4262295081967
    stderr: 6.0130514243604205
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.2561975317354411
    stderr: 0.003711120248358041
    samples: 61
  sliding_fraction:
    mean: 0.2561975317354411
    stderr: 0.003711120248358041
    samples: 61
  sticking_fraction:
    mean: 0.7438024682645591
    stderr: 0.0037111202483580416
    samples: 61
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 5.11229e-05)
  contact_stiffness: 1.0e+07
  contact_time: 0.000101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 0.000121802 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 523 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.00098e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.01663e-05"
  timestep_changes: 0 changes
  timestep_limit: 1.01663e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: -22.229195286527645
    stderr: 54.97320752817815
    samples: 301
  N2:
    mean: -233.28655626592243
    stderr: 25.60734630745569
    samples: 301
  eta_s:
    mean: 770.5670391173994
    stderr: 63.30043749631215
    samples: 301
  eta_s_contact:
    mean: 763.8740723745209
    stderr: 63.30508268112744
    samples: 301
  eta_s_kinetic:
    mean: -0.0023778291542624523
    stderr: 0.0002550506504563031
    samples: 301
  eta_s_lubrication:
    mean: 4.257844572033035
    stderr: 0.05119903763479598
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
    mean: 0.0018323746906718486
    stderr: 0.00015141797842356387
    samples: 301
  mean_overlap:
    mean: 0.0003172473305344198
    stderr: 2.6614545283218138e-05
    samples: 301
  particle_pressure:
    mean: 1757.5425894672946
    stderr: 156.97469900839423
    samples: 301
  shear_stress:
    mean: 770.5670391173994
    stderr: 63.30043749631215
    samples: 301
  stress_contact:
    xx:
      mean: -1849.7000347504086
      stderr: 162.95685328894305
      samples: 301
    xy:
      mean: 763.8740723745209
      stderr: 63.30508268112744
      samples: 301
    xz:
      mean: 6.856320736795636
      stderr: 12.706343572599378
      samples: 301
    yy:
      mean: -1828.12602235496
      stderr: 144.03196434600832
      samples: 301
    yz:
      mean: -6.845578177376957
      stderr: 11.843362595930243
      samples: 301
    zz:
      mean: -1594.9066872062986
      stderr: 149.8729930687636
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.025759900056483626
      stderr: 0.000998088226313526
      samples: 301
    xy:
      mean: -0.0023778291542624523
      stderr: 0.0002550506504563031
      samples: 301
    xz:
      mean: -0.00010707366838988255
      stderr: 0.00014837225329237535
      samples: 301
    yy:
      mean: -0.02498374355539735
      stderr: 0.0013218683085642318
      samples: 301
    yz:
      mean: 9.651394774099978e-05
      stderr: 0.00016433999862701997
      samples: 301
    zz:
      mean: -0.020928337514494372
      stderr: 0.0009030207784020802
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.39844376315543273
      stderr: 0.11143759782734439
      samples: 301
    xy:
      mean: 4.257844572033035
      stderr: 0.05119903763479598
      samples: 301
    xz:
      mean: 0.0415822087586788
      stderr: 0.047450688421287954
      samples: 301
    yy:
      mean: 0.25596297142131963
      stderr: 0.10954246942315636
      samples: 301
    yz:
      mean: 0.0655995491645904
      stderr: 0.04740852391299344
      samples: 301
    zz:
      mean: 0.3191286826413251
      stderr: 0.08776038410433597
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
      mean: -1850.12423841362
      stderr: 162.97943752276896
      samples: 301
    xy:
      mean: 770.5670391173994
      stderr: 63.30043749631215
      samples: 301
    xz:
      mean: 6.8977958718859345
      stderr: 12.691126336064823
      samples: 301
    yy:
      mean: -1827.8950431270925
      stderr: 144.0457878207032
      samples: 301
    yz:
      mean: -6.779882114264624
      stderr: 11.83888848278636
      samples: 301
    zz:
      mean: -1594.608486861171
      stderr: 149.90093276949972
      samples: 301
run:
  dt: 1.0166329504840938e-05
  events: 301
  final_strain: 7.000005847899218
  output: /work/runs/hs-work/knobs/point-0005.h5
  particle_steps_per_second: 1928421.9147823888
  particles: 500
  seed: 1
  status: complete
  steps: 688548
  wall_seconds: 178.526284814

