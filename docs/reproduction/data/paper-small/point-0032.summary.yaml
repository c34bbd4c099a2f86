coordination:
  Z:
    mean: 3.616039867109635
    stderr: 0.018673869099469262
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1304939818092694
    stderr: 0.01697070955960321
    samples: 301
  Z_s0_s0:
    mean: 1.9384928199262914
    stderr: 0.016248854843851503
    samples: 301
  Z_s0_s1:
    mean: 1.1920011618829764
    stderr: 0.01088404644526395
    samples: 301
  Z_s1:
    mean: 4.942232359795704
    stderr: 0.02889191881956995
    samples: 301
  Z_s1_s0:
    mean: 3.255764367531117
    stderr: 0.029728067156467215
    samples: 301
  Z_s1_s1:
    mean: 1.6864679922645898
    stderr: 0.0299455193005022
    samples: 301
  Z_sliding:
    mean: 0.8879999999999997
    stderr: 0.007062861248036025
    samples: 301
  Z_sticking:
    mean: 2.728039867109635
    stderr: 0.023324371295265628
    samples: 301
  Z_within_gap_min:
    mean: 4.5517475083056445
    stderr: 0.010328517967415676
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 904.0099667774086
    stderr: 4.668467274867316
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.616039867109635
    stderr: 0.018673869099469262
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1304939818092694
    stderr: 0.01697070955960321
    samples: 301
  Z_s0_s0:
    mean: 1.9384928199262914
    stderr: 0.016248854843851503
    samples: 301
  Z_s0_s1:
    mean: 1.1920011618829764
    stderr: 0.01088404644526395
    samples: 301
  Z_s1:
    mean: 4.942232359795704
    stderr: 0.02889191881956995
    samples: 301
  Z_s1_s0:
    mean: 3.255764367531117
    stderr: 0.029728067156467215
    samples: 301
  Z_s1_s1:
    mean: 1.6864679922645898
    stderr: 0.0299455193005022
    samples: 301
  Z_sliding:
    mean: 0.8879999999999997
    stderr: 0.007062861248036025
    samples: 301
  Z_sticking:
    mean: 2.728039867109635
    stderr: 0.023324371295265628
    samples: 301
  Z_within_gap_min:
    mean: 4.5517475083056445
    stderr: 0.010328517967415676
    samples: 301
  Z_without_rattlers:
    mean: 4.038599354357849
    stderr: 0.01584786656460249
    samples: 301
  contacts:
    mean: 904.0099667774086
    stderr: 4.668467274867316
    samples: 301
  rattler_fraction:
    mean: 0.12891694352159463
    stderr: 0.0024249845701498005
    samples: 301
force_distribution:
  contacts:
    mean: 902.1639344262295
    stderr: 5.454208658394003
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.24561013255062897
    stderr: 0.0030155543303420343
    samples: 61
  fraction_sticking:
    mean: 0.7543898674493709
    stderr: 0.0030155543303420356
    samples: 61
  mean_normal_force:
    mean: 5331.937235857561
    stderr: 534.5467082320597
    samples: 61
  mean_tangential_force:
    mean: 1338.7397335101575
    stderr: 128.3676568524545
    samples: 61
  outside_fraction:
    mean: 0.0013254817199514848
    stderr: 0.00021560031057245876
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005847479258498761
    stderr: 0.0001378869919980494
    samples: 61
  theta_second_moment:
    mean: 1.7837812886638889
    stderr: 0.012416892575672493
    samples: 61
  theta_second_moment_run: 2.568750094302639
  underflow_fraction:
    mean: 0.0004915331637802455
    stderr: 0.00010237310394217113
    samples: 61
force_distribution_contact:
  contacts:
    mean: 902.1639344262295
    stderr: 5.454208658394003
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.24561013255062897
    stderr: 0.0030155543303420343
    samples: 61
  fraction_sticking:
    mean: 0.7543898674493709
    stderr: 0.0030155543303420356
    samples: 61
  mean_normal_force:
    mean: 5332.409429443558
    stderr: 534.6329269804493
    samples: 61
  mean_tangential_force:
    mean: 1338.7397335101575
    stderr: 128.3676568524545
    samples: 61
  outside_fraction:
    mean: 0.0008339485561712396
    stderr: 0.00018008395141938746
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005847479258498761
    stderr: 0.0001378869919980494
    samples: 61
  theta_second_moment:
    mean: 1.783701040444629
    stderr: 0.012416872983154793
    samples: 61
  theta_second_moment_run: 2.5686318912831965
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1139.1147540983607
    stderr: 3.043789657410313
    samples: 61
  fraction_frictionless:
    mean: 0.20808471331568185
    stderr: 0.0036264232513629076
    samples: 61
  fraction_sliding:
    mean: 0.19429071011924492
    stderr: 0.002190950085289617
    samples: 61
  fraction_sticking:
    mean: 0.5976245765650731
    stderr: 0.0037926918771218707
    samples: 61
  mean_normal_force:
    mean: 4272.144008515555
    stderr: 448.4289869158328
    samples: 61
  mean_tangential_force:
    mean: 1072.2914882839998
    stderr: 107.75036757425207
    samples: 61
  outside_fraction:
    mean: 0.12223936206989659
    stderr: 0.002523334080764369
    samples: 61
  tangential_outside_fraction:
    mean: 0.0030513179894221336
    stderr: 0.0003544779392765571
    samples: 61
  theta_second_moment:
    mean: 2.2562088624554475
    stderr: 0.019504397659372178
    samples: 61
  theta_second_moment_run: 3.244184834021139
  underflow_fraction:
    mean: 0.11931467817334857
    stderr: 0.0024165095735641465
    samples: 61
