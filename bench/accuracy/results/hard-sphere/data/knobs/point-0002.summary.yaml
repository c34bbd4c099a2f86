coordination:
  Z:
    mean: 4.92556810631229
    stderr: 0.019072087491593444
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.341856834231975
    stderr: 0.01746762271444629
    samples: 301
  Z_s0_s0:
    mean: 2.7445128260987968
    stderr: 0.015127221803672038
    samples: 301
  Z_s0_s1:
    mean: 1.5973440081331804
    stderr: 0.007740467873300797
    samples: 301
  Z_s1:
    mean: 6.519883968860019
    stderr: 0.030833396098291093
    samples: 301
  Z_s1_s0:
    mean: 4.362894828184659
    stderr: 0.021141874937523102
    samples: 301
  Z_s1_s1:
    mean: 2.1569891406753596
    stderr: 0.03187443544124743
    samples: 301
  Z_sliding:
    mean: 4.925554817275746
    stderr: 0.019077197277965852
    samples: 301
  Z_sticking:
    mean: 1.3289036544850499e-05
    stderr: 1.3289036544850407e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.868053156146185
    stderr: 0.009965474232040169
    samples: 301
  Z_without_rattlers:
    mean: 1.622629671493153
    stderr: 0.22988709678006183
    samples: 301
  contacts:
    mean: 1231.392026578073
    stderr: 4.768021872898367
    samples: 301
  rattler_fraction:
    mean: 0.7671694352159469
    stderr: 0.033433256604001704
    samples: 301
coordination_frictional:
  Z:
    mean: 4.92556810631229
    stderr: 0.019072087491593444
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.341856834231975
    stderr: 0.01746762271444629
    samples: 301
  Z_s0_s0:
    mean: 2.7445128260987968
    stderr: 0.015127221803672038
    samples: 301
  Z_s0_s1:
    mean: 1.5973440081331804
    stderr: 0.007740467873300797
    samples: 301
  Z_s1:
    mean: 6.519883968860019
    stderr: 0.030833396098291093
    samples: 301
  Z_s1_s0:
    mean: 4.362894828184659
    stderr: 0.021141874937523102
    samples: 301
  Z_s1_s1:
    mean: 2.1569891406753596
    stderr: 0.03187443544124743
    samples: 301
  Z_sliding:
    mean: 4.925554817275746
    stderr: 0.019077197277965852
    samples: 301
  Z_sticking:
    mean: 1.3289036544850499e-05
    stderr: 1.3289036544850407e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.868053156146185
    stderr: 0.009965474232040169
    samples: 301
  Z_without_rattlers:
    mean: 5.145832947802116
    stderr: 0.01682163901494872
    samples: 301
  contacts:
    mean: 1231.392026578073
    stderr: 4.768021872898367
    samples: 301
  rattler_fraction:
    mean: 0.05121594684385387
    stderr: 0.00100780394236494
    samples: 301
force_distribution:
  contacts:
    mean: 1224.2131147540983
    stderr: 5.71452538817316
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999856700676373
    stderr: 1.4329932362718528e-05
    samples: 61
  fraction_sticking:
    mean: 1.4329932362719248e-05
    stderr: 1.4329932362719233e-05
    samples: 61
  mean_normal_force:
    mean: 1318.0796617027404
    stderr: 65.90275975892159
    samples: 61
  mean_tangential_force:
    mean: 0.13180341720492017
    stderr: 0.006592061407094034
    samples: 61
  outside_fraction:
    mean: 0.0006306076803169968
    stderr: 0.0001316203215275694
    samples: 61
  tangential_outside_fraction:
    mean: 8.063314869601446e-05
    stderr: 5.6991264019031095e-05
    samples: 61
  theta_second_moment:
    mean: 1.6077138842346568
    stderr: 0.006427345913071871
    samples: 61
  theta_second_moment_run: 1.8396377511431274
  underflow_fraction:
    mean: 0.0005499745316209823
    stderr: 8.751356929940562e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1224.2131147540983
    stderr: 5.71452538817316
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999856700676373
    stderr: 1.4329932362718528e-05
    samples: 61
  fraction_sticking:
    mean: 1.4329932362719248e-05
    stderr: 1.4329932362719233e-05
    samples: 61
  mean_normal_force:
    mean: 1318.0388830214395
    stderr: 65.91978884890517
    samples: 61
  mean_tangential_force:
    mean: 0.13180341720492017
    stderr: 0.006592061407094034
    samples: 61
  outside_fraction:
    mean: 8.063314869601446e-05
    stderr: 5.6991264019031095e-05
    samples: 61
  tangential_outside_fraction:
    mean: 8.063314869601446e-05
    stderr: 5.6991264019031095e-05
    samples: 61
  theta_second_moment:
    mean: 1.6076629208233237
    stderr: 0.006431966739271013
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1464.2459016393443
    stderr: 2.9229313583322156
    samples: 61
  fraction_frictionless:
    mean: 0.1640881758077181
    stderr: 0.002837430185471009
    samples: 61
  fraction_sliding:
    mean: 0.8359002713785939
    stderr: 0.0028394690994718395
    samples: 61
  fraction_sticking:
    mean: 1.1552813687773658e-05
    stderr: 1.1552813687773665e-05
    samples: 61
  mean_normal_force:
    mean: 1111.068615903291
    stderr: 58.63087127887052
    samples: 61
  mean_tangential_force:
    mean: 0.1110816839923731
    stderr: 0.005861634121996166
    samples: 61
  outside_fraction:
    mean: 0.10097525867838923
    stderr: 0.002099568600215731
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005504983067038354
    stderr: 9.73783779326847e-05
    samples: 61
  theta_second_moment:
    mean: 1.9305467835775154
    stderr: 0.011730110723261819
    samples: 61
  theta_second_moment_run: 2.204237239326199
  underflow_fraction:
    mean: 0.1004247453626946
    stderr: 0.002077302672248683
    samples: 61
