coordination:
  Z:
    mean: 2.759388704318936
    stderr: 0.017455340203265474
    samples: 301
  Z_frictionless:
    mean: 0.02523588039867101
    stderr: 0.0012403784378277832
    samples: 301
  Z_s0:
    mean: 2.3970462756204265
    stderr: 0.023545707906018284
    samples: 301
  Z_s0_s0:
    mean: 1.5039485866782853
    stderr: 0.027844203355666723
    samples: 301
  Z_s0_s1:
    mean: 0.8930976889421417
    stderr: 0.011072490401523907
    samples: 301
  Z_s1:
    mean: 3.749070263301433
    stderr: 0.03441815592423405
    samples: 301
  Z_s1_s0:
    mean: 2.4393563742748063
    stderr: 0.030242772290729414
    samples: 301
  Z_s1_s1:
    mean: 1.3097138890266278
    stderr: 0.04582005054272326
    samples: 301
  Z_sliding:
    mean: 1.0232558139534893
    stderr: 0.007606865597803344
    samples: 301
  Z_sticking:
    mean: 1.7108970099667782
    stderr: 0.020154907157760107
    samples: 301
  Z_within_gap_min:
    mean: 3.644465116279068
    stderr: 0.016888450693395788
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 689.8471760797343
    stderr: 4.3638350508163715
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.759388704318936
    stderr: 0.017455340203265474
    samples: 301
  Z_frictionless:
    mean: 0.02523588039867101
    stderr: 0.0012403784378277832
    samples: 301
  Z_s0:
    mean: 2.3970462756204265
    stderr: 0.023545707906018284
    samples: 301
  Z_s0_s0:
    mean: 1.5039485866782853
    stderr: 0.027844203355666723
    samples: 301
  Z_s0_s1:
    mean: 0.8930976889421417
    stderr: 0.011072490401523907
    samples: 301
  Z_s1:
    mean: 3.749070263301433
    stderr: 0.03441815592423405
    samples: 301
  Z_s1_s0:
    mean: 2.4393563742748063
    stderr: 0.030242772290729414
    samples: 301
  Z_s1_s1:
    mean: 1.3097138890266278
    stderr: 0.04582005054272326
    samples: 301
  Z_sliding:
    mean: 1.0232558139534893
    stderr: 0.007606865597803344
    samples: 301
  Z_sticking:
    mean: 1.7108970099667782
    stderr: 0.020154907157760107
    samples: 301
  Z_within_gap_min:
    mean: 3.644465116279068
    stderr: 0.016888450693395788
    samples: 301
  Z_without_rattlers:
    mean: 3.2700811630039652
    stderr: 0.017977425602680678
    samples: 301
  contacts:
    mean: 689.8471760797343
    stderr: 4.3638350508163715
    samples: 301
  rattler_fraction:
    mean: 0.23324252491694333
    stderr: 0.004206968598728705
    samples: 301
force_distribution:
  contacts:
    mean: 689.8852459016393
    stderr: 5.861422468583616
    samples: 61
  fraction_frictionless:
    mean: 0.009131905815804009
    stderr: 0.0006673119381920379
    samples: 61
  fraction_sliding:
    mean: 0.37132886448367153
    stderr: 0.003770124463496974
    samples: 61
  fraction_sticking:
    mean: 0.6195392297005243
    stderr: 0.0045543403803306095
    samples: 61
  mean_normal_force:
    mean: 194.05490005118696
    stderr: 8.464628096038357
    samples: 61
  mean_tangential_force:
    mean: 56.16758544902858
    stderr: 2.2581051391123963
    samples: 61
  outside_fraction:
    mean: 0.0030800305035783584
    stderr: 0.0003960417631468125
    samples: 61
  tangential_outside_fraction:
    mean: 0.001069570938957285
    stderr: 0.00021710520012094644
    samples: 61
  theta_second_moment:
    mean: 1.9134139318869166
    stderr: 0.016804024067923837
    samples: 61
  theta_second_moment_run: 2.0055899963082235
  underflow_fraction:
    mean: 0.0011010882681085142
    stderr: 0.00019645737239257173
    samples: 61
force_distribution_contact:
  contacts:
    mean: 689.8852459016393
    stderr: 5.861422468583616
    samples: 61
  fraction_frictionless:
    mean: 0.009131905815804009
    stderr: 0.0006673119381920379
    samples: 61
  fraction_sliding:
    mean: 0.37132886448367153
    stderr: 0.003770124463496974
    samples: 61
  fraction_sticking:
    mean: 0.6195392297005243
    stderr: 0.0045543403803306095
    samples: 61
  mean_normal_force:
    mean: 194.09283630339309
    stderr: 8.476101008882354
    samples: 61
  mean_tangential_force:
    mean: 56.16758544902858
    stderr: 2.2581051391123963
    samples: 61
  outside_fraction:
    mean: 0.0020046776242028915
    stderr: 0.0003728852781328475
    samples: 61
  tangential_outside_fraction:
    mean: 0.001069570938957285
    stderr: 0.00021710520012094644
    samples: 61
  theta_second_moment:
    mean: 1.9135649869147844
    stderr: 0.016860150442003292
    samples: 61
  theta_second_moment_run: 2.005918164002076
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 910.688524590164
    stderr: 4.565068279779381
    samples: 61
  fraction_frictionless:
    mean: 0.2494850717517084
    stderr: 0.0035518027912355265
    samples: 61
  fraction_sliding:
    mean: 0.28101453250923353
    stderr: 0.0023988880697418946
    samples: 61
  fraction_sticking:
    mean: 0.4695003957390581
    stderr: 0.00523448656046888
    samples: 61
  mean_normal_force:
    mean: 147.69406089002572
    stderr: 7.062142407459584
    samples: 61
  mean_tangential_force:
    mean: 42.70071254603804
    stderr: 1.8853984916541051
    samples: 61
  outside_fraction:
    mean: 0.15907182183852864
    stderr: 0.0027615964702046663
    samples: 61
  tangential_outside_fraction:
    mean: 0.004930387450525401
    stderr: 0.00045530295528481033
    samples: 61
  theta_second_moment:
    mean: 2.546117865815394
    stderr: 0.027988884467899617
    samples: 61
  theta_second_moment_run: 2.659589756758688
  underflow_fraction:
    mean: 0.15264061677107235
    stderr: 0.002499240046736468
    samples: 61
