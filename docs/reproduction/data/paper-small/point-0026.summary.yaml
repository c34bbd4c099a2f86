coordination:
  Z:
    mean: 2.2552159468438537
    stderr: 0.022731582596315907
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.9460632136956966
    stderr: 0.023227110187253205
    samples: 301
  Z_s0_s0:
    mean: 1.2198318900568226
    stderr: 0.018935742636062045
    samples: 301
  Z_s0_s1:
    mean: 0.7262313236388722
    stderr: 0.015732539078347776
    samples: 301
  Z_s1:
    mean: 3.099618188129123
    stderr: 0.03707460344584879
    samples: 301
  Z_s1_s0:
    mean: 1.9835870481479638
    stderr: 0.04297096494533795
    samples: 301
  Z_s1_s1:
    mean: 1.1160311399811558
    stderr: 0.06055232932139712
    samples: 301
  Z_sliding:
    mean: 1.00358803986711
    stderr: 0.007931964888766348
    samples: 301
  Z_sticking:
    mean: 1.2516279069767442
    stderr: 0.02373919904011095
    samples: 301
  Z_within_gap_min:
    mean: 3.102950166112954
    stderr: 0.02130185137408989
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 563.8039867109635
    stderr: 5.682895649078979
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.2552159468438537
    stderr: 0.022731582596315907
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.9460632136956966
    stderr: 0.023227110187253205
    samples: 301
  Z_s0_s0:
    mean: 1.2198318900568226
    stderr: 0.018935742636062045
    samples: 301
  Z_s0_s1:
    mean: 0.7262313236388722
    stderr: 0.015732539078347776
    samples: 301
  Z_s1:
    mean: 3.099618188129123
    stderr: 0.03707460344584879
    samples: 301
  Z_s1_s0:
    mean: 1.9835870481479638
    stderr: 0.04297096494533795
    samples: 301
  Z_s1_s1:
    mean: 1.1160311399811558
    stderr: 0.06055232932139712
    samples: 301
  Z_sliding:
    mean: 1.00358803986711
    stderr: 0.007931964888766348
    samples: 301
  Z_sticking:
    mean: 1.2516279069767442
    stderr: 0.02373919904011095
    samples: 301
  Z_within_gap_min:
    mean: 3.102950166112954
    stderr: 0.02130185137408989
    samples: 301
  Z_without_rattlers:
    mean: 2.8669785338565035
    stderr: 0.013834392357374123
    samples: 301
  contacts:
    mean: 563.8039867109635
    stderr: 5.682895649078979
    samples: 301
  rattler_fraction:
    mean: 0.3543455149501661
    stderr: 0.008344577541661166
    samples: 301
force_distribution:
  contacts:
    mean: 562.7704918032787
    stderr: 6.113752774780105
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.4431313512722237
    stderr: 0.0044079715524612765
    samples: 61
  fraction_sticking:
    mean: 0.5568686487277764
    stderr: 0.004407971552461274
    samples: 61
  mean_normal_force:
    mean: 78.74702974890414
    stderr: 2.4099644409947483
    samples: 61
  mean_tangential_force:
    mean: 24.1728620783353
    stderr: 0.6300635985477681
    samples: 61
  outside_fraction:
    mean: 0.004496734501060312
    stderr: 0.0006188452693961581
    samples: 61
  tangential_outside_fraction:
    mean: 0.0020033341048932124
    stderr: 0.00036606592015032285
    samples: 61
  theta_second_moment:
    mean: 2.0175436289146553
    stderr: 0.025349981677259825
    samples: 61
  theta_second_moment_run: 2.0932788216847484
  underflow_fraction:
    mean: 0.0018029509426497447
    stderr: 0.00024493535076161946
    samples: 61
force_distribution_contact:
  contacts:
    mean: 562.7704918032787
    stderr: 6.113752774780105
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.4431313512722237
    stderr: 0.0044079715524612765
    samples: 61
  fraction_sticking:
    mean: 0.5568686487277764
    stderr: 0.004407971552461274
    samples: 61
  mean_normal_force:
    mean: 78.71559026155428
    stderr: 2.394320495154193
    samples: 61
  mean_tangential_force:
    mean: 24.1728620783353
    stderr: 0.6300635985477681
    samples: 61
  outside_fraction:
    mean: 0.002663418146632045
    stderr: 0.0005171792112662637
    samples: 61
  tangential_outside_fraction:
    mean: 0.0020033341048932124
    stderr: 0.00036606592015032285
    samples: 61
  theta_second_moment:
    mean: 2.015474403175836
    stderr: 0.025359376241121303
    samples: 61
  theta_second_moment_run: 2.0896557421925843
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 774.639344262295
    stderr: 5.588242193505346
    samples: 61
  fraction_frictionless:
    mean: 0.27355619895308986
    stderr: 0.0027676114328640785
    samples: 61
  fraction_sliding:
    mean: 0.3217464393865786
    stderr: 0.0031215366892765137
    samples: 61
  fraction_sticking:
    mean: 0.4046973616603317
    stderr: 0.006416196161464568
    samples: 61
  mean_normal_force:
    mean: 57.196106435733995
    stderr: 1.798157233326322
    samples: 61
  mean_tangential_force:
    mean: 17.577875928593457
    stderr: 0.47689371402702374
    samples: 61
  outside_fraction:
    mean: 0.19008025691135205
    stderr: 0.0028963692259944386
    samples: 61
  tangential_outside_fraction:
    mean: 0.007973424769557471
    stderr: 0.0006028555378400802
    samples: 61
  theta_second_moment:
    mean: 2.8348013409011816
    stderr: 0.0418501916751794
    samples: 61
  theta_second_moment_run: 2.9301242493156114
  underflow_fraction:
    mean: 0.17923534097910912
    stderr: 0.002525943278965236
    samples: 61
