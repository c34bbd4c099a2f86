coordination:
  Z:
    mean: 5.058830564784054
    stderr: 0.021326709604542277
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.455467204037539
    stderr: 0.020594434878259103
    samples: 301
  Z_s0_s0:
    mean: 2.842909790679521
    stderr: 0.016028467496300616
    samples: 301
  Z_s0_s1:
    mean: 1.6125574133580236
    stderr: 0.012239892244533045
    samples: 301
  Z_s1:
    mean: 6.706823027718552
    stderr: 0.029136136382820636
    samples: 301
  Z_s1_s0:
    mean: 4.404447860365945
    stderr: 0.03343134747387387
    samples: 301
  Z_s1_s1:
    mean: 2.3023751673526083
    stderr: 0.02051544652165408
    samples: 301
  Z_sliding:
    mean: 5.058790697674419
    stderr: 0.02132704743992863
    samples: 301
  Z_sticking:
    mean: 3.9867109634551495e-05
    stderr: 2.294043388921205e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.58928903654485
    stderr: 0.013805528204043543
    samples: 301
  Z_without_rattlers:
    mean: 3.1637308883606434
    stderr: 0.2461140107233246
    samples: 301
  contacts:
    mean: 1264.7076411960134
    stderr: 5.331677401135563
    samples: 301
  rattler_fraction:
    mean: 0.5446378737541528
    stderr: 0.03685504492293912
    samples: 301
coordination_frictional:
  Z:
    mean: 5.058830564784054
    stderr: 0.021326709604542277
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.455467204037539
    stderr: 0.020594434878259103
    samples: 301
  Z_s0_s0:
    mean: 2.842909790679521
    stderr: 0.016028467496300616
    samples: 301
  Z_s0_s1:
    mean: 1.6125574133580236
    stderr: 0.012239892244533045
    samples: 301
  Z_s1:
    mean: 6.706823027718552
    stderr: 0.029136136382820636
    samples: 301
  Z_s1_s0:
    mean: 4.404447860365945
    stderr: 0.03343134747387387
    samples: 301
  Z_s1_s1:
    mean: 2.3023751673526083
    stderr: 0.02051544652165408
    samples: 301
  Z_sliding:
    mean: 5.058790697674419
    stderr: 0.02132704743992863
    samples: 301
  Z_sticking:
    mean: 3.9867109634551495e-05
    stderr: 2.294043388921205e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.58928903654485
    stderr: 0.013805528204043543
    samples: 301
  Z_without_rattlers:
    mean: 5.266081872071307
    stderr: 0.017784671685830426
    samples: 301
  contacts:
    mean: 1264.7076411960134
    stderr: 5.331677401135563
    samples: 301
  rattler_fraction:
    mean: 0.04722259136212627
    stderr: 0.0012293356224065944
    samples: 301
force_distribution:
  contacts:
    mean: 1260.295081967213
    stderr: 5.874569825539052
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999740609435668
    stderr: 1.8188216658318103e-05
    samples: 61
  fraction_sticking:
    mean: 2.593905643316714e-05
    stderr: 1.818821665831804e-05
    samples: 61
  mean_normal_force:
    mean: 2730.937217952961
    stderr: 138.85284713754288
    samples: 61
  mean_tangential_force:
    mean: 0.27304307894990343
    stderr: 0.013879651724636358
    samples: 61
  outside_fraction:
    mean: 0.0011527988150463059
    stderr: 0.00013065920433127763
    samples: 61
  tangential_outside_fraction:
    mean: 9.113395369008407e-05
    stderr: 3.771447339684061e-05
    samples: 61
  theta_second_moment:
    mean: 1.6004384638201024
    stderr: 0.005923296466781506
    samples: 61
  theta_second_moment_run: 1.8470080189962335
  underflow_fraction:
    mean: 0.0010616648613562222
    stderr: 0.00012302865137783306
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1260.295081967213
    stderr: 5.874569825539052
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999740609435668
    stderr: 1.8188216658318103e-05
    samples: 61
  fraction_sticking:
    mean: 2.593905643316714e-05
    stderr: 1.818821665831804e-05
    samples: 61
  mean_normal_force:
    mean: 2730.4321192494326
    stderr: 138.7965078607076
    samples: 61
  mean_tangential_force:
    mean: 0.27304307894990343
    stderr: 0.013879651724636358
    samples: 61
  outside_fraction:
    mean: 9.113395369008407e-05
    stderr: 3.771447339684061e-05
    samples: 61
  tangential_outside_fraction:
    mean: 9.113395369008407e-05
    stderr: 3.771447339684061e-05
    samples: 61
  theta_second_moment:
    mean: 1.6003705490789686
    stderr: 0.005425172966758494
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1396.1639344262296
    stderr: 3.592507406920798
    samples: 61
  fraction_frictionless:
    mean: 0.09754825575803336
    stderr: 0.0022878041148552204
    samples: 61
  fraction_sliding:
    mean: 0.9024280536899425
    stderr: 0.0022859868034434913
    samples: 61
  fraction_sticking:
    mean: 2.3690552023840296e-05
    stderr: 1.6611785187721066e-05
    samples: 61
  mean_normal_force:
    mean: 2478.926405787389
    stderr: 131.40545172021172
    samples: 61
  mean_tangential_force:
    mean: 0.24790826717416986
    stderr: 0.01313242603430748
    samples: 61
  outside_fraction:
    mean: 0.06456735919291025
    stderr: 0.0017779707999423001
    samples: 61
  tangential_outside_fraction:
    mean: 0.00035209060641361534
    stderr: 7.050990789129301e-05
    samples: 61
  theta_second_moment:
    mean: 1.7783949270517678
    stderr: 0.008488441897684992
    samples: 61
  theta_second_moment_run: 2.0494282596155524
  underflow_fraction:
    mean: 0.0641923943862266
    stderr: 0.0017660051043915256
    samples: 61
