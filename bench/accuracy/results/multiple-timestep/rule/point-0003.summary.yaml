coordination:
  Z:
    mean: 4.83350166112957
    stderr: 0.025361690798577443
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.268267886643793
    stderr: 0.027943486678357936
    samples: 301
  Z_s0_s0:
    mean: 2.752210300818764
    stderr: 0.021617532779256224
    samples: 301
  Z_s0_s1:
    mean: 1.5160575858250278
    stderr: 0.009506582523285734
    samples: 301
  Z_s1:
    mean: 6.377349134725051
    stderr: 0.03254802007753703
    samples: 301
  Z_s1_s0:
    mean: 4.140873704566868
    stderr: 0.025965740324795348
    samples: 301
  Z_s1_s1:
    mean: 2.2364754301581784
    stderr: 0.01920754941125343
    samples: 301
  Z_sliding:
    mean: 3.136000000000001
    stderr: 0.01422678024980624
    samples: 301
  Z_sticking:
    mean: 1.6975016611295688
    stderr: 0.041555257717676077
    samples: 301
  Z_within_gap_min:
    mean: 5.57622591362126
    stderr: 0.01327974197386449
    samples: 301
  Z_without_rattlers:
    mean: 0.8226450975034242
    stderr: 0.2592980132083508
    samples: 301
  contacts:
    mean: 1208.375415282392
    stderr: 6.340422699644363
    samples: 301
  rattler_fraction:
    mean: 0.8784983388704319
    stderr: 0.03945889949183158
    samples: 301
coordination_frictional:
  Z:
    mean: 4.83350166112957
    stderr: 0.025361690798577443
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.268267886643793
    stderr: 0.027943486678357936
    samples: 301
  Z_s0_s0:
    mean: 2.752210300818764
    stderr: 0.021617532779256224
    samples: 301
  Z_s0_s1:
    mean: 1.5160575858250278
    stderr: 0.009506582523285734
    samples: 301
  Z_s1:
    mean: 6.377349134725051
    stderr: 0.03254802007753703
    samples: 301
  Z_s1_s0:
    mean: 4.140873704566868
    stderr: 0.025965740324795348
    samples: 301
  Z_s1_s1:
    mean: 2.2364754301581784
    stderr: 0.01920754941125343
    samples: 301
  Z_sliding:
    mean: 3.136000000000001
    stderr: 0.01422678024980624
    samples: 301
  Z_sticking:
    mean: 1.6975016611295688
    stderr: 0.041555257717676077
    samples: 301
  Z_within_gap_min:
    mean: 5.57622591362126
    stderr: 0.01327974197386449
    samples: 301
  Z_without_rattlers:
    mean: 5.044321378528672
    stderr: 0.02374961878876342
    samples: 301
  contacts:
    mean: 1208.375415282392
    stderr: 6.340422699644363
    samples: 301
  rattler_fraction:
    mean: 0.0512624584717608
    stderr: 0.0016855195333266978
    samples: 301
force_distribution:
  contacts:
    mean: 1212.8196721311476
    stderr: 7.141071236309622
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.6513178375770249
    stderr: 0.007089796659670464
    samples: 61
  fraction_sticking:
    mean: 0.3486821624229751
    stderr: 0.007089796659670464
    samples: 61
  mean_normal_force:
    mean: 7259.8690483385935
    stderr: 1185.1390319729471
    samples: 61
  mean_tangential_force:
    mean: 575.5600290495605
    stderr: 92.6093123616684
    samples: 61
  outside_fraction:
    mean: 0.001163108767703526
    stderr: 0.00016468166845475866
    samples: 61
  tangential_outside_fraction:
    mean: 0.00041994352189222495
    stderr: 0.00010308002335648215
    samples: 61
  theta_second_moment:
    mean: 1.7337498547848662
    stderr: 0.009146304716820094
    samples: 61
  theta_second_moment_run: 3.2671738639913497
  underflow_fraction:
    mean: 0.0006455027138648887
    stderr: 8.49703437521919e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1212.8196721311476
    stderr: 7.141071236309622
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.6513178375770249
    stderr: 0.007089796659670464
    samples: 61
  fraction_sticking:
    mean: 0.3486821624229751
    stderr: 0.007089796659670464
    samples: 61
  mean_normal_force:
    mean: 7261.427275484363
    stderr: 1185.1546300940918
    samples: 61
  mean_tangential_force:
    mean: 575.5600290495605
    stderr: 92.6093123616684
    samples: 61
  outside_fraction:
    mean: 0.000517606053838637
    stderr: 0.00012160353335484993
    samples: 61
  tangential_outside_fraction:
    mean: 0.00041994352189222495
    stderr: 0.00010308002335648215
    samples: 61
  theta_second_moment:
    mean: 1.7332828637571858
    stderr: 0.009130507719905086
    samples: 61
  theta_second_moment_run: 3.2663154506943624
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1395.3934426229507
    stderr: 3.7836226592408395
    samples: 61
  fraction_frictionless:
    mean: 0.13113860615125517
    stderr: 0.0029045091161716634
    samples: 61
  fraction_sliding:
    mean: 0.5650437961526599
    stderr: 0.004678291119891849
    samples: 61
  fraction_sticking:
    mean: 0.3038175976960851
    stderr: 0.007093712001469871
    samples: 61
  mean_normal_force:
    mean: 6420.112983671486
    stderr: 1078.999370332665
    samples: 61
  mean_tangential_force:
    mean: 508.7725147072558
    stderr: 84.35235300716438
    samples: 61
  outside_fraction:
    mean: 0.0774333474263795
    stderr: 0.001977747812933217
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012627014282427988
    stderr: 0.00016241051784266514
    samples: 61
  theta_second_moment:
    mean: 1.9971264693218762
    stderr: 0.014014521269635628
    samples: 61
  theta_second_moment_run: 3.758049150079316
  underflow_fraction:
    mean: 0.07620710833386211
    stderr: 0.001927844046878699
    samples: 61
