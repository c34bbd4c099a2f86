coordination:
  Z:
    mean: 2.561421926910299
    stderr: 0.01700963592787368
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.21584699453552
    stderr: 0.01636008811853946
    samples: 301
  Z_s0_s0:
    mean: 1.391899497122523
    stderr: 0.013556613406878443
    samples: 301
  Z_s0_s1:
    mean: 0.8239474974129952
    stderr: 0.008927056528584592
    samples: 301
  Z_s1:
    mean: 3.5053056974264885
    stderr: 0.029452860593846605
    samples: 301
  Z_s1_s0:
    mean: 2.250483463083254
    stderr: 0.02438285589150718
    samples: 301
  Z_s1_s1:
    mean: 1.2548222343432343
    stderr: 0.019832005150745197
    samples: 301
  Z_sliding:
    mean: 0.3775548172757477
    stderr: 0.008033224112255393
    samples: 301
  Z_sticking:
    mean: 2.1838671096345514
    stderr: 0.018230858525805145
    samples: 301
  Z_within_gap_min:
    mean: 3.389794019933556
    stderr: 0.016521545331836696
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 640.3554817275748
    stderr: 4.252408981968423
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.561421926910299
    stderr: 0.01700963592787368
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.21584699453552
    stderr: 0.01636008811853946
    samples: 301
  Z_s0_s0:
    mean: 1.391899497122523
    stderr: 0.013556613406878443
    samples: 301
  Z_s0_s1:
    mean: 0.8239474974129952
    stderr: 0.008927056528584592
    samples: 301
  Z_s1:
    mean: 3.5053056974264885
    stderr: 0.029452860593846605
    samples: 301
  Z_s1_s0:
    mean: 2.250483463083254
    stderr: 0.02438285589150718
    samples: 301
  Z_s1_s1:
    mean: 1.2548222343432343
    stderr: 0.019832005150745197
    samples: 301
  Z_sliding:
    mean: 0.3775548172757477
    stderr: 0.008033224112255393
    samples: 301
  Z_sticking:
    mean: 2.1838671096345514
    stderr: 0.018230858525805145
    samples: 301
  Z_within_gap_min:
    mean: 3.389794019933556
    stderr: 0.016521545331836696
    samples: 301
  Z_without_rattlers:
    mean: 3.0965057561246203
    stderr: 0.014914933050588776
    samples: 301
  contacts:
    mean: 640.3554817275748
    stderr: 4.252408981968423
    samples: 301
  rattler_fraction:
    mean: 0.2639867109634551
    stderr: 0.004195155970920088
    samples: 301
force_distribution:
  contacts:
    mean: 639.6065573770492
    stderr: 3.7116832808373474
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.14732372908182725
    stderr: 0.0027873986267368572
    samples: 61
  fraction_sticking:
    mean: 0.8526762709181726
    stderr: 0.0027873986267368577
    samples: 61
  mean_normal_force:
    mean: 203.8596573798796
    stderr: 6.46203864865734
    samples: 61
  mean_tangential_force:
    mean: 76.17327514999032
    stderr: 2.1009906508929785
    samples: 61
  outside_fraction:
    mean: 0.0019831238251386
    stderr: 0.00031940697043294055
    samples: 61
  tangential_outside_fraction:
    mean: 0.0009403390919188072
    stderr: 0.00023627210175857654
    samples: 61
  theta_second_moment:
    mean: 1.8162906480459091
    stderr: 0.011788751775907325
    samples: 61
  theta_second_moment_run: 1.9077596311217355
  underflow_fraction:
    mean: 0.0008946328106292292
    stderr: 0.000183899087044027
    samples: 61
force_distribution_contact:
  contacts:
    mean: 639.6065573770492
    stderr: 3.7116832808373474
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.14732372908182725
    stderr: 0.0027873986267368572
    samples: 61
  fraction_sticking:
    mean: 0.8526762709181726
    stderr: 0.0027873986267368577
    samples: 61
  mean_normal_force:
    mean: 203.85931931928025
    stderr: 6.459782591573936
    samples: 61
  mean_tangential_force:
    mean: 76.17327514999032
    stderr: 2.1009906508929785
    samples: 61
  outside_fraction:
    mean: 0.0010640960106061703
    stderr: 0.00022013758687791063
    samples: 61
  tangential_outside_fraction:
    mean: 0.0009403390919188072
    stderr: 0.00023627210175857654
    samples: 61
  theta_second_moment:
    mean: 1.8162385691870353
    stderr: 0.011771502670500714
    samples: 61
  theta_second_moment_run: 1.9075352216471742
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 848.1639344262295
    stderr: 3.4272271874259457
    samples: 61
  fraction_frictionless:
    mean: 0.24589786828542753
    stderr: 0.0030362011033590194
    samples: 61
  fraction_sliding:
    mean: 0.11096281978744027
    stderr: 0.0020228904114145217
    samples: 61
  fraction_sticking:
    mean: 0.6431393119271321
    stderr: 0.003875955998794851
    samples: 61
  mean_normal_force:
    mean: 154.19075388161568
    stderr: 5.165737618687712
    samples: 61
  mean_tangential_force:
    mean: 57.562823855269265
    stderr: 1.6924303153543618
    samples: 61
  outside_fraction:
    mean: 0.1570515005774536
    stderr: 0.0027744112109228856
    samples: 61
  tangential_outside_fraction:
    mean: 0.004206075834249638
    stderr: 0.0004933249975041977
    samples: 61
  theta_second_moment:
    mean: 2.4261986140507505
    stderr: 0.020503969807663648
    samples: 61
  theta_second_moment_run: 2.5429360173305198
  underflow_fraction:
    mean: 0.1520761038899183
    stderr: 0.002591502086676895
    samples: 61
