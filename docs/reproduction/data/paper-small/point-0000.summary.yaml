coordination:
  Z:
    mean: 2.3596146179402
    stderr: 0.015730155142921125
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.067725069440661
    stderr: 0.013230861010102452
    samples: 301
  Z_s0_s0:
    mean: 1.3353847829638925
    stderr: 0.011010250065067156
    samples: 301
  Z_s0_s1:
    mean: 0.732340286476772
    stderr: 0.008981281902135324
    samples: 301
  Z_s1:
    mean: 3.1568651757822193
    stderr: 0.028595460049072017
    samples: 301
  Z_s1_s0:
    mean: 2.000272722764912
    stderr: 0.02453096400135466
    samples: 301
  Z_s1_s1:
    mean: 1.1565924530173053
    stderr: 0.017239502185178102
    samples: 301
  Z_sliding:
    mean: 2.3596146179402
    stderr: 0.015730155142921115
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.4620332225913626
    stderr: 0.0178091525514023
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 589.9036544850499
    stderr: 3.932538785730286
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.3596146179402
    stderr: 0.015730155142921125
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.067725069440661
    stderr: 0.013230861010102452
    samples: 301
  Z_s0_s0:
    mean: 1.3353847829638925
    stderr: 0.011010250065067156
    samples: 301
  Z_s0_s1:
    mean: 0.732340286476772
    stderr: 0.008981281902135324
    samples: 301
  Z_s1:
    mean: 3.1568651757822193
    stderr: 0.028595460049072017
    samples: 301
  Z_s1_s0:
    mean: 2.000272722764912
    stderr: 0.02453096400135466
    samples: 301
  Z_s1_s1:
    mean: 1.1565924530173053
    stderr: 0.017239502185178102
    samples: 301
  Z_sliding:
    mean: 2.3596146179402
    stderr: 0.015730155142921115
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.4620332225913626
    stderr: 0.0178091525514023
    samples: 301
  Z_without_rattlers:
    mean: 2.9252401565604966
    stderr: 0.01440827905106616
    samples: 301
  contacts:
    mean: 589.9036544850499
    stderr: 3.932538785730286
    samples: 301
  rattler_fraction:
    mean: 0.3540465116279068
    stderr: 0.0042342454814854585
    samples: 301
force_distribution:
  contacts:
    mean: 590.5737704918033
    stderr: 6.055002436534363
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
    mean: 34.33464753930614
    stderr: 0.5820546072531309
    samples: 61
  mean_tangential_force:
    mean: 0.0034340457852899352
    stderr: 5.81489211013136e-05
    samples: 61
  outside_fraction:
    mean: 0.0038176106051452897
    stderr: 0.0003844067219500739
    samples: 61
  tangential_outside_fraction:
    mean: 0.001690469569452458
    stderr: 0.0002718610570305908
    samples: 61
  theta_second_moment:
    mean: 1.8613934419198102
    stderr: 0.014923352944572046
    samples: 61
  theta_second_moment_run: 1.8802010354298009
  underflow_fraction:
    mean: 0.002127277876543
    stderr: 0.00030524023754973165
    samples: 61
force_distribution_contact:
  contacts:
    mean: 590.5737704918033
    stderr: 6.055002436534363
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
    mean: 34.34045785289935
    stderr: 0.5814892110131376
    samples: 61
  mean_tangential_force:
    mean: 0.0034340457852899352
    stderr: 5.81489211013136e-05
    samples: 61
  outside_fraction:
    mean: 0.001690469569452458
    stderr: 0.0002718610570305908
    samples: 61
  tangential_outside_fraction:
    mean: 0.001690469569452458
    stderr: 0.0002718610570305908
    samples: 61
  theta_second_moment:
    mean: 1.859680186298749
    stderr: 0.015264071209234108
    samples: 61
  theta_second_moment_run: 1.8785198824149842
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 865.1475409836065
    stderr: 6.6187454297918125
    samples: 61
  fraction_frictionless:
    mean: 0.31744006804722874
    stderr: 0.002788055862918571
    samples: 61
  fraction_sliding:
    mean: 0.6825599319527711
    stderr: 0.0027880558629185697
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 23.45251109843056
    stderr: 0.47823392696671196
    samples: 61
  mean_tangential_force:
    mean: 0.0023472545989743367
    stderr: 4.599758531077751e-05
    samples: 61
  outside_fraction:
    mean: 0.21721716849224215
    stderr: 0.002954799360443337
    samples: 61
  tangential_outside_fraction:
    mean: 0.009469015242782345
    stderr: 0.000596243925261122
    samples: 61
  theta_second_moment:
    mean: 2.9037906406238516
    stderr: 0.03320547934621385
    samples: 61
  theta_second_moment_run: 2.918808494821409
  underflow_fraction:
    mean: 0.20771234588030268
    stderr: 0.002644991516323577
    samples: 61
