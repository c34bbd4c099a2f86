coordination:
  Z:
    mean: 5.484916943521593
    stderr: 0.015323515337847341
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.829039812646368
    stderr: 0.014244752433840798
    samples: 301
  Z_s0_s0:
    mean: 3.027812573752338
    stderr: 0.012952842259618116
    samples: 301
  Z_s0_s1:
    mean: 1.8012272388940336
    stderr: 0.00578215557646773
    samples: 301
  Z_s1:
    mean: 7.276342539792732
    stderr: 0.02664543916263689
    samples: 301
  Z_s1_s0:
    mean: 4.919769921158332
    stderr: 0.015793051798411853
    samples: 301
  Z_s1_s1:
    mean: 2.3565726186344023
    stderr: 0.03319812781911644
    samples: 301
  Z_sliding:
    mean: 5.4848504983388695
    stderr: 0.015317451831907913
    samples: 301
  Z_sticking:
    mean: 6.64451827242525e-05
    stderr: 2.9516423032483067e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.180943521594685
    stderr: 0.007862622794815899
    samples: 301
  Z_without_rattlers:
    mean: 5.647655149094107
    stderr: 0.013537552816436347
    samples: 301
  contacts:
    mean: 1371.2292358803986
    stderr: 3.83087883446185
    samples: 301
  rattler_fraction:
    mean: 0.1153222591362126
    stderr: 0.0030158142858741546
    samples: 301
coordination_frictional:
  Z:
    mean: 5.484916943521593
    stderr: 0.015323515337847341
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.829039812646368
    stderr: 0.014244752433840798
    samples: 301
  Z_s0_s0:
    mean: 3.027812573752338
    stderr: 0.012952842259618116
    samples: 301
  Z_s0_s1:
    mean: 1.8012272388940336
    stderr: 0.00578215557646773
    samples: 301
  Z_s1:
    mean: 7.276342539792732
    stderr: 0.02664543916263689
    samples: 301
  Z_s1_s0:
    mean: 4.919769921158332
    stderr: 0.015793051798411853
    samples: 301
  Z_s1_s1:
    mean: 2.3565726186344023
    stderr: 0.03319812781911644
    samples: 301
  Z_sliding:
    mean: 5.4848504983388695
    stderr: 0.015317451831907913
    samples: 301
  Z_sticking:
    mean: 6.64451827242525e-05
    stderr: 2.9516423032483067e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.180943521594685
    stderr: 0.007862622794815899
    samples: 301
  Z_without_rattlers:
    mean: 5.646529851582373
    stderr: 0.012263058464432071
    samples: 301
  contacts:
    mean: 1371.2292358803986
    stderr: 3.83087883446185
    samples: 301
  rattler_fraction:
    mean: 0.03285049833887046
    stderr: 0.0008146018464210377
    samples: 301
force_distribution:
  contacts:
    mean: 1372.8688524590164
    stderr: 6.017020916423969
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999882568462586
    stderr: 1.1743153741369681e-05
    samples: 61
  fraction_sticking:
    mean: 1.1743153741368781e-05
    stderr: 1.1743153741368775e-05
    samples: 61
  mean_normal_force:
    mean: 17002.866077881743
    stderr: 2811.280347637569
    samples: 61
  mean_tangential_force:
    mean: 1.7003130761432428
    stderr: 0.28111961696975163
    samples: 61
  outside_fraction:
    mean: 0.00022705059555656605
    stderr: 5.498640131938794e-05
    samples: 61
  tangential_outside_fraction:
    mean: 9.533331136937548e-05
    stderr: 3.573927057933262e-05
    samples: 61
  theta_second_moment:
    mean: 1.5892421901958171
    stderr: 0.005365249870807442
    samples: 61
  theta_second_moment_run: 2.1549882984215456
  underflow_fraction:
    mean: 0.0001317172841871906
    stderr: 3.627098237656293e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1372.8688524590164
    stderr: 6.017020916423969
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999882568462586
    stderr: 1.1743153741369681e-05
    samples: 61
  fraction_sticking:
    mean: 1.1743153741368781e-05
    stderr: 1.1743153741368775e-05
    samples: 61
  mean_normal_force:
    mean: 17003.30399968544
    stderr: 2811.231738913666
    samples: 61
  mean_tangential_force:
    mean: 1.7003130761432428
    stderr: 0.28111961696975163
    samples: 61
  outside_fraction:
    mean: 9.533331136937548e-05
    stderr: 3.573927057933262e-05
    samples: 61
  tangential_outside_fraction:
    mean: 9.533331136937548e-05
    stderr: 3.573927057933262e-05
    samples: 61
  theta_second_moment:
    mean: 1.5892354598253662
    stderr: 0.0053662901002253975
    samples: 61
  theta_second_moment_run: 2.1548789437491083
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1545.704918032787
    stderr: 3.03403094534623
    samples: 61
  fraction_frictionless:
    mean: 0.11195378470151889
    stderr: 0.0023439294324547554
    samples: 61
  fraction_sliding:
    mean: 0.8880357066814151
    stderr: 0.002343211601073242
    samples: 61
  fraction_sticking:
    mean: 1.0508617065994115e-05
    stderr: 1.0508617065994127e-05
    samples: 61
  mean_normal_force:
    mean: 15232.403795226886
    stderr: 2599.12459413822
    samples: 61
  mean_tangential_force:
    mean: 1.5232967777648119
    stderr: 0.25992843372523294
    samples: 61
  outside_fraction:
    mean: 0.06656386748523335
    stderr: 0.0014607352858396552
    samples: 61
  tangential_outside_fraction:
    mean: 0.00031938152944818406
    stderr: 8.561833838447953e-05
    samples: 61
  theta_second_moment:
    mean: 1.7910402624929014
    stderr: 0.008280641890253137
    samples: 61
  theta_second_moment_run: 2.426628290351167
  underflow_fraction:
    mean: 0.06624448595578515
    stderr: 0.0014416950106673834
    samples: 61