mobilization:
  contacts:
    mean: 639.6065573770492
    stderr: 3.7116832808373474
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.14732372908182725
    stderr: 0.0027873986267368572
    samples: 61
  sliding_fraction:
    mean: 0.14732372908182725
    stderr: 0.0027873986267368572
    samples: 61
  sticking_fraction:
    mean: 0.8526762709181726
    stderr: 0.0027873986267368577
    samples: 61
physics:
  box: 9.159 x 9.159 x 9.159 (Lees-Edwards offset 6.69404e-05)
  contact_stiffness: 1467571.4014199676
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.46757e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000229908 d_s (2.29908 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 306 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.11084e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.5"
rheology:
  N1:
    mean: -5.379729803935514
    stderr: 2.441264118084641
    samples: 301
  N2:
    mean: -18.750198988039283
    stderr: 2.287393858207609
    samples: 301
  eta_s:
    mean: 52.18618980332583
    stderr: 1.5756846782724165
    samples: 301
  eta_s_contact:
    mean: 46.6165274968031
    stderr: 1.5872527022849199
    samples: 301
  eta_s_kinetic:
    mean: 0.0007158165304801392
    stderr: 6.503454249043444e-05
    samples: 301
  eta_s_lubrication:
    mean: 3.3189464899922285
    stderr: 0.03580300639274684
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.2499999999999998
    stderr: 1.2819751242557092e-16
    samples: 301
  max_overlap:
    mean: 0.0008142376784838583
    stderr: 3.827578825601808e-05
    samples: 301
  mean_overlap:
    mean: 0.00013926763850784392
    stderr: 4.940837031215716e-06
    samples: 301
  particle_pressure:
    mean: 66.94540911096958
    stderr: 2.7511025629934633
    samples: 301
  shear_stress:
    mean: 52.18618980332583
    stderr: 1.5756846782724165
    samples: 301
  stress_contact:
    xx:
      mean: -76.23024471786763
      stderr: 3.128284800479018
      samples: 301
    xy:
      mean: 46.6165274968031
      stderr: 1.5872527022849199
      samples: 301
    xz:
      mean: -0.5706090023236613
      stderr: 0.8162243941842171
      samples: 301
    yy:
      mean: -71.67805467831109
      stderr: 2.868864295843858
      samples: 301
    yz:
      mean: 0.14041506836296996
      stderr: 0.8588378742312428
      samples: 301
    zz:
      mean: -52.95120780531484
      stderr: 2.458084639772837
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.006805601284909978
      stderr: 0.0001857158655283268
      samples: 301
    xy:
      mean: 0.0007158165304801392
      stderr: 6.503454249043444e-05
      samples: 301
    xz:
      mean: 9.259954334028391e-05
      stderr: 5.799457891438574e-05
      samples: 301
    yy:
      mean: -0.00691357422344707
      stderr: 0.00020343431728737376
      samples: 301
    yz:
      mean: -4.67942544960241e-05
      stderr: 5.913807354408566e-05
      samples: 301
    zz:
      mean: -0.0047621531742502885
      stderr: 0.00025118517051347743
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.54491165712049
      stderr: 0.05349935982653505
      samples: 301
    xy:
      mean: 3.3189464899922285
      stderr: 0.03580300639274684
      samples: 301
    xz:
      mean: -0.03850913711034891
      stderr: 0.030078197901565056
      samples: 301
    yy:
      mean: 0.2827360801970094
      stderr: 0.06507620000008997
      samples: 301
    yz:
      mean: 0.0346208144693095
      stderr: 0.03767028220117411
      samples: 301
    zz:
      mean: 0.30393677419085524
      stderr: 0.05773757897797013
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
      mean: 1.2499999999999998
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
      mean: -76.78196197627302
      stderr: 3.1269460628415944
      samples: 301
    xy:
      mean: 52.18618980332583
      stderr: 1.5756846782724165
      samples: 301
    xz:
      mean: -0.6090255398906705
      stderr: 0.8190564711581104
      samples: 301
    yy:
      mean: -71.40223217233755
      stderr: 2.8800936288426042
      samples: 301
    yz:
      mean: 0.17498908857778336
      stderr: 0.8612073742184837
      samples: 301
    zz:
      mean: -52.652033184298205
      stderr: 2.4639411872342984
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0035.h5
  particle_steps_per_second: 2560195.7525260323
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 64.068538446

