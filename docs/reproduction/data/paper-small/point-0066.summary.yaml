coordination:
  Z:
    mean: 2.9758538205980085
    stderr: 0.020373589231351227
    samples: 301
  Z_frictionless:
    mean: 0.5588970099667775
    stderr: 0.018235941269240438
    samples: 301
  Z_s0:
    mean: 2.5804876277617423
    stderr: 0.01972076691234435
    samples: 301
  Z_s0_s0:
    mean: 1.6043970008895672
    stderr: 0.018927062958231124
    samples: 301
  Z_s0_s1:
    mean: 0.9760906268721743
    stderr: 0.01474140407924542
    samples: 301
  Z_s1:
    mean: 4.055734615956759
    stderr: 0.031253208687364094
    samples: 301
  Z_s1_s0:
    mean: 2.666038577874746
    stderr: 0.04026383502241654
    samples: 301
  Z_s1_s1:
    mean: 1.3896960380820156
    stderr: 0.031693222495570286
    samples: 301
  Z_sliding:
    mean: 0.5991627906976746
    stderr: 0.015515043072826605
    samples: 301
  Z_sticking:
    mean: 1.8177940199335565
    stderr: 0.026743283763070117
    samples: 301
  Z_within_gap_min:
    mean: 3.8985382059800635
    stderr: 0.014530824452788865
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 743.9634551495017
    stderr: 5.093397307837818
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.9758538205980085
    stderr: 0.020373589231351227
    samples: 301
  Z_frictionless:
    mean: 0.5588970099667775
    stderr: 0.018235941269240438
    samples: 301
  Z_s0:
    mean: 2.5804876277617423
    stderr: 0.01972076691234435
    samples: 301
  Z_s0_s0:
    mean: 1.6043970008895672
    stderr: 0.018927062958231124
    samples: 301
  Z_s0_s1:
    mean: 0.9760906268721743
    stderr: 0.01474140407924542
    samples: 301
  Z_s1:
    mean: 4.055734615956759
    stderr: 0.031253208687364094
    samples: 301
  Z_s1_s0:
    mean: 2.666038577874746
    stderr: 0.04026383502241654
    samples: 301
  Z_s1_s1:
    mean: 1.3896960380820156
    stderr: 0.031693222495570286
    samples: 301
  Z_sliding:
    mean: 0.5991627906976746
    stderr: 0.015515043072826605
    samples: 301
  Z_sticking:
    mean: 1.8177940199335565
    stderr: 0.026743283763070117
    samples: 301
  Z_within_gap_min:
    mean: 3.8985382059800635
    stderr: 0.014530824452788865
    samples: 301
  Z_without_rattlers:
    mean: 3.4654229202331095
    stderr: 0.016229549029485386
    samples: 301
  contacts:
    mean: 743.9634551495017
    stderr: 5.093397307837818
    samples: 301
  rattler_fraction:
    mean: 0.20344186046511625
    stderr: 0.004381054243914239
    samples: 301
force_distribution:
  contacts:
    mean: 743.4098360655738
    stderr: 6.070958166717087
    samples: 61
  fraction_frictionless:
    mean: 0.187388074170058
    stderr: 0.008468713613074635
    samples: 61
  fraction_sliding:
    mean: 0.20279840416852268
    stderr: 0.004428337411975222
    samples: 61
  fraction_sticking:
    mean: 0.6098135216614194
    stderr: 0.006247390066282612
    samples: 61
  mean_normal_force:
    mean: 329.73221779569604
    stderr: 14.739175349345736
    samples: 61
  mean_tangential_force:
    mean: 90.80713999017203
    stderr: 3.9193731302424473
    samples: 61
  outside_fraction:
    mean: 0.001992250429138364
    stderr: 0.0002641648550476826
    samples: 61
  tangential_outside_fraction:
    mean: 0.001655597174024091
    stderr: 0.00025810078173147034
    samples: 61
  theta_second_moment:
    mean: 1.9007463785400034
    stderr: 0.012598933096841894
    samples: 61
  theta_second_moment_run: 2.1133584283444584
  underflow_fraction:
    mean: 0.0006829064198031398
    stderr: 0.00014419308798467332
    samples: 61
force_distribution_contact:
  contacts:
    mean: 743.4098360655738
    stderr: 6.070958166717087
    samples: 61
  fraction_frictionless:
    mean: 0.187388074170058
    stderr: 0.008468713613074635
    samples: 61
  fraction_sliding:
    mean: 0.20279840416852268
    stderr: 0.004428337411975222
    samples: 61
  fraction_sticking:
    mean: 0.6098135216614194
    stderr: 0.006247390066282612
    samples: 61
  mean_normal_force:
    mean: 329.70777570170077
    stderr: 14.75846524954615
    samples: 61
  mean_tangential_force:
    mean: 90.80713999017203
    stderr: 3.9193731302424473
    samples: 61
  outside_fraction:
    mean: 0.0013314375977758585
    stderr: 0.0002342579262884223
    samples: 61
  tangential_outside_fraction:
    mean: 0.001655597174024091
    stderr: 0.00025810078173147034
    samples: 61
  theta_second_moment:
    mean: 1.900470700926723
    stderr: 0.012652190467775899
    samples: 61
  theta_second_moment_run: 2.113672322603861
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 974.4918032786885
    stderr: 4.215904808559241
    samples: 61
  fraction_frictionless:
    mean: 0.3794808962662219
    stderr: 0.008801577835084479
    samples: 61
  fraction_sliding:
    mean: 0.15490851395269753
    stderr: 0.0031770358029916774
    samples: 61
  fraction_sticking:
    mean: 0.46561058978108055
    stderr: 0.006408879445898887
    samples: 61
  mean_normal_force:
    mean: 252.9100340454419
    stderr: 12.081383672789018
    samples: 61
  mean_tangential_force:
    mean: 69.63321615489106
    stderr: 3.2236559020298126
    samples: 61
  outside_fraction:
    mean: 0.15183696990802031
    stderr: 0.0026418123826331026
    samples: 61
  tangential_outside_fraction:
    mean: 0.006318785200149272
    stderr: 0.0005004276397822837
    samples: 61
  theta_second_moment:
    mean: 2.5071892497378676
    stderr: 0.02522477186877744
    samples: 61
  theta_second_moment_run: 2.7783400059942656
  underflow_fraction:
    mean: 0.1461987548157321
    stderr: 0.002361018962744875
    samples: 61