mobilization:
  contacts:
    mean: 1372.8688524590164
    stderr: 6.017020916423969
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999882568462586
    stderr: 1.1743153741369681e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999882568462586
    stderr: 1.1743153741369681e-05
    samples: 61
  sticking_fraction:
    mean: 1.1743153741368781e-05
    stderr: 1.1743153741368775e-05
    samples: 61
physics:
  box: 8.44432 x 8.44432 x 8.44432 (Lees-Edwards offset 7.64487e-06)
  contact_stiffness: 106450342.60423301
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.0645e+08 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000184893 d_s (1.84893 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 1838 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00993972 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.638"
rheology:
  N1:
    mean: 157.21811074191749
    stderr: 96.73744482345501
    samples: 301
  N2:
    mean: -428.79352570469376
    stderr: 84.32923463960549
    samples: 301
  eta_s:
    mean: 2484.640547268604
    stderr: 129.43027581487416
    samples: 301
  eta_s_contact:
    mean: 2471.8837344467242
    stderr: 129.56354431297802
    samples: 301
  eta_s_kinetic:
    mean: -0.026879356576893214
    stderr: 0.0025867766845860144
    samples: 301
  eta_s_lubrication:
    mean: 10.18869217845994
    stderr: 0.3585310440498828
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5950000000000122
    stderr: 7.691850745534256e-15
    samples: 301
  max_overlap:
    mean: 0.0007570359568208171
    stderr: 4.718536584937662e-05
    samples: 301
  mean_overlap:
    mean: 0.00015216743532865126
    stderr: 9.069207891210352e-06
    samples: 301
  particle_pressure:
    mean: 14488.292367372944
    stderr: 897.898088502472
    samples: 301
  shear_stress:
    mean: 2484.640547268604
    stderr: 129.43027581487416
    samples: 301
  stress_contact:
    xx:
      mean: -14525.631184674297
      stderr: 909.9389744118174
      samples: 301
    xy:
      mean: 2471.8837344467242
      stderr: 129.56354431297802
      samples: 301
    xz:
      mean: -54.66603586377844
      stderr: 37.83570884224487
      samples: 301
    yy:
      mean: -14683.285843940068
      stderr: 909.5324750476329
      samples: 301
    yz:
      mean: -70.90259029211214
      stderr: 38.95632661581425
      samples: 301
    zz:
      mean: -14254.4478381119
      stderr: 878.3131379064978
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.2287048638831959
      stderr: 0.011970089840253526
      samples: 301
    xy:
      mean: -0.026879356576893214
      stderr: 0.0025867766845860144
      samples: 301
    xz:
      mean: -0.0004948342469950863
      stderr: 0.0011509879861409998
      samples: 301
    yy:
      mean: -0.22648421008373382
      stderr: 0.012516137569305762
      samples: 301
    yz:
      mean: 0.001505364602480164
      stderr: 0.0013819743628781403
      samples: 301
    zz:
      mean: -0.22107964794464774
      stderr: 0.012264413223918769
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5515792417132063
      stderr: 0.5971847397637081
      samples: 301
    xy:
      mean: 10.18869217845994
      stderr: 0.3585310440498828
      samples: 301
    xz:
      mean: 0.5535003987304372
      stderr: 0.3403319493267544
      samples: 301
    yy:
      mean: -0.11725137167064344
      stderr: 0.5904135450391254
      samples: 301
    yz:
      mean: -0.3181691149361874
      stderr: 0.37055568925627896
      samples: 301
    zz:
      mean: -0.16713605726902345
      stderr: 0.5136241028952685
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
      mean: 1.5950000000000122
      stderr: 7.691850745534256e-15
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
      mean: -14526.411468779888
      stderr: 909.7645686118084
      samples: 301
    xy:
      mean: 2484.640547268604
      stderr: 129.43027581487416
      samples: 301
    xz:
      mean: -54.11303029929499
      stderr: 37.82554312197535
      samples: 301
    yy:
      mean: -14683.629579521814
      stderr: 909.4365713787703
      samples: 301
    yz:
      mean: -71.21925404244595
      stderr: 39.01257104985672
      samples: 301
    zz:
      mean: -14254.836053817118
      stderr: 878.3009443381794
      samples: 301
run:
  dt: 3.115951217944662e-06
  events: 301
  final_strain: 7.000000905361892
  output: results/point-0075.h5
  particle_steps_per_second: 1745661.9577728587
  particles: 500
  seed: 1
  status: complete
  steps: 2184660
  wall_seconds: 625.739705867

