coordination:
  Z:
    mean: 3.2052225913621255
    stderr: 0.02615479928089262
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.7666702975509674
    stderr: 0.02564347974902095
    samples: 301
  Z_s0_s0:
    mean: 1.730061906577347
    stderr: 0.019118821882375982
    samples: 301
  Z_s0_s1:
    mean: 1.036608390973621
    stderr: 0.008915982389823975
    samples: 301
  Z_s1:
    mean: 4.403059453562752
    stderr: 0.03765718296555408
    samples: 301
  Z_s1_s0:
    mean: 2.8313333663906395
    stderr: 0.024352608616981894
    samples: 301
  Z_s1_s1:
    mean: 1.5717260871721124
    stderr: 0.0409096898254242
    samples: 301
  Z_sliding:
    mean: 0.8344584717607983
    stderr: 0.005086585726338231
    samples: 301
  Z_sticking:
    mean: 2.3707641196013296
    stderr: 0.028670062107869158
    samples: 301
  Z_within_gap_min:
    mean: 4.384053156146179
    stderr: 0.017751746312525723
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 801.3056478405316
    stderr: 6.538699820223151
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.2052225913621255
    stderr: 0.02615479928089262
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.7666702975509674
    stderr: 0.02564347974902095
    samples: 301
  Z_s0_s0:
    mean: 1.730061906577347
    stderr: 0.019118821882375982
    samples: 301
  Z_s0_s1:
    mean: 1.036608390973621
    stderr: 0.008915982389823975
    samples: 301
  Z_s1:
    mean: 4.403059453562752
    stderr: 0.03765718296555408
    samples: 301
  Z_s1_s0:
    mean: 2.8313333663906395
    stderr: 0.024352608616981894
    samples: 301
  Z_s1_s1:
    mean: 1.5717260871721124
    stderr: 0.0409096898254242
    samples: 301
  Z_sliding:
    mean: 0.8344584717607983
    stderr: 0.005086585726338231
    samples: 301
  Z_sticking:
    mean: 2.3707641196013296
    stderr: 0.028670062107869158
    samples: 301
  Z_within_gap_min:
    mean: 4.384053156146179
    stderr: 0.017751746312525723
    samples: 301
  Z_without_rattlers:
    mean: 3.7517361399255096
    stderr: 0.02079843306915618
    samples: 301
  contacts:
    mean: 801.3056478405316
    stderr: 6.538699820223151
    samples: 301
  rattler_fraction:
    mean: 0.18463787375415283
    stderr: 0.004353216563499445
    samples: 301
force_distribution:
  contacts:
    mean: 802.7868852459017
    stderr: 7.956733644644155
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.26244346942500396
    stderr: 0.0038886661398441283
    samples: 61
  fraction_sticking:
    mean: 0.7375565305749961
    stderr: 0.0038886661398441257
    samples: 61
  mean_normal_force:
    mean: 726.4235681262699
    stderr: 93.38326138137249
    samples: 61
  mean_tangential_force:
    mean: 184.01275847530863
    stderr: 22.772062718883646
    samples: 61
  outside_fraction:
    mean: 0.0014661245175132192
    stderr: 0.00021375214691496397
    samples: 61
  tangential_outside_fraction:
    mean: 0.00039131821161853014
    stderr: 0.00011878095697634811
    samples: 61
  theta_second_moment:
    mean: 1.7576683392941022
    stderr: 0.010292527152364856
    samples: 61
  theta_second_moment_run: 2.3129260935112987
  underflow_fraction:
    mean: 0.001105481709304944
    stderr: 0.00017151375013076643
    samples: 61
force_distribution_contact:
  contacts:
    mean: 802.7868852459017
    stderr: 7.956733644644155
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.26244346942500396
    stderr: 0.0038886661398441283
    samples: 61
  fraction_sticking:
    mean: 0.7375565305749961
    stderr: 0.0038886661398441257
    samples: 61
  mean_normal_force:
    mean: 726.401305718394
    stderr: 93.40751061386791
    samples: 61
  mean_tangential_force:
    mean: 184.01275847530863
    stderr: 22.772062718883646
    samples: 61
  outside_fraction:
    mean: 0.0003606428082082756
    stderr: 9.701995145672503e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.00039131821161853014
    stderr: 0.00011878095697634811
    samples: 61
  theta_second_moment:
    mean: 1.7574126827663092
    stderr: 0.010311614660615188
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1095.311475409836
    stderr: 4.7795739686466305
    samples: 61
  fraction_frictionless:
    mean: 0.2672409695026124
    stderr: 0.0032338125545901433
    samples: 61
  fraction_sliding:
    mean: 0.19198859050400108
    stderr: 0.0025290205345686553
    samples: 61
  fraction_sticking:
    mean: 0.5407704399933868
    stderr: 0.004026583639759209
    samples: 61
  mean_normal_force:
    mean: 539.8582973556923
    stderr: 42.64955001436804
    samples: 61
  mean_tangential_force:
    mean: 136.69231357027525
    stderr: 10.457920023954719
    samples: 61
  outside_fraction:
    mean: 0.15871451183819565
    stderr: 0.002654026430407073
    samples: 61
  tangential_outside_fraction:
    mean: 0.003481207835322689
    stderr: 0.0002953630149226161
    samples: 61
  theta_second_moment:
    mean: 2.4105158680012573
    stderr: 0.020326959988811386
    samples: 61
  theta_second_moment_run: 3.161020969213526
  underflow_fraction:
    mean: 0.15438987910526847
    stderr: 0.002478119781676843
    samples: 61
