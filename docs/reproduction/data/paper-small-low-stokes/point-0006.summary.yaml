coordination:
  Z:
    mean: 3.5460927152317905
    stderr: 0.029466138668130474
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.0621901349835365
    stderr: 0.023093887214941808
    samples: 151
  Z_s0_s0:
    mean: 1.9088046900445113
    stderr: 0.018195427789728675
    samples: 151
  Z_s0_s1:
    mean: 1.1533854449390222
    stderr: 0.00899624359522932
    samples: 151
  Z_s1:
    mean: 4.867796777700898
    stderr: 0.04794269046340251
    samples: 151
  Z_s1_s0:
    mean: 3.1502915884155387
    stderr: 0.02457182952129798
    samples: 151
  Z_s1_s1:
    mean: 1.7175051892853617
    stderr: 0.02923276206313392
    samples: 151
  Z_sliding:
    mean: 0.9523708609271528
    stderr: 0.0067469004108873035
    samples: 151
  Z_sticking:
    mean: 2.5937218543046368
    stderr: 0.03109964697023692
    samples: 151
  Z_within_gap_min:
    mean: 4.406225165562913
    stderr: 0.020494680266133162
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 886.523178807947
    stderr: 7.366534667032613
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.5460927152317905
    stderr: 0.029466138668130474
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.0621901349835365
    stderr: 0.023093887214941808
    samples: 151
  Z_s0_s0:
    mean: 1.9088046900445113
    stderr: 0.018195427789728675
    samples: 151
  Z_s0_s1:
    mean: 1.1533854449390222
    stderr: 0.00899624359522932
    samples: 151
  Z_s1:
    mean: 4.867796777700898
    stderr: 0.04794269046340251
    samples: 151
  Z_s1_s0:
    mean: 3.1502915884155387
    stderr: 0.02457182952129798
    samples: 151
  Z_s1_s1:
    mean: 1.7175051892853617
    stderr: 0.02923276206313392
    samples: 151
  Z_sliding:
    mean: 0.9523708609271528
    stderr: 0.0067469004108873035
    samples: 151
  Z_sticking:
    mean: 2.5937218543046368
    stderr: 0.03109964697023692
    samples: 151
  Z_within_gap_min:
    mean: 4.406225165562913
    stderr: 0.020494680266133162
    samples: 151
  Z_without_rattlers:
    mean: 3.9499537519968935
    stderr: 0.020050944315265253
    samples: 151
  contacts:
    mean: 886.523178807947
    stderr: 7.366534667032613
    samples: 151
  rattler_fraction:
    mean: 0.13194701986754956
    stderr: 0.0036437059371340567
    samples: 151
force_distribution:
  contacts:
    mean: 887.4516129032259
    stderr: 5.898001284895798
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.26707655152673854
    stderr: 0.004050673485067641
    samples: 31
  fraction_sticking:
    mean: 0.7329234484732615
    stderr: 0.004050673485067639
    samples: 31
  mean_normal_force:
    mean: 2199.61956469821
    stderr: 247.61459119554766
    samples: 31
  mean_tangential_force:
    mean: 575.9496184895037
    stderr: 62.193751811360215
    samples: 31
  outside_fraction:
    mean: 0.0011078844395170768
    stderr: 0.00023988720292085182
    samples: 31
  tangential_outside_fraction:
    mean: 0.0011065554814332227
    stderr: 0.00035417287319162993
    samples: 31
  theta_second_moment:
    mean: 1.803712639430876
    stderr: 0.022265071996620464
    samples: 31
  theta_second_moment_run: 2.3076587188850683
  underflow_fraction:
    mean: 0.00014753963028382285
    stderr: 7.003892665609224e-05
    samples: 31
force_distribution_contact:
  contacts:
    mean: 887.4516129032259
    stderr: 5.898001284895798
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.26707655152673854
    stderr: 0.004050673485067641
    samples: 31
  fraction_sticking:
    mean: 0.7329234484732615
    stderr: 0.004050673485067639
    samples: 31
  mean_normal_force:
    mean: 2199.64814173203
    stderr: 247.67507876382808
    samples: 31
  mean_tangential_force:
    mean: 575.9496184895037
    stderr: 62.193751811360215
    samples: 31
  outside_fraction:
    mean: 0.0009603448092332538
    stderr: 0.00021756705164458558
    samples: 31
  tangential_outside_fraction:
    mean: 0.0011065554814332227
    stderr: 0.00035417287319162993
    samples: 31
  theta_second_moment:
    mean: 1.8037681528710787
    stderr: 0.022247363233988775
    samples: 31
  theta_second_moment_run: 2.3077047458714777
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1102.258064516129
    stderr: 6.735848174086886
    samples: 31
  fraction_frictionless:
    mean: 0.19487806278066291
    stderr: 0.0036903896092556044
    samples: 31
  fraction_sliding:
    mean: 0.21488487755834312
    stderr: 0.0030935679552079216
    samples: 31
  fraction_sticking:
    mean: 0.590237059660994
    stderr: 0.004881650247550539
    samples: 31
  mean_normal_force:
    mean: 1783.4061082004987
    stderr: 208.72501140596296
    samples: 31
  mean_tangential_force:
    mean: 466.9236273397298
    stderr: 52.51310164660744
    samples: 31
  outside_fraction:
    mean: 0.11758620411993755
    stderr: 0.0027950918793404693
    samples: 31
  tangential_outside_fraction:
    mean: 0.0035391718916583433
    stderr: 0.000371252476772247
    samples: 31
  theta_second_moment:
    mean: 2.2428788374687296
    stderr: 0.03068912959553519
    samples: 31
  theta_second_moment_run: 2.86694168864151
  underflow_fraction:
    mean: 0.11450543661931248
    stderr: 0.002613992644617675
    samples: 31
