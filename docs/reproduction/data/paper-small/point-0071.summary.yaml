coordination:
  Z:
    mean: 2.3626710963455144
    stderr: 0.019283577264731237
    samples: 301
  Z_frictionless:
    mean: 2.3499667774086386
    stderr: 0.023233317495878675
    samples: 301
  Z_s0:
    mean: 2.0779913948042066
    stderr: 0.015421535655787848
    samples: 301
  Z_s0_s0:
    mean: 1.3371639162718076
    stderr: 0.012104328027041398
    samples: 301
  Z_s0_s1:
    mean: 0.7408274785323972
    stderr: 0.01192723270563251
    samples: 301
  Z_s1:
    mean: 3.1402290871225285
    stderr: 0.04947541408298532
    samples: 301
  Z_s1_s0:
    mean: 2.023454157782516
    stderr: 0.032577366942250004
    samples: 301
  Z_s1_s1:
    mean: 1.1167749293400107
    stderr: 0.059037845019084545
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0.012704318936877085
    stderr: 0.002593679554184506
    samples: 301
  Z_within_gap_min:
    mean: 3.4489966777408636
    stderr: 0.01403579389249541
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 590.6677740863787
    stderr: 4.820894316182809
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.3626710963455144
    stderr: 0.019283577264731237
    samples: 301
  Z_frictionless:
    mean: 2.3499667774086386
    stderr: 0.023233317495878675
    samples: 301
  Z_s0:
    mean: 2.0779913948042066
    stderr: 0.015421535655787848
    samples: 301
  Z_s0_s0:
    mean: 1.3371639162718076
    stderr: 0.012104328027041398
    samples: 301
  Z_s0_s1:
    mean: 0.7408274785323972
    stderr: 0.01192723270563251
    samples: 301
  Z_s1:
    mean: 3.1402290871225285
    stderr: 0.04947541408298532
    samples: 301
  Z_s1_s0:
    mean: 2.023454157782516
    stderr: 0.032577366942250004
    samples: 301
  Z_s1_s1:
    mean: 1.1167749293400107
    stderr: 0.059037845019084545
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0.012704318936877085
    stderr: 0.002593679554184506
    samples: 301
  Z_within_gap_min:
    mean: 3.4489966777408636
    stderr: 0.01403579389249541
    samples: 301
  Z_without_rattlers:
    mean: 2.916643469519901
    stderr: 0.016345980629097832
    samples: 301
  contacts:
    mean: 590.6677740863787
    stderr: 4.820894316182809
    samples: 301
  rattler_fraction:
    mean: 0.3453953488372092
    stderr: 0.005974685062425079
    samples: 301
force_distribution:
  contacts:
    mean: 590.7049180327868
    stderr: 6.779932504024012
    samples: 61
  fraction_frictionless:
    mean: 0.9947108784878377
    stderr: 0.0011546724251684036
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0.005289121512162306
    stderr: 0.0011546724251684033
    samples: 61
  mean_normal_force:
    mean: 35.83956978818514
    stderr: 0.7382156775123973
    samples: 61
  mean_tangential_force:
    mean: 0.2226074856211137
    stderr: 0.06564826046569096
    samples: 61
  outside_fraction:
    mean: 0.005755540898589358
    stderr: 0.001295450750141358
    samples: 61
  tangential_outside_fraction:
    mean: 0.009072644313524017
    stderr: 0.0021983228540036026
    samples: 35
  theta_second_moment:
    mean: 1.9750737281939572
    stderr: 0.053091072760098716
    samples: 61
  theta_second_moment_run: 2.0678627867660304
  underflow_fraction:
    mean: 0.002000600899325194
    stderr: 0.00023786302388940206
    samples: 61
force_distribution_contact:
  contacts:
    mean: 590.7049180327868
    stderr: 6.779932504024012
    samples: 61
  fraction_frictionless:
    mean: 0.9947108784878377
    stderr: 0.0011546724251684036
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0.005289121512162306
    stderr: 0.0011546724251684033
    samples: 61
  mean_normal_force:
    mean: 35.830532802369234
    stderr: 0.7416404056318973
    samples: 61
  mean_tangential_force:
    mean: 0.2226074856211137
    stderr: 0.06564826046569096
    samples: 61
  outside_fraction:
    mean: 0.003644510065122751
    stderr: 0.0013723247439370208
    samples: 61
  tangential_outside_fraction:
    mean: 0.009072644313524017
    stderr: 0.0021983228540036026
    samples: 35
  theta_second_moment:
    mean: 1.9706200475026396
    stderr: 0.08687643315902173
    samples: 61
  theta_second_moment_run: 2.062835512423176
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 861.688524590164
    stderr: 5.106640086406652
    samples: 61
  fraction_frictionless:
    mean: 0.9963587074619136
    stderr: 0.0007912206666669923
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0.003641292538086202
    stderr: 0.0007912206666669932
    samples: 61
  mean_normal_force:
    mean: 24.571429938991713
    stderr: 0.5772036945342061
    samples: 61
  mean_tangential_force:
    mean: 0.1532238052088861
    stderr: 0.04480694546434691
    samples: 61
  outside_fraction:
    mean: 0.2154166775498293
    stderr: 0.0037086924385770427
    samples: 61
  tangential_outside_fraction:
    mean: 0.006279922658912886
    stderr: 0.0012650481352393442
    samples: 35
  theta_second_moment:
    mean: 3.0538816914037477
    stderr: 0.15275591246786882
    samples: 61
  theta_second_moment_run: 3.1758785423017413
  underflow_fraction:
    mean: 0.2047327581301654
    stderr: 0.003371860285742149
    samples: 61