mobilization:
  contacts:
    mean: 1212.8196721311476
    stderr: 7.141071236309622
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.6513178375770249
    stderr: 0.007089796659670464
    samples: 61
  sliding_fraction:
    mean: 0.6513178375770249
    stderr: 0.007089796659670464
    samples: 61
  sticking_fraction:
    mean: 0.3486821624229751
    stderr: 0.007089796659670464
    samples: 61
physics:
  box: 8.5483 x 8.5483 x 8.5483 (Lees-Edwards offset 6.24769e-05)
  contact_damping: "damping ratio 0.160907, restitution 0.59919 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 57674316.85873477
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 5.76743e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000108976 d_s"
  contact_time: 4.23324e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact on 6 substeps of 3.55631e-06 (at most 4.23324e-06) per step of 2.13378e-05; drag, lubrication once per step"
  neighbour_list: Verlet list, skin 0.15, built 680 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.94199e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of contact, the inner term)"
  substeps: 6
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.615"
rheology:
  N1:
    mean: 64.79110550141522
    stderr: 37.185408533262645
    samples: 301
  N2:
    mean: -414.0017430951942
    stderr: 60.50055494910395
    samples: 301
  eta_s:
    mean: 1794.5028101460327
    stderr: 379.831303885644
    samples: 301
  eta_s_contact:
    mean: 1785.2561905559928
    stderr: 379.89626515022695
    samples: 301
  eta_s_kinetic:
    mean: -0.0022436147240976288
    stderr: 0.00019822742374721224
    samples: 301
  eta_s_lubrication:
    mean: 6.7113632047647735
    stderr: 0.12472431898825581
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.537500000000008
    stderr: 4.7433079597461246e-15
    samples: 301
  max_overlap:
    mean: 0.0007231198010631964
    stderr: 0.00014765510835759385
    samples: 301
  mean_overlap:
    mean: 0.0001282302373872002
    stderr: 2.7032018560358347e-05
    samples: 301
  particle_pressure:
    mean: 5739.807806100672
    stderr: 1279.6500635988118
    samples: 301
  shear_stress:
    mean: 1794.5028101460327
    stderr: 379.831303885644
    samples: 301
  stress_contact:
    xx:
      mean: -5834.232512659195
      stderr: 1293.5432590304513
      samples: 301
    xy:
      mean: 1785.2561905559928
      stderr: 379.89626515022695
      samples: 301
    xz:
      mean: 50.646542025382644
      stderr: 35.21122838056624
      samples: 301
    yy:
      mean: -5899.837707853031
      stderr: 1294.9100487107958
      samples: 301
    yz:
      mean: 42.5660877408877
      stderr: 64.42740771229079
      samples: 301
    zz:
      mean: -5485.776687829162
      stderr: 1251.13089627179
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.031102996951940097
      stderr: 0.001559119078352529
      samples: 301
    xy:
      mean: -0.0022436147240976288
      stderr: 0.00019822742374721224
      samples: 301
    xz:
      mean: -0.00015507257433386575
      stderr: 0.00026688349923883483
      samples: 301
    yy:
      mean: -0.029107227507926593
      stderr: 0.0014451206690639213
      samples: 301
    yz:
      mean: -0.00020448021532333495
      stderr: 0.0002230094080424775
      samples: 301
    zz:
      mean: -0.025359261940048533
      stderr: 0.001218904450702399
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.35070114198213637
      stderr: 0.23575750668091647
      samples: 301
    xy:
      mean: 6.7113632047647735
      stderr: 0.12472431898825581
      samples: 301
    xz:
      mean: 0.03961642419508993
      stderr: 0.12223420092239104
      samples: 301
    yy:
      mean: 0.4613927809959581
      stderr: 0.24316756179687113
      samples: 301
    yz:
      mean: -0.010065177937707517
      stderr: 0.13184261580514828
      samples: 301
    zz:
      mean: 0.3983678867507929
      stderr: 0.25086579726204467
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
      mean: 1.537500000000008
      stderr: 4.7433079597461246e-15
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
      mean: -5834.614316798131
      stderr: 1293.608967883977
      samples: 301
    xy:
      mean: 1794.5028101460327
      stderr: 379.831303885644
      samples: 301
    xz:
      mean: 50.68600337700344
      stderr: 35.1563854767611
      samples: 301
    yy:
      mean: -5899.405422299545
      stderr: 1294.9034036700689
      samples: 301
    yz:
      mean: 42.55581808273465
      stderr: 64.51109611766523
      samples: 301
    zz:
      mean: -5485.403679204349
      stderr: 1251.13632559272
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-accuracy/point-0003.h5
  particle_steps_per_second: 198717.95911003093
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 825.43118264