mobilization:
  contacts:
    mean: 590.5737704918033
    stderr: 6.055002436534363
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
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 6.60709e-05)
  contact_stiffness: 358801.76377112966
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 358802 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.49101e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 216 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.31809e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.52"
rheology:
  N1:
    mean: -1.4632228359902997
    stderr: 0.22806009277565248
    samples: 301
  N2:
    mean: -2.9157622667491574
    stderr: 0.21443966554284136
    samples: 301
  eta_s:
    mean: 13.684421882609476
    stderr: 0.30738245182202334
    samples: 301
  eta_s_contact:
    mean: 6.733548493209266
    stderr: 0.28860841867336695
    samples: 301
  eta_s_kinetic:
    mean: 0.0005022725911933727
    stderr: 1.5223347926187587e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.65037111680901
    stderr: 0.031338577848849886
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.300000000000007
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0005990597695608314
    stderr: 3.0055481248824773e-05
    samples: 301
  mean_overlap:
    mean: 9.556445725557347e-05
    stderr: 3.104064666727933e-06
    samples: 301
  particle_pressure:
    mean: 10.775702448875109
    stderr: 0.3657113347140365
    samples: 301
  shear_stress:
    mean: 13.684421882609476
    stderr: 0.30738245182202334
    samples: 301
  stress_contact:
    xx:
      mean: -12.052257734655166
      stderr: 0.4679504338017074
      samples: 301
    xy:
      mean: 6.733548493209266
      stderr: 0.28860841867336695
      samples: 301
    xz:
      mean: -0.17144962528305113
      stderr: 0.19833757262119778
      samples: 301
    yy:
      mean: -11.427058185763029
      stderr: 0.3191486314244904
      samples: 301
    yz:
      mean: -0.1230684435072312
      stderr: 0.10140315841312782
      samples: 301
    zz:
      mean: -8.745225285178016
      stderr: 0.2789079537520389
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.002300978613758626
      stderr: 8.697633769632779e-05
      samples: 301
    xy:
      mean: 0.0005022725911933727
      stderr: 1.5223347926187587e-05
      samples: 301
    xz:
      mean: -1.0899387585911423e-05
      stderr: 2.8663651363253024e-05
      samples: 301
    yy:
      mean: -0.002486684699450637
      stderr: 4.851344390339996e-05
      samples: 301
    yz:
      mean: 5.259769069144407e-06
      stderr: 2.5130507109168637e-05
      samples: 301
    zz:
      mean: -0.0015632924511015717
      stderr: 4.112051115143783e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6685463818494409
      stderr: 0.05746706583417147
      samples: 301
    xy:
      mean: 4.65037111680901
      stderr: 0.031338577848849886
      samples: 301
    xz:
      mean: -0.010512230267071564
      stderr: 0.03075733251290348
      samples: 301
    yy:
      mean: 0.16966261133441204
      stderr: 0.07281329925760434
      samples: 301
    yz:
      mean: 0.018529108360711585
      stderr: 0.045339369876469304
      samples: 301
    zz:
      mean: 0.4026685852502036
      stderr: 0.04753607049799488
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
      mean: 1.300000000000007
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
      mean: -12.723105095118367
      stderr: 0.4114566551994042
      samples: 301
    xy:
      mean: 13.684421882609476
      stderr: 0.30738245182202334
      samples: 301
    xz:
      mean: -0.18197275493770848
      stderr: 0.2196313527094695
      samples: 301
    yy:
      mean: -11.259882259128075
      stderr: 0.5527449909054183
      samples: 301
    yz:
      mean: -0.10453407537745049
      stderr: 0.13393243612619427
      samples: 301
    zz:
      mean: -8.344119992378905
      stderr: 0.3088326008640424
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0000.h5
  particle_steps_per_second: 1675456.8152988944
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 97.900464221

