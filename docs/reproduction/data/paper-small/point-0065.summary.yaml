coordination:
  Z:
    mean: 3.029382059800664
    stderr: 0.02819152439967579
    samples: 301
  Z_frictionless:
    mean: 3.029382059800664
    stderr: 0.02819152439967579
    samples: 301
  Z_s0:
    mean: 2.6476499101356152
    stderr: 0.028633550351336256
    samples: 301
  Z_s0_s0:
    mean: 1.6957318955031488
    stderr: 0.016083634360155762
    samples: 301
  Z_s0_s1:
    mean: 0.9519180146324638
    stderr: 0.013412037650224883
    samples: 301
  Z_s1:
    mean: 4.072023602915658
    stderr: 0.03062803620805844
    samples: 301
  Z_s1_s0:
    mean: 2.600014875787176
    stderr: 0.03663287895509181
    samples: 301
  Z_s1_s1:
    mean: 1.4720087271284774
    stderr: 0.012816535797999302
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 4.153714285714281
    stderr: 0.022634255636940544
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 757.3455149501661
    stderr: 7.047881099918942
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.029382059800664
    stderr: 0.02819152439967579
    samples: 301
  Z_frictionless:
    mean: 3.029382059800664
    stderr: 0.02819152439967579
    samples: 301
  Z_s0:
    mean: 2.6476499101356152
    stderr: 0.028633550351336256
    samples: 301
  Z_s0_s0:
    mean: 1.6957318955031488
    stderr: 0.016083634360155762
    samples: 301
  Z_s0_s1:
    mean: 0.9519180146324638
    stderr: 0.013412037650224883
    samples: 301
  Z_s1:
    mean: 4.072023602915658
    stderr: 0.03062803620805844
    samples: 301
  Z_s1_s0:
    mean: 2.600014875787176
    stderr: 0.03663287895509181
    samples: 301
  Z_s1_s1:
    mean: 1.4720087271284774
    stderr: 0.012816535797999302
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 4.153714285714281
    stderr: 0.022634255636940544
    samples: 301
  Z_without_rattlers:
    mean: 3.4586445592662995
    stderr: 0.021363768519272158
    samples: 301
  contacts:
    mean: 757.3455149501661
    stderr: 7.047881099918942
    samples: 301
  rattler_fraction:
    mean: 0.19954817275747502
    stderr: 0.0059408046030887535
    samples: 301
force_distribution:
  contacts:
    mean: 756.6065573770492
    stderr: 6.4986762408984005
    samples: 61
  fraction_frictionless:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 62.90347137053038
    stderr: 1.6679589994549333
    samples: 61
  mean_tangential_force:
    mean: 0
    stderr: 0
    samples: 61
  outside_fraction:
    mean: 0.0034075877079959905
    stderr: 0.00041802684699968035
    samples: 61
  theta_second_moment:
    mean: 1.7981718091740213
    stderr: 0.013431604208061877
    samples: 61
  theta_second_moment_run: 1.8322601552164886
  underflow_fraction:
    mean: 0.0018517023233367937
    stderr: 0.00020932362830533054
    samples: 61
force_distribution_contact:
  contacts:
    mean: 756.6065573770492
    stderr: 6.4986762408984005
    samples: 61
  fraction_frictionless:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 62.89650639119789
    stderr: 1.6666860925023352
    samples: 61
  mean_tangential_force:
    mean: 0
    stderr: 0
    samples: 61
  outside_fraction:
    mean: 0.0015331993412003495
    stderr: 0.00032492515910245733
    samples: 61
  theta_second_moment:
    mean: 1.7966322199098481
    stderr: 0.01335613915746399
    samples: 61
  theta_second_moment_run: 1.830415542693357
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1038
    stderr: 6.1923531952916
    samples: 61
  fraction_frictionless:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 45.99207523818608
    stderr: 1.384800581430328
    samples: 61
  mean_tangential_force:
    mean: 0
    stderr: 0
    samples: 61
  outside_fraction:
    mean: 0.1814850196587628
    stderr: 0.0027235725070635184
    samples: 61
  theta_second_moment:
    mean: 2.552012343682075
    stderr: 0.02687510266463999
    samples: 61
  theta_second_moment_run: 2.590070543960221
  underflow_fraction:
    mean: 0.17551799594236558
    stderr: 0.0024994301488669227
    samples: 61