mobilization:
  contacts:
    mean: 689.8852459016393
    stderr: 5.861422468583616
    samples: 61
  frictional_fraction:
    mean: 0.9908680941841961
    stderr: 0.0006673119381920346
    samples: 61
  mobilized_fraction:
    mean: 0.37132886448367153
    stderr: 0.003770124463496974
    samples: 61
  sliding_fraction:
    mean: 0.37132886448367153
    stderr: 0.003770124463496974
    samples: 61
  sticking_fraction:
    mean: 0.6195392297005243
    stderr: 0.0045543403803306095
    samples: 61
physics:
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 6.60709e-05)
  contact_stiffness: 1329177.4845203846
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.32918e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000107891 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 296 times so far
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
    mean: -4.399428700495763
    stderr: 1.7192903209617374
    samples: 301
  N2:
    mean: -19.481153388316756
    stderr: 2.8482216578921156
    samples: 301
  eta_s:
    mean: 53.707643008158136
    stderr: 2.1909216800088296
    samples: 301
  eta_s_contact:
    mean: 47.26693867139085
    stderr: 2.178414130126553
    samples: 301
  eta_s_kinetic:
    mean: 0.0008227113699428335
    stderr: 7.892965183769603e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.139881625397395
    stderr: 0.04017996103934696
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
    mean: 0.000896766879020001
    stderr: 6.394832769303986e-05
    samples: 301
  mean_overlap:
    mean: 0.00014576184885816226
    stderr: 6.595903321846758e-06
    samples: 301
  particle_pressure:
    mean: 71.14456571718583
    stderr: 3.7095500213046186
    samples: 301
  shear_stress:
    mean: 53.707643008158136
    stderr: 2.1909216800088296
    samples: 301
  stress_contact:
    xx:
      mean: -79.91805149556923
      stderr: 4.1429684584283635
      samples: 301
    xy:
      mean: 47.26693867139085
      stderr: 2.178414130126553
      samples: 301
    xz:
      mean: -0.16230222294666813
      stderr: 0.4017289521782714
      samples: 301
    yy:
      mean: -76.3848624700594
      stderr: 4.379410620967743
      samples: 301
    yz:
      mean: -0.44323331362100526
      stderr: 0.9412583122341728
      samples: 301
    zz:
      mean: -57.06103823848556
      stderr: 2.5495212545228068
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.0065463752604760575
      stderr: 0.00020255637813766596
      samples: 301
    xy:
      mean: 0.0008227113699428335
      stderr: 7.892965183769603e-05
      samples: 301
    xz:
      mean: -0.0001321131810561742
      stderr: 5.904572421915925e-05
      samples: 301
    yy:
      mean: -0.006347509899234903
      stderr: 0.0001809011740692351
      samples: 301
    yz:
      mean: 7.386361919126127e-05
      stderr: 6.762962991713096e-05
      samples: 301
    zz:
      mean: -0.004347016646233769
      stderr: 0.0001461492215541333
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6466381094588354
      stderr: 0.09655028004164501
      samples: 301
    xy:
      mean: 4.139881625397395
      stderr: 0.04017996103934696
      samples: 301
    xz:
      mean: 0.01052844137376509
      stderr: 0.030297044970772555
      samples: 301
    yy:
      mean: 0.21940270016580535
      stderr: 0.08786594011446952
      samples: 301
    yz:
      mean: 0.007924580120286335
      stderr: 0.03301284732013139
      samples: 301
    zz:
      mean: 0.37473136365576215
      stderr: 0.06841793093840302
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
      mean: -80.57123598028855
      stderr: 4.122185832742245
      samples: 301
    xy:
      mean: 53.707643008158136
      stderr: 2.1909216800088296
      samples: 301
    xz:
      mean: -0.15190589475395902
      stderr: 0.41052140800419507
      samples: 301
    yy:
      mean: -76.17180727979274
      stderr: 4.393607653692823
      samples: 301
    yz:
      mean: -0.4352348698815276
      stderr: 0.7581289581965793
      samples: 301
    zz:
      mean: -56.690653891475975
      stderr: 2.542052325108516
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0058.h5
  particle_steps_per_second: 1341954.6552111884
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 122.230657618

