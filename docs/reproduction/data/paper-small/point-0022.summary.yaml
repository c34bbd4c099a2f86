coordination:
  Z:
    mean: 4.092677740863791
    stderr: 0.034242962841165535
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.5928598660203637
    stderr: 0.05113337344773753
    samples: 301
  Z_s0_s0:
    mean: 2.2850425721184404
    stderr: 0.026310862497031646
    samples: 301
  Z_s0_s1:
    mean: 1.3078172939019301
    stderr: 0.02733809734718925
    samples: 301
  Z_s1:
    mean: 5.457851936331627
    stderr: 0.04461364007030001
    samples: 301
  Z_s1_s0:
    mean: 3.5720979818515426
    stderr: 0.07466972857515841
    samples: 301
  Z_s1_s1:
    mean: 1.8857539544800914
    stderr: 0.01749972769987035
    samples: 301
  Z_sliding:
    mean: 2.427149501661131
    stderr: 0.009662231591347664
    samples: 301
  Z_sticking:
    mean: 1.6655282392026576
    stderr: 0.03667267723979865
    samples: 301
  Z_within_gap_min:
    mean: 4.911375415282391
    stderr: 0.03926363459759902
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 1023.1694352159468
    stderr: 8.560740710291386
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 4.092677740863791
    stderr: 0.034242962841165535
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.5928598660203637
    stderr: 0.05113337344773753
    samples: 301
  Z_s0_s0:
    mean: 2.2850425721184404
    stderr: 0.026310862497031646
    samples: 301
  Z_s0_s1:
    mean: 1.3078172939019301
    stderr: 0.02733809734718925
    samples: 301
  Z_s1:
    mean: 5.457851936331627
    stderr: 0.04461364007030001
    samples: 301
  Z_s1_s0:
    mean: 3.5720979818515426
    stderr: 0.07466972857515841
    samples: 301
  Z_s1_s1:
    mean: 1.8857539544800914
    stderr: 0.01749972769987035
    samples: 301
  Z_sliding:
    mean: 2.427149501661131
    stderr: 0.009662231591347664
    samples: 301
  Z_sticking:
    mean: 1.6655282392026576
    stderr: 0.03667267723979865
    samples: 301
  Z_within_gap_min:
    mean: 4.911375415282391
    stderr: 0.03926363459759902
    samples: 301
  Z_without_rattlers:
    mean: 4.381042894480235
    stderr: 0.026610520591012186
    samples: 301
  contacts:
    mean: 1023.1694352159468
    stderr: 8.560740710291386
    samples: 301
  rattler_fraction:
    mean: 0.08658471760797339
    stderr: 0.005360276710078216
    samples: 301
force_distribution:
  contacts:
    mean: 1022.5245901639345
    stderr: 12.886732091630233
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.594542735511892
    stderr: 0.005289654398499345
    samples: 61
  fraction_sticking:
    mean: 0.405457264488108
    stderr: 0.0052896543984993424
    samples: 61
  mean_normal_force:
    mean: 1120.9792964809942
    stderr: 148.10348286201327
    samples: 61
  mean_tangential_force:
    mean: 165.43958365665657
    stderr: 21.29595940718707
    samples: 61
  outside_fraction:
    mean: 0.001562082753353158
    stderr: 0.0002526325162187323
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007660403182207258
    stderr: 0.00016435248239273398
    samples: 61
  theta_second_moment:
    mean: 1.8479209661360283
    stderr: 0.01844306479576477
    samples: 61
  theta_second_moment_run: 2.395034502300462
  underflow_fraction:
    mean: 0.000280571262959616
    stderr: 6.764603109713074e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1022.5245901639345
    stderr: 12.886732091630233
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.594542735511892
    stderr: 0.005289654398499345
    samples: 61
  fraction_sticking:
    mean: 0.405457264488108
    stderr: 0.0052896543984993424
    samples: 61
  mean_normal_force:
    mean: 1120.9704912119023
    stderr: 148.09651953272572
    samples: 61
  mean_tangential_force:
    mean: 165.43958365665657
    stderr: 21.29595940718707
    samples: 61
  outside_fraction:
    mean: 0.0012815114903935421
    stderr: 0.0002354154572545481
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007660403182207258
    stderr: 0.00016435248239273398
    samples: 61
  theta_second_moment:
    mean: 1.8478598085999498
    stderr: 0.018423835876655692
    samples: 61
  theta_second_moment_run: 2.394874348975243
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1229.295081967213
    stderr: 8.090599479801961
    samples: 61
  fraction_frictionless:
    mean: 0.16853035356930182
    stderr: 0.005405668210986863
    samples: 61
  fraction_sliding:
    mean: 0.493904298760179
    stderr: 0.0032079325438843917
    samples: 61
  fraction_sticking:
    mean: 0.3375653476705191
    stderr: 0.008667606668075015
    samples: 61
  mean_normal_force:
    mean: 941.3743830567546
    stderr: 131.831995051058
    samples: 61
  mean_tangential_force:
    mean: 138.9097652298241
    stderr: 19.00598244115941
    samples: 61
  outside_fraction:
    mean: 0.1092071776203777
    stderr: 0.003658243819035449
    samples: 61
  tangential_outside_fraction:
    mean: 0.0026749852668964923
    stderr: 0.00032904837202826586
    samples: 61
  theta_second_moment:
    mean: 2.228944417575986
    stderr: 0.031215838696185372
    samples: 61
  theta_second_moment_run: 2.8812926478048606
  underflow_fraction:
    mean: 0.10565247691217344
    stderr: 0.0020213101484034958
    samples: 61
