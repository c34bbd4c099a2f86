coordination:
  Z:
    mean: 3.652810631229236
    stderr: 0.020545089032873866
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.172539622024946
    stderr: 0.023189520191833114
    samples: 301
  Z_s0_s0:
    mean: 1.984968138990251
    stderr: 0.01997776251748287
    samples: 301
  Z_s0_s1:
    mean: 1.1875714830346935
    stderr: 0.008087394786390104
    samples: 301
  Z_s1:
    mean: 4.96459562651857
    stderr: 0.02183693274259943
    samples: 301
  Z_s1_s0:
    mean: 3.2436653939604323
    stderr: 0.022089451431483418
    samples: 301
  Z_s1_s1:
    mean: 1.7209302325581404
    stderr: 0.023573321295996447
    samples: 301
  Z_sliding:
    mean: 0.875083056478405
    stderr: 0.008124399353210484
    samples: 301
  Z_sticking:
    mean: 2.7777275747508297
    stderr: 0.02568251299648466
    samples: 301
  Z_within_gap_min:
    mean: 4.57249169435216
    stderr: 0.014289477167594721
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 913.2026578073089
    stderr: 5.136272258218469
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.652810631229236
    stderr: 0.020545089032873866
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.172539622024946
    stderr: 0.023189520191833114
    samples: 301
  Z_s0_s0:
    mean: 1.984968138990251
    stderr: 0.01997776251748287
    samples: 301
  Z_s0_s1:
    mean: 1.1875714830346935
    stderr: 0.008087394786390104
    samples: 301
  Z_s1:
    mean: 4.96459562651857
    stderr: 0.02183693274259943
    samples: 301
  Z_s1_s0:
    mean: 3.2436653939604323
    stderr: 0.022089451431483418
    samples: 301
  Z_s1_s1:
    mean: 1.7209302325581404
    stderr: 0.023573321295996447
    samples: 301
  Z_sliding:
    mean: 0.875083056478405
    stderr: 0.008124399353210484
    samples: 301
  Z_sticking:
    mean: 2.7777275747508297
    stderr: 0.02568251299648466
    samples: 301
  Z_within_gap_min:
    mean: 4.57249169435216
    stderr: 0.014289477167594721
    samples: 301
  Z_without_rattlers:
    mean: 4.06042700169985
    stderr: 0.014099249887108605
    samples: 301
  contacts:
    mean: 913.2026578073089
    stderr: 5.136272258218469
    samples: 301
  rattler_fraction:
    mean: 0.12392026578073088
    stderr: 0.002933438645609791
    samples: 301
force_distribution:
  contacts:
    mean: 908.8032786885246
    stderr: 4.208488668158324
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.24241783203571687
    stderr: 0.0031969406750426755
    samples: 61
  fraction_sticking:
    mean: 0.757582167964283
    stderr: 0.003196940675042676
    samples: 61
  mean_normal_force:
    mean: 5719.052260433297
    stderr: 498.2155040135928
    samples: 61
  mean_tangential_force:
    mean: 1425.2748256732095
    stderr: 119.56777988096852
    samples: 61
  outside_fraction:
    mean: 0.0012526265424756952
    stderr: 0.0001751619702068588
    samples: 61
  tangential_outside_fraction:
    mean: 0.0006201641811254773
    stderr: 0.00014273910462674763
    samples: 61
  theta_second_moment:
    mean: 1.798221662106359
    stderr: 0.013453087580645593
    samples: 61
  theta_second_moment_run: 2.617441454626026
  underflow_fraction:
    mean: 0.0004529766259293735
    stderr: 0.00010497813944134414
    samples: 61
force_distribution_contact:
  contacts:
    mean: 908.8032786885246
    stderr: 4.208488668158324
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.24241783203571687
    stderr: 0.0031969406750426755
    samples: 61
  fraction_sticking:
    mean: 0.757582167964283
    stderr: 0.003196940675042676
    samples: 61
  mean_normal_force:
    mean: 5718.697925316907
    stderr: 498.22138615514586
    samples: 61
  mean_tangential_force:
    mean: 1425.2748256732095
    stderr: 119.56777988096852
    samples: 61
  outside_fraction:
    mean: 0.0007996499165463216
    stderr: 0.00016228946089069803
    samples: 61
  tangential_outside_fraction:
    mean: 0.0006201641811254773
    stderr: 0.00014273910462674763
    samples: 61
  theta_second_moment:
    mean: 1.7983129402362048
    stderr: 0.013476020545369014
    samples: 61
  theta_second_moment_run: 2.6176443488203227
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1142.2131147540983
    stderr: 3.3086580517674395
    samples: 61
  fraction_frictionless:
    mean: 0.20443791415507936
    stderr: 0.002754011316809861
    samples: 61
  fraction_sliding:
    mean: 0.1926145885005252
    stderr: 0.0023118526243795833
    samples: 61
  fraction_sticking:
    mean: 0.6029474973443953
    stderr: 0.003964489771533573
    samples: 61
  mean_normal_force:
    mean: 4602.351193386076
    stderr: 418.21276848194367
    samples: 61
  mean_tangential_force:
    mean: 1146.7002865490667
    stderr: 100.42182013784073
    samples: 61
  outside_fraction:
    mean: 0.11862625847387358
    stderr: 0.0021644134795271394
    samples: 61
  tangential_outside_fraction:
    mean: 0.00248785689478237
    stderr: 0.0002715958900372499
    samples: 61
  theta_second_moment:
    mean: 2.2634196066119068
    stderr: 0.019905684368462788
    samples: 61
  theta_second_moment_run: 3.2899485937272264
  underflow_fraction:
    mean: 0.11516438350368632
    stderr: 0.0020184996417355
    samples: 61
