coordination:
  Z:
    mean: 3.3409536423841057
    stderr: 0.03918323175552934
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.866644953497627
    stderr: 0.02764875516279582
    samples: 151
  Z_s0_s0:
    mean: 1.8120363333695222
    stderr: 0.024041445669873946
    samples: 151
  Z_s0_s1:
    mean: 1.054608620128108
    stderr: 0.017816886035550945
    samples: 151
  Z_s1:
    mean: 4.636453494118812
    stderr: 0.06534537895553665
    samples: 151
  Z_s1_s0:
    mean: 2.880498171394684
    stderr: 0.048664032007549735
    samples: 151
  Z_s1_s1:
    mean: 1.7559553227241276
    stderr: 0.02889475064053927
    samples: 151
  Z_sliding:
    mean: 0.2841854304635761
    stderr: 0.003693439568165726
    samples: 151
  Z_sticking:
    mean: 3.056768211920531
    stderr: 0.04183987602882152
    samples: 151
  Z_within_gap_min:
    mean: 4.213854304635762
    stderr: 0.01826897074416986
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 835.2384105960265
    stderr: 9.795807938882358
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.3409536423841057
    stderr: 0.03918323175552934
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.866644953497627
    stderr: 0.02764875516279582
    samples: 151
  Z_s0_s0:
    mean: 1.8120363333695222
    stderr: 0.024041445669873946
    samples: 151
  Z_s0_s1:
    mean: 1.054608620128108
    stderr: 0.017816886035550945
    samples: 151
  Z_s1:
    mean: 4.636453494118812
    stderr: 0.06534537895553665
    samples: 151
  Z_s1_s0:
    mean: 2.880498171394684
    stderr: 0.048664032007549735
    samples: 151
  Z_s1_s1:
    mean: 1.7559553227241276
    stderr: 0.02889475064053927
    samples: 151
  Z_sliding:
    mean: 0.2841854304635761
    stderr: 0.003693439568165726
    samples: 151
  Z_sticking:
    mean: 3.056768211920531
    stderr: 0.04183987602882152
    samples: 151
  Z_within_gap_min:
    mean: 4.213854304635762
    stderr: 0.01826897074416986
    samples: 151
  Z_without_rattlers:
    mean: 3.81324178361464
    stderr: 0.033480898653981454
    samples: 151
  contacts:
    mean: 835.2384105960265
    stderr: 9.795807938882358
    samples: 151
  rattler_fraction:
    mean: 0.15256953642384108
    stderr: 0.004227016819380072
    samples: 151
force_distribution:
  contacts:
    mean: 840.0645161290323
    stderr: 6.727720776536013
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.08259832779211937
    stderr: 0.0032938278142907243
    samples: 31
  fraction_sticking:
    mean: 0.9174016722078806
    stderr: 0.0032938278142907325
    samples: 31
  mean_normal_force:
    mean: 7829.345923860952
    stderr: 1016.4625647292887
    samples: 31
  mean_tangential_force:
    mean: 2523.7846922744307
    stderr: 330.57665352697103
    samples: 31
  outside_fraction:
    mean: 0.0008062740681350791
    stderr: 0.0001685330609632478
    samples: 31
  tangential_outside_fraction:
    mean: 0.0007774458031341876
    stderr: 0.00027279684055033757
    samples: 31
  theta_second_moment:
    mean: 1.7439551847605652
    stderr: 0.01219755995069919
    samples: 31
  theta_second_moment_run: 2.635001876837701
  underflow_fraction:
    mean: 0.0003418918048479135
    stderr: 0.00011334519127306835
    samples: 31
force_distribution_contact:
  contacts:
    mean: 840.0645161290323
    stderr: 6.727720776536013
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.08259832779211937
    stderr: 0.0032938278142907243
    samples: 31
  fraction_sticking:
    mean: 0.9174016722078806
    stderr: 0.0032938278142907325
    samples: 31
  mean_normal_force:
    mean: 7828.877404943008
    stderr: 1016.0918460314516
    samples: 31
  mean_tangential_force:
    mean: 2523.7846922744307
    stderr: 330.57665352697103
    samples: 31
  outside_fraction:
    mean: 0.0004643822632871657
    stderr: 0.00016168124894955268
    samples: 31
  tangential_outside_fraction:
    mean: 0.0007774458031341876
    stderr: 0.00027279684055033757
    samples: 31
  theta_second_moment:
    mean: 1.7438808983361305
    stderr: 0.012185169359449253
    samples: 31
  theta_second_moment_run: 2.634455293731557
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1055.1290322580646
    stderr: 5.412367458687002
    samples: 31
  fraction_frictionless:
    mean: 0.20402526848093377
    stderr: 0.004919890208127754
    samples: 31
  fraction_sliding:
    mean: 0.06562020004280915
    stderr: 0.002496004218699334
    samples: 31
  fraction_sticking:
    mean: 0.7303545314762571
    stderr: 0.005411898612792591
    samples: 31
  mean_normal_force:
    mean: 6341.16333430505
    stderr: 873.1058523779553
    samples: 31
  mean_tangential_force:
    mean: 2044.3340563707563
    stderr: 284.40122257273384
    samples: 31
  outside_fraction:
    mean: 0.11660812034362149
    stderr: 0.004239969920148039
    samples: 31
  tangential_outside_fraction:
    mean: 0.002661619064379695
    stderr: 0.000551998668930497
    samples: 31
  theta_second_moment:
    mean: 2.1959906470084856
    stderr: 0.024047260996551904
    samples: 31
  theta_second_moment_run: 3.30993225848061
  underflow_fraction:
    mean: 0.11440835504965016
    stderr: 0.0050774222832418925
    samples: 31