mobilization:
  contacts:
    mean: 802.7868852459017
    stderr: 7.956733644644155
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.26244346942500396
    stderr: 0.0038886661398441283
    samples: 61
  sliding_fraction:
    mean: 0.26244346942500396
    stderr: 0.0038886661398441283
    samples: 61
  sticking_fraction:
    mean: 0.7375565305749961
    stderr: 0.0038886661398441257
    samples: 61
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 5.11229e-05)
  contact_stiffness: 1.0e+07
  contact_time: 0.000101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.44444e-05 (viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 413 times so far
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
    mean: 9.448895643321336
    stderr: 6.923707332291988
    samples: 301
  N2:
    mean: -67.56270200722045
    stderr: 9.30032593191686
    samples: 301
  eta_s:
    mean: 168.2907163565685
    stderr: 14.809239960436194
    samples: 301
  eta_s_contact:
    mean: 162.64529901275085
    stderr: 14.812670021006603
    samples: 301
  eta_s_kinetic:
    mean: -0.0005996582066158596
    stderr: 0.00016553566396837303
    samples: 301
  eta_s_lubrication:
    mean: 3.208517002024245
    stderr: 0.06093522305068023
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
    mean: 0.0004015120769872954
    stderr: 3.705049325344243e-05
    samples: 301
  mean_overlap:
    mean: 7.228227749674872e-05
    stderr: 6.756206623379952e-06
    samples: 301
  particle_pressure:
    mean: 346.31328382680584
    stderr: 35.077209626427155
    samples: 301
  shear_stress:
    mean: 168.2907163565685
    stderr: 14.809239960436194
    samples: 301
  stress_contact:
    xx:
      mean: -361.88108724414525
      stderr: 37.25663719963051
      samples: 301
    xy:
      mean: 162.64529901275085
      stderr: 14.812670021006603
      samples: 301
    xz:
      mean: -1.734959627206537
      stderr: 3.182369304360805
      samples: 301
    yy:
      mean: -372.27554477234423
      stderr: 38.53463951603849
      samples: 301
    yz:
      mean: 1.0023341793917575
      stderr: 8.666610709635776
      samples: 301
    zz:
      mean: -304.6813482372044
      stderr: 29.675631751002406
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.016017829069850026
      stderr: 0.0009243777100160667
      samples: 301
    xy:
      mean: -0.0005996582066158596
      stderr: 0.00016553566396837303
      samples: 301
    xz:
      mean: -0.00010090809735707775
      stderr: 0.00021822024298729953
      samples: 301
    yy:
      mean: -0.015145117488649277
      stderr: 0.0007932922092053095
      samples: 301
    yz:
      mean: 0.0002530973596340294
      stderr: 0.00011453872485365646
      samples: 301
    zz:
      mean: -0.013230369569923644
      stderr: 0.0008217843494750758
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.637815660449964
      stderr: 0.1030067513200229
      samples: 301
    xy:
      mean: 3.208517002024245
      stderr: 0.06093522305068023
      samples: 301
    xz:
      mean: 0.0034385680866876106
      stderr: 0.07138224102670383
      samples: 301
    yy:
      mean: 0.3068735128467331
      stderr: 0.11385589282231352
      samples: 301
    yz:
      mean: -0.0679770274670999
      stderr: 0.06353408007076398
      samples: 301
    zz:
      mean: 0.273464237008558
      stderr: 0.09413268500651192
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
      mean: -362.53492073366493
      stderr: 37.27222372597933
      samples: 301
    xy:
      mean: 168.2907163565685
      stderr: 14.809239960436194
      samples: 301
    xz:
      mean: -1.7316219672172042
      stderr: 3.222141350034569
      samples: 301
    yy:
      mean: -371.9838163769862
      stderr: 38.54924757706088
      samples: 301
    yz:
      mean: 0.9346102492842936
      stderr: 8.66495951000832
      samples: 301
    zz:
      mean: -304.421114369766
      stderr: 29.658307475871702
      samples: 301
run:
  dt: 1.0166329504840938e-05
  events: 301
  final_strain: 7.000005847899218
  output: /work/runs/hs-work/knobs/point-0006.h5
  particle_steps_per_second: 3833340.826187743
  particles: 500
  seed: 1
  status: complete
  steps: 688548
  wall_seconds: 89.810433147