mobilization:
  contacts:
    mean: 908.8032786885246
    stderr: 4.208488668158324
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.24241783203571687
    stderr: 0.0031969406750426755
    samples: 61
  sliding_fraction:
    mean: 0.24241783203571687
    stderr: 0.0031969406750426755
    samples: 61
  sticking_fraction:
    mean: 0.757582167964283
    stderr: 0.003196940675042676
    samples: 61
physics:
  box: 8.7169 x 8.7169 x 8.7169 (Lees-Edwards offset 3.11369e-05)
  contact_damping: "damping ratio 0.184221, restitution 0.554979 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 4.4e+07
  contact_time: 4.84661e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 582 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.96257e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "4.84661e-06"
  timestep_changes: 0 changes
  timestep_limit: 4.84661e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.58"
rheology:
  N1:
    mean: -51.964098591484195
    stderr: 41.54232884047777
    samples: 301
  N2:
    mean: -473.7641599419007
    stderr: 50.32892829316402
    samples: 301
  eta_s:
    mean: 1431.5743787439865
    stderr: 103.97760645189662
    samples: 301
  eta_s_contact:
    mean: 1423.2388939318166
    stderr: 103.99678072585164
    samples: 301
  eta_s_kinetic:
    mean: -0.0038911523077634464
    stderr: 0.00029954586553166497
    samples: 301
  eta_s_lubrication:
    mean: 5.889375964477319
    stderr: 0.11449949848651907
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
    mean: 0.0008078765791889927
    stderr: 6.494223030931154e-05
    samples: 301
  mean_overlap:
    mean: 0.00014064092204661512
    stderr: 1.0368736689834684e-05
    samples: 301
  particle_pressure:
    mean: 3393.016646597052
    stderr: 263.57313315448346
    samples: 301
  shear_stress:
    mean: 1431.5743787439865
    stderr: 103.97760645189662
    samples: 301
  stress_contact:
    xx:
      mean: -3584.9347872999792
      stderr: 280.67091660874075
      samples: 301
    xy:
      mean: 1423.2388939318166
      stderr: 103.99678072585164
      samples: 301
    xz:
      mean: -2.1533187796745965
      stderr: 21.736330170195792
      samples: 301
    yy:
      mean: -3533.9676514480307
      stderr: 274.75642660239157
      samples: 301
    yz:
      mean: -10.529485237228185
      stderr: 18.008778995786624
      samples: 301
    zz:
      mean: -3060.0015476405506
      stderr: 238.13478170889707
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.031458861673418916
      stderr: 0.0012462033614340869
      samples: 301
    xy:
      mean: -0.0038911523077634464
      stderr: 0.00029954586553166497
      samples: 301
    xz:
      mean: -0.00017323439094533936
      stderr: 0.00029661416281804583
      samples: 301
    yy:
      mean: -0.030059188687540362
      stderr: 0.0011675002883314548
      samples: 301
    yz:
      mean: 0.00010801850336824464
      stderr: 0.0002632670813116421
      samples: 301
    zz:
      mean: -0.026146753386493127
      stderr: 0.0012404837079318482
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6145194770220929
      stderr: 0.18955972710085794
      samples: 301
    xy:
      mean: 5.889375964477319
      stderr: 0.11449949848651907
      samples: 301
    xz:
      mean: -0.14807123076823
      stderr: 0.09849556563466588
      samples: 301
    yy:
      mean: 0.3810435895235043
      stderr: 0.20133457284883546
      samples: 301
    yz:
      mean: -0.1635165039587562
      stderr: 0.1001928680657988
      samples: 301
    zz:
      mean: 0.17518728864714933
      stderr: 0.16975597775085852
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
      mean: -3585.580765638673
      stderr: 280.5998872118293
      samples: 301
    xy:
      mean: 1431.5743787439865
      stderr: 103.97760645189662
      samples: 301
    xz:
      mean: -2.301563244833767
      stderr: 21.753871268112736
      samples: 301
    yy:
      mean: -3533.6166670471903
      stderr: 274.70539415674403
      samples: 301
    yz:
      mean: -10.692893722683587
      stderr: 18.023774498668605
      samples: 301
    zz:
      mean: -3059.85250710529
      stderr: 238.14472419146085
      samples: 301
run:
  dt: 4.84660742640475e-06
  events: 301
  final_strain: 7.000003572030645
  output: build/multiple-timestep-fixed/point-0002.h5
  particle_steps_per_second: 1512069.1066944473
  particles: 500
  seed: 1
  status: complete
  steps: 1444310
  wall_seconds: 477.593912079

