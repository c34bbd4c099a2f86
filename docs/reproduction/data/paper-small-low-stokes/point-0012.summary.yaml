coordination:
  Z:
    mean: 2.9370066225165545
    stderr: 0.019949585782053757
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.533112582781457
    stderr: 0.014627659775909001
    samples: 151
  Z_s0_s0:
    mean: 1.5657004306445186
    stderr: 0.015297948621387078
    samples: 151
  Z_s0_s1:
    mean: 0.9674121521369373
    stderr: 0.012989978242969805
    samples: 151
  Z_s1:
    mean: 4.040179895225857
    stderr: 0.03869740331794516
    samples: 151
  Z_s1_s0:
    mean: 2.6423346841949193
    stderr: 0.03548008982781309
    samples: 151
  Z_s1_s1:
    mean: 1.397845211030938
    stderr: 0.04503226788798633
    samples: 151
  Z_sliding:
    mean: 0.03358940397350991
    stderr: 0.0008911272977337976
    samples: 151
  Z_sticking:
    mean: 2.903417218543045
    stderr: 0.01982952316624245
    samples: 151
  Z_within_gap_min:
    mean: 3.654357615894039
    stderr: 0.0186814839210322
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 734.2516556291391
    stderr: 4.9873964455134265
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 2.9370066225165545
    stderr: 0.019949585782053757
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.533112582781457
    stderr: 0.014627659775909001
    samples: 151
  Z_s0_s0:
    mean: 1.5657004306445186
    stderr: 0.015297948621387078
    samples: 151
  Z_s0_s1:
    mean: 0.9674121521369373
    stderr: 0.012989978242969805
    samples: 151
  Z_s1:
    mean: 4.040179895225857
    stderr: 0.03869740331794516
    samples: 151
  Z_s1_s0:
    mean: 2.6423346841949193
    stderr: 0.03548008982781309
    samples: 151
  Z_s1_s1:
    mean: 1.397845211030938
    stderr: 0.04503226788798633
    samples: 151
  Z_sliding:
    mean: 0.03358940397350991
    stderr: 0.0008911272977337976
    samples: 151
  Z_sticking:
    mean: 2.903417218543045
    stderr: 0.01982952316624245
    samples: 151
  Z_within_gap_min:
    mean: 3.654357615894039
    stderr: 0.0186814839210322
    samples: 151
  Z_without_rattlers:
    mean: 3.3997785605557542
    stderr: 0.019754150834168902
    samples: 151
  contacts:
    mean: 734.2516556291391
    stderr: 4.9873964455134265
    samples: 151
  rattler_fraction:
    mean: 0.18182781456953648
    stderr: 0.004099531167286046
    samples: 151
force_distribution:
  contacts:
    mean: 731.741935483871
    stderr: 8.367908952678981
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.011242919179003039
    stderr: 0.0006815890542118808
    samples: 31
  fraction_sticking:
    mean: 0.9887570808209969
    stderr: 0.0006815890542118826
    samples: 31
  mean_normal_force:
    mean: 834.4223459424452
    stderr: 120.77186996834463
    samples: 31
  mean_tangential_force:
    mean: 351.1302202292217
    stderr: 51.63671113708039
    samples: 31
  outside_fraction:
    mean: 0.0010585452929365172
    stderr: 0.0003323037910329331
    samples: 31
  tangential_outside_fraction:
    mean: 0.0005263226707785646
    stderr: 0.00022003995174091866
    samples: 31
  theta_second_moment:
    mean: 1.7650555798406882
    stderr: 0.01719329023759965
    samples: 31
  theta_second_moment_run: 2.0951993522601993
  underflow_fraction:
    mean: 0.0005738217264663485
    stderr: 0.00017353148298982036
    samples: 31
force_distribution_contact:
  contacts:
    mean: 731.741935483871
    stderr: 8.367908952678981
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.011242919179003039
    stderr: 0.0006815890542118808
    samples: 31
  fraction_sticking:
    mean: 0.9887570808209969
    stderr: 0.0006815890542118826
    samples: 31
  mean_normal_force:
    mean: 834.3869129421049
    stderr: 120.6636891279496
    samples: 31
  mean_tangential_force:
    mean: 351.1302202292217
    stderr: 51.63671113708039
    samples: 31
  outside_fraction:
    mean: 0.0004847235664701686
    stderr: 0.0001851515662188549
    samples: 31
  tangential_outside_fraction:
    mean: 0.0005263226707785646
    stderr: 0.00022003995174091866
    samples: 31
  theta_second_moment:
    mean: 1.764897574433208
    stderr: 0.017177443300770555
    samples: 31
  theta_second_moment_run: 2.094577675492278
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 915.3225806451613
    stderr: 3.3380784817095037
    samples: 31
  fraction_frictionless:
    mean: 0.20059958215071846
    stderr: 0.0053511117029929976
    samples: 31
  fraction_sliding:
    mean: 0.008990176151287556
    stderr: 0.0005489280060595904
    samples: 31
  fraction_sticking:
    mean: 0.790410241697994
    stderr: 0.005477105103907575
    samples: 31
  mean_normal_force:
    mean: 670.2497310062791
    stderr: 102.94171629641502
    samples: 31
  mean_tangential_force:
    mean: 281.9709333210819
    stderr: 43.97802800812007
    samples: 31
  outside_fraction:
    mean: 0.11923018350759718
    stderr: 0.0041204300142320145
    samples: 31
  tangential_outside_fraction:
    mean: 0.002144240689404138
    stderr: 0.0004928927507054116
    samples: 31
  theta_second_moment:
    mean: 2.2133685034486783
    stderr: 0.02670758131661449
    samples: 31
  theta_second_moment_run: 2.6228180779358117
  underflow_fraction:
    mean: 0.11692877359609098
    stderr: 0.004033454037174732
    samples: 31