mobilization:
  contacts:
    mean: 1022.5245901639345
    stderr: 12.886732091630233
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.594542735511892
    stderr: 0.005289654398499345
    samples: 61
  sliding_fraction:
    mean: 0.594542735511892
    stderr: 0.005289654398499345
    samples: 61
  sticking_fraction:
    mean: 0.405457264488108
    stderr: 0.0052896543984993424
    samples: 61
physics:
  box: 8.66738 x 8.66738 x 8.66738 (Lees-Edwards offset 3.72448e-05)
  contact_stiffness: 9832846.14796873
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 9.83285e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 6.84947e-05 d_s (0.684947 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 410 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.96673e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.59"
rheology:
  N1:
    mean: 1.1330432126325574
    stderr: 18.489980910749402
    samples: 301
  N2:
    mean: -86.83748272278638
    stderr: 14.09341535874996
    samples: 301
  eta_s:
    mean: 309.99567815305494
    stderr: 30.18466308863836
    samples: 301
  eta_s_contact:
    mean: 300.71332989727483
    stderr: 30.20846101923887
    samples: 301
  eta_s_kinetic:
    mean: -0.00013582562576990717
    stderr: 0.00015493951525344686
    samples: 301
  eta_s_lubrication:
    mean: 6.8074840814059145
    stderr: 0.06661188705037432
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4750000000000072
    stderr: 4.4869129348949825e-15
    samples: 301
  max_overlap:
    mean: 0.0006877523570565893
    stderr: 6.52533615083786e-05
    samples: 301
  mean_overlap:
    mean: 0.00011325356805809981
    stderr: 1.1907522083831804e-05
    samples: 301
  particle_pressure:
    mean: 694.1842836413359
    stderr: 81.18914205154105
    samples: 301
  shear_stress:
    mean: 309.99567815305494
    stderr: 30.18466308863836
    samples: 301
  stress_contact:
    xx:
      mean: -721.6609914893513
      stderr: 82.5451446535944
      samples: 301
    xy:
      mean: 300.71332989727483
      stderr: 30.20846101923887
      samples: 301
    xz:
      mean: -3.4590874397401263
      stderr: 10.74302225568776
      samples: 301
    yy:
      mean: -723.7564063723028
      stderr: 87.21945173592962
      samples: 301
    yz:
      mean: -1.1531637329106004
      stderr: 4.34188936242177
      samples: 301
    zz:
      mean: -637.1078293466427
      stderr: 74.08067762745247
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.014479032078097647
      stderr: 0.0009186326875969151
      samples: 301
    xy:
      mean: -0.00013582562576990717
      stderr: 0.00015493951525344686
      samples: 301
    xz:
      mean: 0.00024285706075592644
      stderr: 0.00015445403892901132
      samples: 301
    yy:
      mean: -0.013753097103460933
      stderr: 0.0007624389635223758
      samples: 301
    yz:
      mean: 0.00024056489883934765
      stderr: 0.0001491453808692736
      samples: 301
    zz:
      mean: -0.010835473891299791
      stderr: 0.00045274422392326344
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6992785524141272
      stderr: 0.11518769704819469
      samples: 301
    xy:
      mean: 6.8074840814059145
      stderr: 0.06661188705037432
      samples: 301
    xz:
      mean: 0.0007017010905278223
      stderr: 0.05548428324863567
      samples: 301
    yy:
      mean: 0.2623671829315279
      stderr: 0.11573124528623134
      samples: 301
    yz:
      mean: -0.002339069884773616
      stderr: 0.05941279633847966
      samples: 301
    zz:
      mean: 0.44835525684444333
      stderr: 0.11288927191354504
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
      mean: 1.4750000000000072
      stderr: 4.4869129348949825e-15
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
      mean: -722.3747490738434
      stderr: 82.5389114627745
      samples: 301
    xy:
      mean: 309.99567815305494
      stderr: 30.18466308863836
      samples: 301
    xz:
      mean: -3.4581428815888406
      stderr: 10.794087291464207
      samples: 301
    yy:
      mean: -723.5077922864754
      stderr: 87.21214626380079
      samples: 301
    yz:
      mean: -1.1552622378965332
      stderr: 4.333956382672659
      samples: 301
    zz:
      mean: -636.6703095636898
      stderr: 74.0574869236479
      samples: 301
run:
  dt: 1.0252376812462432e-05
  events: 301
  final_strain: 7.000004297125339
  output: results/point-0022.h5
  particle_steps_per_second: 2049867.855842425
  particles: 500
  seed: 1
  status: complete
  steps: 660600
  wall_seconds: 161.132337901

