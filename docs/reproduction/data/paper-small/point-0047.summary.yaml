coordination:
  Z:
    mean: 3.023401993355483
    stderr: 0.013611254312597323
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5987146669571386
    stderr: 0.013263817313696465
    samples: 301
  Z_s0_s0:
    mean: 1.610224570194071
    stderr: 0.011959476164405135
    samples: 301
  Z_s0_s1:
    mean: 0.9884900967630671
    stderr: 0.005278029093184761
    samples: 301
  Z_s1:
    mean: 4.183368869936035
    stderr: 0.024069714094764105
    samples: 301
  Z_s1_s0:
    mean: 2.6999057866812124
    stderr: 0.014416109314221074
    samples: 301
  Z_s1_s1:
    mean: 1.483463083254822
    stderr: 0.018022812796749613
    samples: 301
  Z_sliding:
    mean: 0.010644518272425256
    stderr: 0.0003600012836071235
    samples: 301
  Z_sticking:
    mean: 3.012757475083059
    stderr: 0.013624027139959851
    samples: 301
  Z_within_gap_min:
    mean: 3.9271362126245863
    stderr: 0.007907772876728404
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 755.8504983388705
    stderr: 3.4028135781493307
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.023401993355483
    stderr: 0.013611254312597323
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5987146669571386
    stderr: 0.013263817313696465
    samples: 301
  Z_s0_s0:
    mean: 1.610224570194071
    stderr: 0.011959476164405135
    samples: 301
  Z_s0_s1:
    mean: 0.9884900967630671
    stderr: 0.005278029093184761
    samples: 301
  Z_s1:
    mean: 4.183368869936035
    stderr: 0.024069714094764105
    samples: 301
  Z_s1_s0:
    mean: 2.6999057866812124
    stderr: 0.014416109314221074
    samples: 301
  Z_s1_s1:
    mean: 1.483463083254822
    stderr: 0.018022812796749613
    samples: 301
  Z_sliding:
    mean: 0.010644518272425256
    stderr: 0.0003600012836071235
    samples: 301
  Z_sticking:
    mean: 3.012757475083059
    stderr: 0.013624027139959851
    samples: 301
  Z_within_gap_min:
    mean: 3.9271362126245863
    stderr: 0.007907772876728404
    samples: 301
  Z_without_rattlers:
    mean: 3.5532589230535865
    stderr: 0.011129205937824188
    samples: 301
  contacts:
    mean: 755.8504983388705
    stderr: 3.4028135781493307
    samples: 301
  rattler_fraction:
    mean: 0.18109634551495007
    stderr: 0.002582990381563322
    samples: 301
force_distribution:
  contacts:
    mean: 756.016393442623
    stderr: 4.4952003428112315
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.0038867496812878474
    stderr: 0.00024334408168510054
    samples: 61
  fraction_sticking:
    mean: 0.996113250318712
    stderr: 0.00024334408168510033
    samples: 61
  mean_normal_force:
    mean: 3194.6020170174693
    stderr: 249.3888061834126
    samples: 61
  mean_tangential_force:
    mean: 1249.3141586639592
    stderr: 95.36275908544954
    samples: 61
  outside_fraction:
    mean: 0.002631346245307481
    stderr: 0.0002973581821883707
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005012819986742018
    stderr: 0.00015719909294368054
    samples: 61
  theta_second_moment:
    mean: 1.7332388573832698
    stderr: 0.01430988101865727
    samples: 61
  theta_second_moment_run: 2.212212366149414
  underflow_fraction:
    mean: 0.0020458629697046125
    stderr: 0.00020926806331356801
    samples: 61
force_distribution_contact:
  contacts:
    mean: 756.016393442623
    stderr: 4.4952003428112315
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.0038867496812878474
    stderr: 0.00024334408168510054
    samples: 61
  fraction_sticking:
    mean: 0.996113250318712
    stderr: 0.00024334408168510033
    samples: 61
  mean_normal_force:
    mean: 3194.6953684383698
    stderr: 249.4350344452865
    samples: 61
  mean_tangential_force:
    mean: 1249.3141586639592
    stderr: 95.36275908544954
    samples: 61
  outside_fraction:
    mean: 0.0005854832756028692
    stderr: 0.00015155825757897477
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005012819986742018
    stderr: 0.00015719909294368054
    samples: 61
  theta_second_moment:
    mean: 1.7331524347080425
    stderr: 0.014322324420478382
    samples: 61
  theta_second_moment_run: 2.2121159836952318
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 981.5245901639345
    stderr: 2.77083251796481
    samples: 61
  fraction_frictionless:
    mean: 0.22995557984636836
    stderr: 0.0035440855199833305
    samples: 61
  fraction_sliding:
    mean: 0.0030019854558660836
    stderr: 0.0001901437982249169
    samples: 61
  fraction_sticking:
    mean: 0.7670424346977657
    stderr: 0.0035066007903530576
    samples: 61
  mean_normal_force:
    mean: 2483.934573644627
    stderr: 199.37728267968782
    samples: 61
  mean_tangential_force:
    mean: 971.172333515863
    stderr: 76.32066261197211
    samples: 61
  outside_fraction:
    mean: 0.13040848672494226
    stderr: 0.002543623932328026
    samples: 61
  tangential_outside_fraction:
    mean: 0.0028933130183582067
    stderr: 0.00042047885741149885
    samples: 61
  theta_second_moment:
    mean: 2.2581944920526347
    stderr: 0.024483553420553722
    samples: 61
  theta_second_moment_run: 2.8736785568466288
  underflow_fraction:
    mean: 0.1272118490977617
    stderr: 0.002299437146018997
    samples: 61