mobilization:
  contacts:
    mean: 1224.2131147540983
    stderr: 5.71452538817316
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999856700676373
    stderr: 1.4329932362718528e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999856700676373
    stderr: 1.4329932362718528e-05
    samples: 61
  sticking_fraction:
    mean: 1.4329932362719248e-05
    stderr: 1.4329932362719233e-05
    samples: 61
physics:
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 4.95896e-05)
  contact_stiffness: 1.0e+07
  contact_time: 0.000101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.44444e-05 (viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 898 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00997097 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.01663e-05"
  timestep_changes: 0 changes
  timestep_limit: 1.01663e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.63"
rheology:
  N1:
    mean: -8.180049128700212
    stderr: 12.41731907474808
    samples: 301
  N2:
    mean: -43.507865018069104
    stderr: 7.4913828707199945
    samples: 301
  eta_s:
    mean: 260.7027044435269
    stderr: 10.846656225098403
    samples: 301
  eta_s_contact:
    mean: 253.6833626110247
    stderr: 10.840819810001264
    samples: 301
  eta_s_kinetic:
    mean: -0.004899016276798873
    stderr: 0.00028592872763762834
    samples: 301
  eta_s_lubrication:
    mean: 4.449240848779072
    stderr: 0.1251063995369755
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
    mean: 0.0006947550507061023
    stderr: 3.189010652267079e-05
    samples: 301
  mean_overlap:
    mean: 0.00013658127131581493
    stderr: 6.127878940435048e-06
    samples: 301
  particle_pressure:
    mean: 1084.3373582968163
    stderr: 53.083462074638014
    samples: 301
  shear_stress:
    mean: 260.7027044435269
    stderr: 10.846656225098403
    samples: 301
  stress_contact:
    xx:
      mean: -1103.36865826696
      stderr: 53.73692640891694
      samples: 301
    xy:
      mean: 253.6833626110247
      stderr: 10.840819810001264
      samples: 301
    xz:
      mean: -8.29196512063931
      stderr: 2.631961501807391
      samples: 301
    yy:
      mean: -1096.2359623416774
      stderr: 54.60194789270549
      samples: 301
    yz:
      mean: 9.72358416089991
      stderr: 4.427971438360087
      samples: 301
    zz:
      mean: -1052.7814490421313
      stderr: 51.431403322065634
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.05349135951517245
      stderr: 0.0019535634084797237
      samples: 301
    xy:
      mean: -0.004899016276798873
      stderr: 0.00028592872763762834
      samples: 301
    xz:
      mean: -6.513691734702796e-06
      stderr: 0.0004045050345432612
      samples: 301
    yy:
      mean: -0.0531119836532857
      stderr: 0.0018677656399975183
      samples: 301
    yz:
      mean: -0.0001353135483870928
      stderr: 0.00028176497840758975
      samples: 301
    zz:
      mean: -0.04947501870323347
      stderr: 0.0018965085023226443
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.8711964288313523
      stderr: 0.22745375773917595
      samples: 301
    xy:
      mean: 4.449240848779072
      stderr: 0.1251063995369755
      samples: 301
    xz:
      mean: -0.0812158134906377
      stderr: 0.13049524851785355
      samples: 301
    yy:
      mean: 0.17577739872551812
      stderr: 0.2493351302920489
      samples: 301
    yz:
      mean: -0.2232625228747186
      stderr: 0.12163073599251709
      samples: 301
    zz:
      mean: 0.22549215229795075
      stderr: 0.2137234220383963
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
      mean: -1104.293346055306
      stderr: 53.74791734031984
      samples: 301
    xy:
      mean: 260.7027044435269
      stderr: 10.846656225098403
      samples: 301
    xz:
      mean: -8.373187447821685
      stderr: 2.6417718093963267
      samples: 301
    yy:
      mean: -1096.1132969266057
      stderr: 54.61865258650262
      samples: 301
    yz:
      mean: 9.500186324476807
      stderr: 4.439479251773602
      samples: 301
    zz:
      mean: -1052.6054319085358
      stderr: 51.43552467392061
      samples: 301
run:
  dt: 1.0166329504840938e-05
  events: 301
  final_strain: 7.000005847899218
  output: /work/runs/hs-work/knobs/point-0002.h5
  particle_steps_per_second: 2935015.6999189244
  particles: 500
  seed: 1
  status: complete
  steps: 688548
  wall_seconds: 117.298861471

