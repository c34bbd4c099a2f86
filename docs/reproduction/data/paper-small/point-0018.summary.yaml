coordination:
  Z:
    mean: 2.3122923588039868
    stderr: 0.02345916447587188
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.0193253816967127
    stderr: 0.018585455480868904
    samples: 301
  Z_s0_s0:
    mean: 1.2858958299293781
    stderr: 0.01455088163465181
    samples: 301
  Z_s0_s1:
    mean: 0.733429551767333
    stderr: 0.01853094758911647
    samples: 301
  Z_s1:
    mean: 3.112485744037289
    stderr: 0.02448954567208066
    samples: 301
  Z_s1_s0:
    mean: 2.0032478802003277
    stderr: 0.050614379235944924
    samples: 301
  Z_s1_s1:
    mean: 1.109237863836961
    stderr: 0.019754095026431776
    samples: 301
  Z_sliding:
    mean: 1.8923720930232542
    stderr: 0.02684906262744291
    samples: 301
  Z_sticking:
    mean: 0.419920265780731
    stderr: 0.011847416991459603
    samples: 301
  Z_within_gap_min:
    mean: 3.273169435215947
    stderr: 0.038129628707667285
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 578.0730897009967
    stderr: 5.864791118967967
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.3122923588039868
    stderr: 0.02345916447587188
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.0193253816967127
    stderr: 0.018585455480868904
    samples: 301
  Z_s0_s0:
    mean: 1.2858958299293781
    stderr: 0.01455088163465181
    samples: 301
  Z_s0_s1:
    mean: 0.733429551767333
    stderr: 0.01853094758911647
    samples: 301
  Z_s1:
    mean: 3.112485744037289
    stderr: 0.02448954567208066
    samples: 301
  Z_s1_s0:
    mean: 2.0032478802003277
    stderr: 0.050614379235944924
    samples: 301
  Z_s1_s1:
    mean: 1.109237863836961
    stderr: 0.019754095026431776
    samples: 301
  Z_sliding:
    mean: 1.8923720930232542
    stderr: 0.02684906262744291
    samples: 301
  Z_sticking:
    mean: 0.419920265780731
    stderr: 0.011847416991459603
    samples: 301
  Z_within_gap_min:
    mean: 3.273169435215947
    stderr: 0.038129628707667285
    samples: 301
  Z_without_rattlers:
    mean: 2.8970288369897874
    stderr: 0.013195364133956963
    samples: 301
  contacts:
    mean: 578.0730897009967
    stderr: 5.864791118967967
    samples: 301
  rattler_fraction:
    mean: 0.35458471760797294
    stderr: 0.008415568403909347
    samples: 301
force_distribution:
  contacts:
    mean: 577.9672131147541
    stderr: 3.2304053163463173
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.8180083049968044
    stderr: 0.004893006177840821
    samples: 61
  fraction_sticking:
    mean: 0.18199169500319556
    stderr: 0.004893006177840824
    samples: 61
  mean_normal_force:
    mean: 48.039364607033136
    stderr: 1.992893998616083
    samples: 61
  mean_tangential_force:
    mean: 8.333237849147054
    stderr: 0.3145485851527386
    samples: 61
  outside_fraction:
    mean: 0.004759900991769592
    stderr: 0.0005113401332636257
    samples: 61
  tangential_outside_fraction:
    mean: 0.0020571164426551733
    stderr: 0.0003191507581744554
    samples: 61
  theta_second_moment:
    mean: 1.9908897641480818
    stderr: 0.017357014934353848
    samples: 61
  theta_second_moment_run: 2.0641717955709864
  underflow_fraction:
    mean: 0.0019488853481475432
    stderr: 0.00022064343414345724
    samples: 61
force_distribution_contact:
  contacts:
    mean: 577.9672131147541
    stderr: 3.2304053163463173
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.8180083049968044
    stderr: 0.004893006177840821
    samples: 61
  fraction_sticking:
    mean: 0.18199169500319556
    stderr: 0.004893006177840824
    samples: 61
  mean_normal_force:
    mean: 48.04332226194358
    stderr: 2.0087620205543337
    samples: 61
  mean_tangential_force:
    mean: 8.333237849147054
    stderr: 0.3145485851527386
    samples: 61
  outside_fraction:
    mean: 0.0027815897987880623
    stderr: 0.0004270588190963578
    samples: 61
  tangential_outside_fraction:
    mean: 0.0020571164426551733
    stderr: 0.0003191507581744554
    samples: 61
  theta_second_moment:
    mean: 1.9876611953597165
    stderr: 0.017302107403844278
    samples: 61
  theta_second_moment_run: 2.0614988299011263
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 818.0491803278688
    stderr: 6.656530352640965
    samples: 61
  fraction_frictionless:
    mean: 0.2934536605633021
    stderr: 0.002719205902042375
    samples: 61
  fraction_sliding:
    mean: 0.5778568685934894
    stderr: 0.002528123428655155
    samples: 61
  fraction_sticking:
    mean: 0.1286894708432086
    stderr: 0.0045654058243056505
    samples: 61
  mean_normal_force:
    mean: 34.02358285969349
    stderr: 1.5978562902074835
    samples: 61
  mean_tangential_force:
    mean: 5.899623448657372
    stderr: 0.2590228261447882
    samples: 61
  outside_fraction:
    mean: 0.20642787435906465
    stderr: 0.0024944904491179753
    samples: 61
  tangential_outside_fraction:
    mean: 0.008990387940239165
    stderr: 0.0006227251475105762
    samples: 61
  theta_second_moment:
    mean: 2.915952134238448
    stderr: 0.028249419402103383
    samples: 61
  theta_second_moment_run: 3.0102126715555935
  underflow_fraction:
    mean: 0.19557421594354646
    stderr: 0.0023600226290329505
    samples: 61