mobilization:
  contacts:
    mean: 756.016393442623
    stderr: 4.4952003428112315
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.0038867496812878474
    stderr: 0.00024334408168510054
    samples: 61
  sliding_fraction:
    mean: 0.0038867496812878474
    stderr: 0.00024334408168510054
    samples: 61
  sticking_fraction:
    mean: 0.996113250318712
    stderr: 0.00024334408168510033
    samples: 61
physics:
  box: 8.89965 x 8.89965 x 8.89965 (Lees-Edwards offset 4.20988e-06)
  contact_stiffness: 21162686.839601904
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.11627e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000149545 d_s (1.49545 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 628 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.86282e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.545"
rheology:
  N1:
    mean: -15.035498898697602
    stderr: 35.74776862011379
    samples: 301
  N2:
    mean: -251.67532947468655
    stderr: 17.895174239125495
    samples: 301
  eta_s:
    mean: 664.4369513949506
    stderr: 35.488523551733195
    samples: 301
  eta_s_contact:
    mean: 657.7120622984104
    stderr: 35.510238186810604
    samples: 301
  eta_s_kinetic:
    mean: -0.006445461199073082
    stderr: 0.0005568243158639692
    samples: 301
  eta_s_lubrication:
    mean: 4.368834557739408
    stderr: 0.09949645427487748
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3625000000000071
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.0008438581459857294
    stderr: 4.863097080957528e-05
    samples: 301
  mean_overlap:
    mean: 0.0001518189790454682
    stderr: 8.5645328271622e-06
    samples: 301
  particle_pressure:
    mean: 1369.4501825343225
    stderr: 82.72084725344139
    samples: 301
  shear_stress:
    mean: 664.4369513949506
    stderr: 35.488523551733195
    samples: 301
  stress_contact:
    xx:
      mean: -1462.7291943140528
      stderr: 87.41866707161313
      samples: 301
    xy:
      mean: 657.7120622984104
      stderr: 35.510238186810604
      samples: 301
    xz:
      mean: 0.27409967187848266
      stderr: 13.437790383977156
      samples: 301
    yy:
      mean: -1448.7725502197795
      stderr: 86.53446267132504
      samples: 301
    yz:
      mean: 5.42125395313806
      stderr: 9.621260488407975
      samples: 301
    zz:
      mean: -1196.8728482634938
      stderr: 75.42334315069604
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.040893133101113206
      stderr: 0.0018360472587453337
      samples: 301
    xy:
      mean: -0.006445461199073082
      stderr: 0.0005568243158639692
      samples: 301
    xz:
      mean: -8.363526805501964e-05
      stderr: 0.0004902364587283887
      samples: 301
    yy:
      mean: -0.040433490069757536
      stderr: 0.0017369065420090987
      samples: 301
    yz:
      mean: -0.0003611492400941376
      stderr: 0.00026149408452937924
      samples: 301
    zz:
      mean: -0.03716776254185123
      stderr: 0.001655054299963161
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5955375111952462
      stderr: 0.17249997473922474
      samples: 301
    xy:
      mean: 4.368834557739408
      stderr: 0.09949645427487748
      samples: 301
    xz:
      mean: -0.0311083621518464
      stderr: 0.0908923982955156
      samples: 301
    yy:
      mean: 0.48285765019815347
      stderr: 0.19958262104021648
      samples: 301
    yz:
      mean: -0.0038176153490205003
      stderr: 0.10237450457829257
      samples: 301
    zz:
      mean: 0.2552194410710339
      stderr: 0.15522508885178518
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
      mean: 1.3625000000000071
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
      mean: -1463.3656249583498
      stderr: 87.45017531274011
      samples: 301
    xy:
      mean: 664.4369513949506
      stderr: 35.488523551733195
      samples: 301
    xz:
      mean: 0.24290767445859773
      stderr: 13.453744989004553
      samples: 301
    yy:
      mean: -1448.330126059651
      stderr: 86.5885426619462
      samples: 301
    yz:
      mean: 5.417075188548947
      stderr: 9.618916117328865
      samples: 301
    zz:
      mean: -1196.6547965849643
      stderr: 75.41402262061284
      samples: 301
run:
  dt: 6.9884164765905e-06
  events: 301
  final_strain: 7.000000473032812
  output: results/point-0047.h5
  particle_steps_per_second: 1602558.0963521125
  particles: 500
  seed: 1
  status: complete
  steps: 978400
  wall_seconds: 305.261944084