mobilization:
  contacts:
    mean: 731.741935483871
    stderr: 8.367908952678981
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.011242919179003039
    stderr: 0.0006815890542118808
    samples: 31
  sliding_fraction:
    mean: 0.011242919179003039
    stderr: 0.0006815890542118808
    samples: 31
  sticking_fraction:
    mean: 0.9887570808209969
    stderr: 0.0006815890542118826
    samples: 31
physics:
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 1.19211e-05)
  contact_stiffness: 8048608.155869066
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 8.04861e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 9.98166e-05 d_s"
  contact_time: 2.83298e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 265 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.31809e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.52"
rheology:
  N1:
    mean: -11.579073465252842
    stderr: 8.338313521001897
    samples: 151
  N2:
    mean: -74.19568115388925
    stderr: 9.414217518323106
    samples: 151
  eta_s:
    mean: 193.92037405068334
    stderr: 26.754480066737184
    samples: 151
  eta_s_contact:
    mean: 188.13768955916913
    stderr: 26.816133374600096
    samples: 151
  eta_s_kinetic:
    mean: -8.497603749584892e-05
    stderr: 3.948594277768006e-05
    samples: 151
  eta_s_lubrication:
    mean: 3.4827694675516936
    stderr: 0.0732481613997288
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.3000000000000027
    stderr: 1.538370149106851e-15
    samples: 151
  max_overlap:
    mean: 0.0005850994414568375
    stderr: 6.887612119657077e-05
    samples: 151
  mean_overlap:
    mean: 0.00010473450411867853
    stderr: 1.5319416414686214e-05
    samples: 151
  particle_pressure:
    mean: 330.65782948619267
    stderr: 52.258862989240626
    samples: 151
  shear_stress:
    mean: 193.92037405068334
    stderr: 26.754480066737184
    samples: 151
  stress_contact:
    xx:
      mean: -362.55723634641333
      stderr: 56.043243190689836
      samples: 151
    xy:
      mean: 188.13768955916913
      stderr: 26.816133374600096
      samples: 151
    xz:
      mean: -2.2944745168733696
      stderr: 2.8085177630291467
      samples: 151
    yy:
      mean: -351.80793167371183
      stderr: 55.001930607471046
      samples: 151
    yz:
      mean: 2.289376838423504
      stderr: 4.264432983209841
      samples: 151
    zz:
      mean: -277.55850539337155
      stderr: 45.888337740415714
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0011587233151984287
      stderr: 7.135147760205053e-05
      samples: 151
    xy:
      mean: -8.497603749584892e-05
      stderr: 3.948594277768006e-05
      samples: 151
    xz:
      mean: 3.163936621630661e-06
      stderr: 1.1297341607209263e-05
      samples: 151
    yy:
      mean: -0.001128675406678708
      stderr: 0.00013589359316338112
      samples: 151
    yz:
      mean: -2.0466026636833947e-05
      stderr: 1.2417550560278125e-05
      samples: 151
    zz:
      mean: -0.0009304467628728967
      stderr: 8.261859463656837e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.5507104445955154
      stderr: 0.11440938004292232
      samples: 151
    xy:
      mean: 3.4827694675516936
      stderr: 0.0732481613997288
      samples: 151
    xz:
      mean: -0.006056647671787059
      stderr: 0.08329763468202005
      samples: 151
    yy:
      mean: 0.27902830004704837
      stderr: 0.14511641177138865
      samples: 151
    yz:
      mean: 0.009963427714341113
      stderr: 0.06585234683065777
      samples: 151
    zz:
      mean: 0.225084944952313
      stderr: 0.1744285638607283
      samples: 151
  stress_solvent:
    xx:
      mean: 0
      stderr: 0
      samples: 151
    xy:
      mean: 1
      stderr: 0
      samples: 151
    xz:
      mean: 0
      stderr: 0
      samples: 151
    yy:
      mean: 0
      stderr: 0
      samples: 151
    yz:
      mean: 0
      stderr: 0
      samples: 151
    zz:
      mean: 0
      stderr: 0
      samples: 151
  stress_stresslet:
    xx:
      mean: 0
      stderr: 0
      samples: 151
    xy:
      mean: 1.3000000000000027
      stderr: 1.538370149106851e-15
      samples: 151
    xz:
      mean: 0
      stderr: 0
      samples: 151
    yy:
      mean: 0
      stderr: 0
      samples: 151
    yz:
      mean: 0
      stderr: 0
      samples: 151
    zz:
      mean: 0
      stderr: 0
      samples: 151
  stress_total:
    xx:
      mean: -363.10910551432426
      stderr: 56.00067971837146
      samples: 151
    xy:
      mean: 193.92037405068334
      stderr: 26.754480066737184
      samples: 151
    xz:
      mean: -2.300528000608533
      stderr: 2.819482581322195
      samples: 151
    yy:
      mean: -351.5300320490713
      stderr: 55.160360568915465
      samples: 151
    yz:
      mean: 2.2993198001112103
      stderr: 4.269332468572337
      samples: 151
    zz:
      mean: -277.33435089518224
      stderr: 45.998306695909605
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0012.h5
  particle_steps_per_second: 2834350.749245888
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 529.110061766