mobilization:
  contacts:
    mean: 756.6065573770492
    stderr: 6.4986762408984005
    samples: 61
  frictional_fraction:
    mean: 0
    stderr: 0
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
    mean: 0
    stderr: 0
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 6.44588e-05)
  contact_stiffness: 538164.1091369564
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 538164 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000107802 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 253 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.51816e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.56"
rheology:
  N1:
    mean: -2.7477492598404885
    stderr: 0.5061213377052366
    samples: 301
  N2:
    mean: -4.466071920505169
    stderr: 0.3833973388324773
    samples: 301
  eta_s:
    mean: 23.011756676400072
    stderr: 0.526998002687477
    samples: 301
  eta_s_contact:
    mean: 14.573239359404573
    stderr: 0.49551859879054433
    samples: 301
  eta_s_kinetic:
    mean: 0.0004870624678542282
    stderr: 4.856867153244681e-05
    samples: 301
  eta_s_lubrication:
    mean: 6.038030254527641
    stderr: 0.043368769846309316
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3999999999999937
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.0007015158508513371
    stderr: 1.864102156941503e-05
    samples: 301
  mean_overlap:
    mean: 0.0001172059811057176
    stderr: 3.381799321431205e-06
    samples: 301
  particle_pressure:
    mean: 27.298100243124058
    stderr: 1.005438588927371
    samples: 301
  shear_stress:
    mean: 23.011756676400072
    stderr: 0.526998002687477
    samples: 301
  stress_contact:
    xx:
      mean: -29.810011833425392
      stderr: 0.9943205967452818
      samples: 301
    xy:
      mean: 14.573239359404573
      stderr: 0.49551859879054433
      samples: 301
    xz:
      mean: -0.2923634856304243
      stderr: 0.4475870131755053
      samples: 301
    yy:
      mean: -28.148625331244745
      stderr: 1.0266622130203393
      samples: 301
    yz:
      mean: 0.0057878781469492884
      stderr: 0.24797628182918058
      samples: 301
    zz:
      mean: -23.8632085802912
      stderr: 1.0502738668448386
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.0036262634398205825
      stderr: 7.25978972282134e-05
      samples: 301
    xy:
      mean: 0.0004870624678542282
      stderr: 4.856867153244681e-05
      samples: 301
    xz:
      mean: -4.4592830976053764e-05
      stderr: 3.904025943450054e-05
      samples: 301
    yy:
      mean: -0.003880551337681038
      stderr: 7.618360113908157e-05
      samples: 301
    yz:
      mean: -7.344757706613346e-05
      stderr: 2.6645562930730818e-05
      samples: 301
    zz:
      mean: -0.0028017256541271944
      stderr: 0.00010556747611921442
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.8049856263209142
      stderr: 0.08402469999314238
      samples: 301
    xy:
      mean: 6.038030254527641
      stderr: 0.043368769846309316
      samples: 301
    xz:
      mean: -0.030676849119564188
      stderr: 0.038023673939571054
      samples: 301
    yy:
      mean: 0.28163141923679097
      stderr: 0.07598451722039873
      samples: 301
    yz:
      mean: 0.021053649933904423
      stderr: 0.045397732256224774
      samples: 301
    zz:
      mean: 0.46120776310486156
      stderr: 0.09913518971739443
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
      mean: 1.3999999999999937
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
      mean: -30.618623723186115
      stderr: 0.9990428058896639
      samples: 301
    xy:
      mean: 23.011756676400072
      stderr: 0.526998002687477
      samples: 301
    xz:
      mean: -0.3230849275809649
      stderr: 0.48310300018038055
      samples: 301
    yy:
      mean: -27.870874463345647
      stderr: 1.0425386492478668
      samples: 301
    yz:
      mean: 0.026768080503787282
      stderr: 0.26854028205962127
      samples: 301
    zz:
      mean: -23.404802542840454
      stderr: 1.0568901262186898
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0065.h5
  particle_steps_per_second: 2163183.076293762
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 75.827146485