mobilization:
  contacts:
    mean: 562.7704918032787
    stderr: 6.113752774780105
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.4431313512722237
    stderr: 0.0044079715524612765
    samples: 61
  sliding_fraction:
    mean: 0.4431313512722237
    stderr: 0.0044079715524612765
    samples: 61
  sticking_fraction:
    mean: 0.5568686487277764
    stderr: 0.004407971552461274
    samples: 61
physics:
  box: 9.28449 x 9.28449 x 9.28449 (Lees-Edwards offset 6.78575e-05)
  contact_stiffness: 502998.87482582673
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 502999 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000138915 d_s (1.38915 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 253 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.40971e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.48"
rheology:
  N1:
    mean: -2.8996339262545865
    stderr: 0.9493143587070312
    samples: 301
  N2:
    mean: -8.35886313589739
    stderr: 1.4873220777113498
    samples: 301
  eta_s:
    mean: 22.863006355724146
    stderr: 0.6026502589785773
    samples: 301
  eta_s_contact:
    mean: 17.45969695748161
    stderr: 0.6103945402875723
    samples: 301
  eta_s_kinetic:
    mean: 0.0010743788687147086
    stderr: 6.854434422456943e-05
    samples: 301
  eta_s_lubrication:
    mean: 3.202235019373817
    stderr: 0.02973683485464966
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.1999999999999929
    stderr: 3.589530347915986e-15
    samples: 301
  max_overlap:
    mean: 0.0010021856795041292
    stderr: 3.848820588324855e-05
    samples: 301
  mean_overlap:
    mean: 0.00015599202231217097
    stderr: 5.0417651011924206e-06
    samples: 301
  particle_pressure:
    mean: 21.776635866032308
    stderr: 0.8215948948138216
    samples: 301
  shear_stress:
    mean: 22.863006355724146
    stderr: 0.6026502589785773
    samples: 301
  stress_contact:
    xx:
      mean: -25.960398044518797
      stderr: 0.9194477143951588
      samples: 301
    xy:
      mean: 17.45969695748161
      stderr: 0.6103945402875723
      samples: 301
    xz:
      mean: -0.00611959230563942
      stderr: 0.20698826109946783
      samples: 301
    yy:
      mean: -23.857874507185883
      stderr: 1.0457605440834716
      samples: 301
    yz:
      mean: 0.031225948723034937
      stderr: 0.4349391805681448
      samples: 301
    zz:
      mean: -15.501902532699372
      stderr: 0.8588013043097125
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.004004891903778658
      stderr: 0.0001694120548197889
      samples: 301
    xy:
      mean: 0.0010743788687147086
      stderr: 6.854434422456943e-05
      samples: 301
    xz:
      mean: 5.4983823505292846e-05
      stderr: 3.5741095417584657e-05
      samples: 301
    yy:
      mean: -0.0038043626846799516
      stderr: 0.00010590938531504295
      samples: 301
    yz:
      mean: 1.2022308603651737e-05
      stderr: 3.187221590102858e-05
      samples: 301
    zz:
      mean: -0.0023928977568316583
      stderr: 0.00012959069030996223
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5316099257452528
      stderr: 0.042878911377485646
      samples: 301
    xy:
      mean: 3.202235019373817
      stderr: 0.02973683485464966
      samples: 301
    xz:
      mean: -0.00921026034200022
      stderr: 0.02469262687256939
      samples: 301
    yy:
      mean: 0.26529993395731616
      stderr: 0.047619072968251915
      samples: 301
    yz:
      mean: 0.005750112230624963
      stderr: 0.02797931845119636
      samples: 301
    zz:
      mean: 0.26677963044034475
      stderr: 0.050256708481135046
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
      mean: 1.1999999999999929
      stderr: 3.589530347915986e-15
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
      mean: -26.496012862167838
      stderr: 0.9197867460427559
      samples: 301
    xy:
      mean: 22.863006355724146
      stderr: 0.6026502589785773
      samples: 301
    xz:
      mean: -0.015274868824134332
      stderr: 0.21750392180014755
      samples: 301
    yy:
      mean: -23.596378935913233
      stderr: 1.0583281900948758
      samples: 301
    yz:
      mean: 0.03698808326226347
      stderr: 0.4432130947222407
      samples: 301
    zz:
      mean: -15.237515800015851
      stderr: 0.8829347847903694
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0026.h5
  particle_steps_per_second: 2655304.1118709054
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 61.773715209