mobilization:
  contacts:
    mean: 902.1639344262295
    stderr: 5.454208658394003
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.24561013255062897
    stderr: 0.0030155543303420343
    samples: 61
  sliding_fraction:
    mean: 0.24561013255062897
    stderr: 0.0030155543303420343
    samples: 61
  sticking_fraction:
    mean: 0.7543898674493709
    stderr: 0.0030155543303420356
    samples: 61
physics:
  box: 8.7169 x 8.7169 x 8.7169 (Lees-Edwards offset 1.10532e-05)
  contact_stiffness: 44433561.72396079
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.44336e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000105346 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 538 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.96257e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.58"
rheology:
  N1:
    mean: -5.294152792633443
    stderr: 33.2730479811379
    samples: 301
  N2:
    mean: -454.2921775995455
    stderr: 46.322114950130796
    samples: 301
  eta_s:
    mean: 1220.2985779438498
    stderr: 99.91869975072403
    samples: 301
  eta_s_contact:
    mean: 1212.1181521594074
    stderr: 99.94810709767106
    samples: 301
  eta_s_kinetic:
    mean: -0.0033972011630965613
    stderr: 0.00032047946653467583
    samples: 301
  eta_s_lubrication:
    mean: 5.733822985606748
    stderr: 0.09975024133737019
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4499999999999926
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0006642224416929923
    stderr: 5.1917748655845e-05
    samples: 301
  mean_overlap:
    mean: 0.00011896195569024736
    stderr: 9.920203090899061e-06
    samples: 301
  particle_pressure:
    mean: 2860.4009250803874
    stderr: 252.88491388556918
    samples: 301
  shear_stress:
    mean: 1220.2985779438498
    stderr: 99.91869975072403
    samples: 301
  stress_contact:
    xx:
      mean: -3014.6083373146353
      stderr: 264.8756261490581
      samples: 301
    xy:
      mean: 1212.1181521594074
      stderr: 99.94810709767106
      samples: 301
    xz:
      mean: 32.23218368609515
      stderr: 12.82434781999578
      samples: 301
    yy:
      mean: -3010.3581782126403
      stderr: 266.8989740838702
      samples: 301
    yz:
      mean: -19.2076804777285
      stderr: 21.093795979746037
      samples: 301
    zz:
      mean: -2556.2832348186053
      stderr: 228.92112099563997
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.027906906567618264
      stderr: 0.0013322623526283036
      samples: 301
    xy:
      mean: -0.0033972011630965613
      stderr: 0.00032047946653467583
      samples: 301
    xz:
      mean: -0.0006394273356033082
      stderr: 0.0001920810820875332
      samples: 301
    yy:
      mean: -0.02855439284008348
      stderr: 0.0011079228552643941
      samples: 301
    yz:
      mean: -9.81850425623406e-05
      stderr: 0.00023296408619996207
      samples: 301
    zz:
      mean: -0.024260613495188956
      stderr: 0.0010112117627018712
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7248419207884159
      stderr: 0.16130156671128226
      samples: 301
    xy:
      mean: 5.733822985606748
      stderr: 0.09975024133737019
      samples: 301
    xz:
      mean: 0.1492984292483411
      stderr: 0.08734614128178546
      samples: 301
    yy:
      mean: 0.31979925612202764
      stderr: 0.16987713153154618
      samples: 301
    yz:
      mean: 0.021586898331493055
      stderr: 0.08974474025196987
      samples: 301
    zz:
      mean: 0.5327396822882714
      stderr: 0.1665831102399228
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
      mean: 1.4499999999999926
      stderr: 3.9741228851926985e-15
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
      mean: -3015.3610861419907
      stderr: 264.86219541618476
      samples: 301
    xy:
      mean: 1220.2985779438498
      stderr: 99.91869975072403
      samples: 301
    xz:
      mean: 32.380842688007874
      stderr: 12.84089899489469
      samples: 301
    yy:
      mean: -3010.066933349357
      stderr: 266.8997376912578
      samples: 301
    yz:
      mean: -19.18619176443955
      stderr: 21.088004158806683
      samples: 301
    zz:
      mean: -2555.7747557498114
      stderr: 228.88706051828734
      samples: 301
run:
  dt: 4.8229040090684806e-06
  events: 301
  final_strain: 7.000001267993571
  output: results/point-0032.h5
  particle_steps_per_second: 1701795.4763033672
  particles: 500
  seed: 1
  status: complete
  steps: 1404674
  wall_seconds: 412.70352976