mobilization:
  contacts:
    mean: 840.0645161290323
    stderr: 6.727720776536013
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.08259832779211937
    stderr: 0.0032938278142907243
    samples: 31
  sliding_fraction:
    mean: 0.08259832779211937
    stderr: 0.0032938278142907243
    samples: 31
  sticking_fraction:
    mean: 0.9174016722078806
    stderr: 0.0032938278142907325
    samples: 31
physics:
  box: 8.79337 x 8.79337 x 8.79337 (Lees-Edwards offset 3.94281e-06)
  contact_stiffness: 54286399.29679833
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 5.42864e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 9.90197e-05 d_s"
  contact_time: 1.09083e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 391 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.31521e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.09083e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.09083e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.565"
rheology:
  N1:
    mean: 21.682392967771992
    stderr: 120.98129444971906
    samples: 151
  N2:
    mean: -636.5443050717772
    stderr: 83.24011086607551
    samples: 151
  eta_s:
    mean: 1605.4250266195627
    stderr: 148.9358985506063
    samples: 151
  eta_s_contact:
    mean: 1598.00218356787
    stderr: 148.93585295629694
    samples: 151
  eta_s_kinetic:
    mean: -0.0005207724389551966
    stderr: 3.973102873291651e-05
    samples: 151
  eta_s_lubrication:
    mean: 5.010863824131683
    stderr: 0.19965289676523368
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.4124999999999963
    stderr: 2.1793577112347058e-15
    samples: 151
  max_overlap:
    mean: 0.0008076866728673082
    stderr: 8.66261315519695e-05
    samples: 151
  mean_overlap:
    mean: 0.00014079551173969506
    stderr: 1.3413405185860516e-05
    samples: 151
  particle_pressure:
    mean: 3771.1736181032456
    stderr: 379.04213555268717
    samples: 151
  shear_stress:
    mean: 1605.4250266195627
    stderr: 148.9358985506063
    samples: 151
  stress_contact:
    xx:
      mean: -3967.704073915848
      stderr: 386.06936626383015
      samples: 151
    xy:
      mean: 1598.00218356787
      stderr: 148.93585295629694
      samples: 151
    xz:
      mean: 23.10561274334725
      stderr: 78.40117778744676
      samples: 151
    yy:
      mean: -3990.7928934104907
      stderr: 415.27780033168267
      samples: 151
    yz:
      mean: -3.1580706405049073
      stderr: 74.8376189532956
      samples: 151
    zz:
      mean: -3354.4391573668927
      stderr: 337.9801717919489
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.003136288713082112
      stderr: 0.0001553547581863245
      samples: 151
    xy:
      mean: -0.0005207724389551966
      stderr: 3.973102873291651e-05
      samples: 151
    xz:
      mean: -7.30548214068953e-05
      stderr: 2.4229482352504507e-05
      samples: 151
    yy:
      mean: -0.003053745273902332
      stderr: 0.00014799353436732412
      samples: 151
    yz:
      mean: 9.218859977229357e-06
      stderr: 2.7971117883917157e-05
      samples: 151
    zz:
      mean: -0.002828062534130283
      stderr: 0.0003073113296324464
      samples: 151
  stress_lubrication:
    xx:
      mean: -1.1929142774293988
      stderr: 0.3426357389313918
      samples: 151
    xy:
      mean: 5.010863824131683
      stderr: 0.19965289676523368
      samples: 151
    xz:
      mean: -0.03854809462069629
      stderr: 0.1879488956961158
      samples: 151
    yy:
      mean: 0.2134297060032909
      stderr: 0.30863089574561264
      samples: 151
    yz:
      mean: -0.07645409830187923
      stderr: 0.19212439341633833
      samples: 151
    zz:
      mean: 0.403773051442592
      stderr: 0.3514344133563683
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
      mean: 1.4124999999999963
      stderr: 2.1793577112347058e-15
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
      mean: -3968.9001244819888
      stderr: 386.0999715526196
      samples: 151
    xy:
      mean: 1605.4250266195627
      stderr: 148.9358985506063
      samples: 151
    xz:
      mean: 23.066991593905122
      stderr: 78.634135520471
      samples: 151
    yy:
      mean: -3990.582517449761
      stderr: 415.2908533985541
      samples: 151
    yz:
      mean: -3.234515519946863
      stderr: 75.06453205495981
      samples: 151
    zz:
      mean: -3354.038212377984
      stderr: 338.01377049225795
      samples: 151
run:
  dt: 1.0908340151862183e-06
  events: 151
  final_strain: 4.000000448337001
  output: results-low-stokes/point-0016.h5
  particle_steps_per_second: 2599517.033616011
  particles: 500
  seed: 1
  status: complete
  steps: 3587183
  wall_seconds: 689.971051086