mobilization:
  contacts:
    mean: 1260.295081967213
    stderr: 5.874569825539052
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999740609435668
    stderr: 1.8188216658318103e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999740609435668
    stderr: 1.8188216658318103e-05
    samples: 61
  sticking_fraction:
    mean: 2.593905643316714e-05
    stderr: 1.818821665831804e-05
    samples: 61
physics:
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 4.43157e-06)
  contact_stiffness: 1.0e+07
  contact_time: 0.000101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 1.31274e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 883 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00997097 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "6.56372e-06"
  timestep_changes: 0 changes
  timestep_limit: 6.56372e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.63"
rheology:
  N1:
    mean: -17.280470820990267
    stderr: 11.56472076200416
    samples: 301
  N2:
    mean: -85.60130808968066
    stderr: 10.498305565676855
    samples: 301
  eta_s:
    mean: 532.5080597385121
    stderr: 22.117221209944805
    samples: 301
  eta_s_contact:
    mean: 518.1813751917
    stderr: 22.188931249916614
    samples: 301
  eta_s_kinetic:
    mean: -0.004663804001354103
    stderr: 0.00039450496131565447
    samples: 301
  eta_s_lubrication:
    mean: 11.756348350813445
    stderr: 0.24472153747160497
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
    mean: 0.0014255707943714687
    stderr: 6.641225973410038e-05
    samples: 301
  mean_overlap:
    mean: 0.0002797382860566831
    stderr: 1.2949304591761863e-05
    samples: 301
  particle_pressure:
    mean: 2274.947105782297
    stderr: 114.66281553858337
    samples: 301
  shear_stress:
    mean: 532.5080597385121
    stderr: 22.117221209944805
    samples: 301
  stress_contact:
    xx:
      mean: -2313.7179207503855
      stderr: 117.18705415474257
      samples: 301
    xy:
      mean: 518.1813751917
      stderr: 22.188931249916614
      samples: 301
    xz:
      mean: 13.736283430517368
      stderr: 7.2999965991822435
      samples: 301
    yy:
      mean: -2297.756919417648
      stderr: 114.35814566165166
      samples: 301
    yz:
      mean: -6.34741786938824
      stderr: 7.627902637252726
      samples: 301
    zz:
      mean: -2212.6569372223516
      stderr: 112.9187568798924
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.054161010269549115
      stderr: 0.0019711755086309238
      samples: 301
    xy:
      mean: -0.004663804001354103
      stderr: 0.00039450496131565447
      samples: 301
    xz:
      mean: 0.0005296784170132076
      stderr: 0.00034667358764562187
      samples: 301
    yy:
      mean: -0.051987755714497666
      stderr: 0.002092087852150317
      samples: 301
    yz:
      mean: 0.00023276795263968783
      stderr: 0.00027786387988974515
      samples: 301
    zz:
      mean: -0.04811014138930309
      stderr: 0.0018764514785388042
      samples: 301
  stress_lubrication:
    xx:
      mean: -1.2291072655302928
      stderr: 0.47614037604711795
      samples: 301
    xy:
      mean: 11.756348350813445
      stderr: 0.24472153747160497
      samples: 301
    xz:
      mean: -0.15124121926261933
      stderr: 0.22169135753526045
      samples: 301
    yy:
      mean: 0.08818896816777826
      stderr: 0.5100340169736394
      samples: 301
    yz:
      mean: -0.12909206731400388
      stderr: 0.21970226413115537
      samples: 301
    zz:
      mean: 0.585637248225606
      stderr: 0.45825770343392713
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
      mean: -2315.0011890261835
      stderr: 117.21913163219548
      samples: 301
    xy:
      mean: 532.5080597385121
      stderr: 22.117221209944805
      samples: 301
    xz:
      mean: 13.585571889671762
      stderr: 7.316326155463637
      samples: 301
    yy:
      mean: -2297.7207182051916
      stderr: 114.42868688666817
      samples: 301
    yz:
      mean: -6.47627716874961
      stderr: 7.612383340644443
      samples: 301
    zz:
      mean: -2212.119410115513
      stderr: 112.96311352806468
      samples: 301
run:
  dt: 6.563716828730398e-06
  events: 301
  final_strain: 7.000000522619279
  output: /work/runs/hs-work/knobs/point-0000.h5
  particle_steps_per_second: 1512291.0461348474
  particles: 500
  seed: 1
  status: complete
  steps: 1066469
  wall_seconds: 352.600447753