mobilization:
  contacts:
    mean: 577.9672131147541
    stderr: 3.2304053163463173
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.8180083049968044
    stderr: 0.004893006177840821
    samples: 61
  sliding_fraction:
    mean: 0.8180083049968044
    stderr: 0.004893006177840821
    samples: 61
  sticking_fraction:
    mean: 0.18199169500319556
    stderr: 0.004893006177840824
    samples: 61
physics:
  box: 9.159 x 9.159 x 9.159 (Lees-Edwards offset 6.69404e-05)
  contact_stiffness: 365579.8868824728
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 365580 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000129726 d_s (1.29726 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 232 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.11084e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.5"
rheology:
  N1:
    mean: -2.026267060207514
    stderr: 0.6833129066854144
    samples: 301
  N2:
    mean: -5.117273998074952
    stderr: 0.383901595311839
    samples: 301
  eta_s:
    mean: 16.797217375720635
    stderr: 0.41959623058742596
    samples: 301
  eta_s_contact:
    mean: 10.615612121797692
    stderr: 0.42477045115999607
    samples: 301
  eta_s_kinetic:
    mean: 0.0008452026435417504
    stderr: 3.568275819872384e-05
    samples: 301
  eta_s_lubrication:
    mean: 3.930760051279399
    stderr: 0.028548770719112184
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.2499999999999998
    stderr: 1.2819751242557092e-16
    samples: 301
  max_overlap:
    mean: 0.0008626700721914891
    stderr: 4.257678969890301e-05
    samples: 301
  mean_overlap:
    mean: 0.00013087018769360501
    stderr: 4.305604039678883e-06
    samples: 301
  particle_pressure:
    mean: 14.099071222910053
    stderr: 0.5415352471581116
    samples: 301
  shear_stress:
    mean: 16.797217375720635
    stderr: 0.41959623058742596
    samples: 301
  stress_contact:
    xx:
      mean: -16.51192036104094
      stderr: 0.4817151020178462
      samples: 301
    xy:
      mean: 10.615612121797692
      stderr: 0.42477045115999607
      samples: 301
    xz:
      mean: -0.11434005307303849
      stderr: 0.13755141419519706
      samples: 301
    yy:
      mean: -15.323188057744058
      stderr: 0.7532247684541964
      samples: 301
    yz:
      mean: 0.15426329784898846
      stderr: 0.262322634461663
      samples: 301
    zz:
      mean: -10.395164325571416
      stderr: 0.38159836804527847
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.002831484950951145
      stderr: 0.00013860253554636988
      samples: 301
    xy:
      mean: 0.0008452026435417504
      stderr: 3.568275819872384e-05
      samples: 301
    xz:
      mean: -2.029991581564477e-05
      stderr: 3.550932420541717e-05
      samples: 301
    yy:
      mean: -0.0028021798184563397
      stderr: 8.779913437388617e-05
      samples: 301
    yz:
      mean: 8.132689584942094e-06
      stderr: 3.338468611807161e-05
      samples: 301
    zz:
      mean: -0.0016567244782637362
      stderr: 8.632106692664192e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6409220830814979
      stderr: 0.048347118095582474
      samples: 301
    xy:
      mean: 3.930760051279399
      stderr: 0.028548770719112184
      samples: 301
    xz:
      mean: -0.006125138315477391
      stderr: 0.025089979475662282
      samples: 301
    yy:
      mean: 0.19658336869662674
      stderr: 0.06412313039367026
      samples: 301
    yz:
      mean: 0.042092886664378
      stderr: 0.02451868251396638
      samples: 301
    zz:
      mean: 0.3846881792587573
      stderr: 0.03595967833213956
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
      mean: 1.2499999999999998
      stderr: 1.2819751242557092e-16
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
      mean: -17.15567392907339
      stderr: 0.5004596803766939
      samples: 301
    xy:
      mean: 16.797217375720635
      stderr: 0.41959623058742596
      samples: 301
    xz:
      mean: -0.1204854913043314
      stderr: 0.14459629558551065
      samples: 301
    yy:
      mean: -15.129406868865871
      stderr: 0.7691302131268558
      samples: 301
    yz:
      mean: 0.19636431720295108
      stderr: 0.26059299056728336
      samples: 301
    zz:
      mean: -10.012132870790927
      stderr: 0.3962215138990969
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0018.h5
  particle_steps_per_second: 2663120.3077591863
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 61.592410798