mobilization:
  contacts:
    mean: 590.7049180327868
    stderr: 6.779932504024012
    samples: 61
  frictional_fraction:
    mean: 0.005289121512162306
    stderr: 0.0011546724251684033
    samples: 61
  mobilized_fraction:
    mean: 0
    stderr: 0
    samples: 61
  sliding_fraction:
    mean: 0
    stderr: 0
    samples: 61
  sticking_fraction:
    mean: 0.005289121512162306
    stderr: 0.0011546724251684033
    samples: 61
physics:
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 6.60709e-05)
  contact_stiffness: 358755.8274789375
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 358756 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.5952e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 221 times so far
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
    mean: -1.2213242762647782
    stderr: 0.4514306006326277
    samples: 301
  N2:
    mean: -3.2652884058097014
    stderr: 0.3275161808588326
    samples: 301
  eta_s:
    mean: 14.02952797295345
    stderr: 0.20380005575946514
    samples: 301
  eta_s_contact:
    mean: 7.0906710016309695
    stderr: 0.19223274550704256
    samples: 301
  eta_s_kinetic:
    mean: 0.0005245075015790953
    stderr: 2.7444240679863307e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.638332463820908
    stderr: 0.03738788978452752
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
    mean: 0.0007070973148142101
    stderr: 6.183174721203407e-05
    samples: 301
  mean_overlap:
    mean: 9.969637847535407e-05
    stderr: 2.152154018622441e-06
    samples: 301
  particle_pressure:
    mean: 11.244458664746457
    stderr: 0.29354992845344846
    samples: 301
  shear_stress:
    mean: 14.02952797295345
    stderr: 0.20380005575946514
    samples: 301
  stress_contact:
    xx:
      mean: -12.475955914787134
      stderr: 0.3363674341567738
      samples: 301
    xy:
      mean: 7.0906710016309695
      stderr: 0.19223274550704256
      samples: 301
    xz:
      mean: -0.031193013059910252
      stderr: 0.1842337520023847
      samples: 301
    yy:
      mean: -12.112295509403964
      stderr: 0.4137828567993636
      samples: 301
    yz:
      mean: -0.16884171717637803
      stderr: 0.13601280348441655
      samples: 301
    zz:
      mean: -9.0563408857921
      stderr: 0.2135261475170935
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.0024053894201616233
      stderr: 5.918991439499004e-05
      samples: 301
    xy:
      mean: 0.0005245075015790953
      stderr: 2.7444240679863307e-05
      samples: 301
    xz:
      mean: -8.719887140517506e-06
      stderr: 2.536006325720583e-05
      samples: 301
    yy:
      mean: -0.0025982982946765616
      stderr: 4.562319553578322e-05
      samples: 301
    yz:
      mean: -1.46799966176749e-05
      stderr: 3.11599466852749e-05
      samples: 301
    zz:
      mean: -0.0016334416027716807
      stderr: 4.630732557370014e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6687430133189164
      stderr: 0.07325034406495609
      samples: 301
    xy:
      mean: 4.638332463820908
      stderr: 0.03738788978452752
      samples: 301
    xz:
      mean: 0.003233576210844465
      stderr: 0.026073269260334438
      samples: 301
    yy:
      mean: 0.1891137664372154
      stderr: 0.04936590478790246
      samples: 301
    yz:
      mean: 0.006573167332440105
      stderr: 0.052339633928785614
      samples: 301
    zz:
      mean: 0.39748269194314634
      stderr: 0.04998060164193394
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
      mean: -13.1471043175262
      stderr: 0.41800531694820164
      samples: 301
    xy:
      mean: 14.02952797295345
      stderr: 0.20380005575946514
      samples: 301
    xz:
      mean: -0.02796815673620613
      stderr: 0.1953480198884438
      samples: 301
    yy:
      mean: -11.92578004126142
      stderr: 0.4371133916447086
      samples: 301
    yz:
      mean: -0.16228322984055554
      stderr: 0.20281656499557246
      samples: 301
    zz:
      mean: -8.660491635451724
      stderr: 0.24685341922923745
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0071.h5
  particle_steps_per_second: 3030162.444130097
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 54.131751358