mobilization:
  contacts:
    mean: 743.4098360655738
    stderr: 6.070958166717087
    samples: 61
  frictional_fraction:
    mean: 0.8126119258299418
    stderr: 0.008468713613074639
    samples: 61
  mobilized_fraction:
    mean: 0.20279840416852268
    stderr: 0.004428337411975222
    samples: 61
  sliding_fraction:
    mean: 0.20279840416852268
    stderr: 0.004428337411975222
    samples: 61
  sticking_fraction:
    mean: 0.6098135216614194
    stderr: 0.006247390066282612
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 9.37554e-07)
  contact_stiffness: 3336741.8815889284
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.33674e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 6.13636e-05 d_s (0.613636 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 331 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.64998e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.54"
rheology:
  N1:
    mean: -10.618675810956347
    stderr: 4.988425440057833
    samples: 301
  N2:
    mean: -31.592225023199777
    stderr: 4.458582263999323
    samples: 301
  eta_s:
    mean: 89.24012115494749
    stderr: 3.064176840542699
    samples: 301
  eta_s_contact:
    mean: 82.14459809031031
    stderr: 3.0779930600211904
    samples: 301
  eta_s_kinetic:
    mean: 0.0007117740417801726
    stderr: 8.092355108787013e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.7448112905953135
    stderr: 0.04780719381839253
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3500000000000059
    stderr: 3.589530347915986e-15
    samples: 301
  max_overlap:
    mean: 0.0005929862385820137
    stderr: 2.3368001604422823e-05
    samples: 301
  mean_overlap:
    mean: 9.9003606857608e-05
    stderr: 3.881715477777479e-06
    samples: 301
  particle_pressure:
    mean: 136.24300087628103
    stderr: 6.167269935019783
    samples: 301
  shear_stress:
    mean: 89.24012115494749
    stderr: 3.064176840542699
    samples: 301
  stress_contact:
    xx:
      mean: -153.1782970795283
      stderr: 6.773608609985713
      samples: 301
    xy:
      mean: 82.14459809031031
      stderr: 3.0779930600211904
      samples: 301
    xz:
      mean: -1.741480759483499
      stderr: 0.9176846772697225
      samples: 301
    yy:
      mean: -143.5399016904183
      stderr: 6.1865688662822516
      samples: 301
    yz:
      mean: -0.28374921902922823
      stderr: 0.9124686096845656
      samples: 301
    zz:
      mean: -112.00483759538994
      stderr: 5.872291729841005
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.008961490091516448
      stderr: 0.0005542665818289201
      samples: 301
    xy:
      mean: 0.0007117740417801726
      stderr: 8.092355108787013e-05
      samples: 301
    xz:
      mean: -4.947001919564787e-05
      stderr: 9.612625860618597e-05
      samples: 301
    yy:
      mean: -0.008379001853604592
      stderr: 0.00024493130417738715
      samples: 301
    yz:
      mean: -5.882684923633835e-05
      stderr: 9.973382235261758e-05
      samples: 301
    zz:
      mean: -0.006144729883713138
      stderr: 0.00036846225470385865
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6656011883654306
      stderr: 0.07642770278621487
      samples: 301
    xy:
      mean: 4.7448112905953135
      stderr: 0.04780719381839253
      samples: 301
    xz:
      mean: -0.012030952236343952
      stderr: 0.03791234518503333
      samples: 301
    yy:
      mean: 0.3140967452432184
      stderr: 0.0681639935983006
      samples: 301
    yz:
      mean: -0.0005905229253133239
      stderr: 0.05392702600749077
      samples: 301
    zz:
      mean: 0.3690234014446065
      stderr: 0.07102702251213092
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
      mean: 1.3500000000000059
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
      mean: -153.85285975798527
      stderr: 6.783579993695004
      samples: 301
    xy:
      mean: 89.24012115494749
      stderr: 3.064176840542699
      samples: 301
    xz:
      mean: -1.753561181739036
      stderr: 0.9294804666819525
      samples: 301
    yy:
      mean: -143.2341839470288
      stderr: 6.1984947282888365
      samples: 301
    yz:
      mean: -0.2843985688037782
      stderr: 0.9248412480138756
      samples: 301
    zz:
      mean: -111.64195892382901
      stderr: 5.881322139920649
      samples: 301
run:
  dt: 1.7599603163548304e-05
  events: 301
  final_strain: 7.000000105025536
  output: results/point-0066.h5
  particle_steps_per_second: 1995569.263791162
  particles: 500
  seed: 1
  status: complete
  steps: 391763
  wall_seconds: 98.15820656