mobilization:
  contacts:
    mean: 887.4516129032259
    stderr: 5.898001284895798
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.26707655152673854
    stderr: 0.004050673485067641
    samples: 31
  sliding_fraction:
    mean: 0.26707655152673854
    stderr: 0.004050673485067641
    samples: 31
  sticking_fraction:
    mean: 0.7329234484732615
    stderr: 0.004050673485067639
    samples: 31
physics:
  box: 8.76758 x 8.76758 x 8.76758 (Lees-Edwards offset 1.15608e-05)
  contact_stiffness: 20280981.90076851
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.0281e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.81215e-05 d_s"
  contact_time: 1.78468e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 262 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.22867e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.57"
rheology:
  N1:
    mean: -2.7536040965749318
    stderr: 20.924605021794804
    samples: 151
  N2:
    mean: -202.11719687513988
    stderr: 20.440620329829073
    samples: 151
  eta_s:
    mean: 524.3377877495222
    stderr: 67.74904098456607
    samples: 151
  eta_s_contact:
    mean: 516.4299806425322
    stderr: 67.7610216282636
    samples: 151
  eta_s_kinetic:
    mean: -0.00010269499305304266
    stderr: 1.6095982403486618e-05
    samples: 151
  eta_s_lubrication:
    mean: 5.482909801983155
    stderr: 0.09528487745966543
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.4250000000000034
    stderr: 2.3075552236602768e-15
    samples: 151
  max_overlap:
    mean: 0.0006384498397740003
    stderr: 0.00010458753304916067
    samples: 151
  mean_overlap:
    mean: 0.00010648006697907212
    stderr: 1.4094448240922352e-05
    samples: 151
  particle_pressure:
    mean: 1129.0122383704472
    stderr: 166.21747276828808
    samples: 151
  shear_stress:
    mean: 524.3377877495222
    stderr: 67.74904098456607
    samples: 151
  stress_contact:
    xx:
      mean: -1197.6854305780748
      stderr: 153.34706631575287
      samples: 151
    xy:
      mean: 516.4299806425322
      stderr: 67.7610216282636
      samples: 151
    xz:
      mean: 13.185923289832733
      stderr: 10.627215204959379
      samples: 151
    yy:
      mean: -1195.8368841613933
      stderr: 168.36277072759856
      samples: 151
    yz:
      mean: 1.0328169565081415
      stderr: 7.000403096167369
      samples: 151
    zz:
      mean: -993.8667462843739
      stderr: 152.2779859337597
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0011859103940150685
      stderr: 6.948342770022014e-05
      samples: 151
    xy:
      mean: -0.00010269499305304266
      stderr: 1.6095982403486618e-05
      samples: 151
    xz:
      mean: 2.7218823295497317e-05
      stderr: 1.1251126268391396e-05
      samples: 151
    yy:
      mean: -0.0011525440004496832
      stderr: 5.638580553265264e-05
      samples: 151
    yz:
      mean: 1.568457987747896e-05
      stderr: 9.672410715108407e-06
      samples: 151
    zz:
      mean: -0.0010238926320005573
      stderr: 6.308831836010914e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.5337569047413602
      stderr: 0.16518708599670745
      samples: 151
    xy:
      mean: 5.482909801983155
      stderr: 0.09528487745966543
      samples: 151
    xz:
      mean: -0.030714832967358146
      stderr: 0.10106251331375894
      samples: 151
    yy:
      mean: 0.37126740875799247
      stderr: 0.19206058214858593
      samples: 151
    yz:
      mean: -0.027889288290931312
      stderr: 0.09195717939213519
      samples: 151
    zz:
      mean: 0.5181977555103899
      stderr: 0.1617873270716637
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
      mean: 1.4250000000000034
      stderr: 2.3075552236602768e-15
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
      mean: -1198.2203733932101
      stderr: 153.3580511944475
      samples: 151
    xy:
      mean: 524.3377877495222
      stderr: 67.74904098456607
      samples: 151
    xz:
      mean: 13.155235675688669
      stderr: 10.609033706541133
      samples: 151
    yy:
      mean: -1195.4667692966357
      stderr: 168.34109093521354
      samples: 151
    yz:
      mean: 1.0049433527970901
      stderr: 7.020761915770659
      samples: 151
    zz:
      mean: -993.3495724214954
      stderr: 152.3637990828317
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0006.h5
  particle_steps_per_second: 1269098.0702962696
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 1181.692364917

