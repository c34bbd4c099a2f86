coordination:
  Z:
    mean: 2.958198675496688
    stderr: 0.027331467561341662
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.5751094705605624
    stderr: 0.024504013924905338
    samples: 151
  Z_s0_s0:
    mean: 1.5981978069699274
    stderr: 0.013344809335208787
    samples: 151
  Z_s0_s1:
    mean: 0.9769116635906346
    stderr: 0.011166959523969334
    samples: 151
  Z_s1:
    mean: 4.00454680241178
    stderr: 0.04454377296327924
    samples: 151
  Z_s1_s0:
    mean: 2.6682811110012854
    stderr: 0.030500799893826716
    samples: 151
  Z_s1_s1:
    mean: 1.3362656914104971
    stderr: 0.04296455864869992
    samples: 151
  Z_sliding:
    mean: 0.3462781456953644
    stderr: 0.003972540783639772
    samples: 151
  Z_sticking:
    mean: 2.6119205298013246
    stderr: 0.02770683579129873
    samples: 151
  Z_within_gap_min:
    mean: 3.7802119205298
    stderr: 0.018288060655464497
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 739.5496688741722
    stderr: 6.832866890335404
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 2.958198675496688
    stderr: 0.027331467561341662
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.5751094705605624
    stderr: 0.024504013924905338
    samples: 151
  Z_s0_s0:
    mean: 1.5981978069699274
    stderr: 0.013344809335208787
    samples: 151
  Z_s0_s1:
    mean: 0.9769116635906346
    stderr: 0.011166959523969334
    samples: 151
  Z_s1:
    mean: 4.00454680241178
    stderr: 0.04454377296327924
    samples: 151
  Z_s1_s0:
    mean: 2.6682811110012854
    stderr: 0.030500799893826716
    samples: 151
  Z_s1_s1:
    mean: 1.3362656914104971
    stderr: 0.04296455864869992
    samples: 151
  Z_sliding:
    mean: 0.3462781456953644
    stderr: 0.003972540783639772
    samples: 151
  Z_sticking:
    mean: 2.6119205298013246
    stderr: 0.02770683579129873
    samples: 151
  Z_within_gap_min:
    mean: 3.7802119205298
    stderr: 0.018288060655464497
    samples: 151
  Z_without_rattlers:
    mean: 3.4169861298341893
    stderr: 0.018882720770481917
    samples: 151
  contacts:
    mean: 739.5496688741722
    stderr: 6.832866890335404
    samples: 151
  rattler_fraction:
    mean: 0.18741721854304635
    stderr: 0.005973435200844258
    samples: 151
force_distribution:
  contacts:
    mean: 744.8709677419355
    stderr: 6.287083434793097
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.11776064829162329
    stderr: 0.002436746136571223
    samples: 31
  fraction_sticking:
    mean: 0.8822393517083768
    stderr: 0.0024367461365712223
    samples: 31
  mean_normal_force:
    mean: 647.0813541344643
    stderr: 36.39162541589596
    samples: 31
  mean_tangential_force:
    mean: 228.64077170445452
    stderr: 12.1258763931184
    samples: 31
  outside_fraction:
    mean: 0.0010752022620019858
    stderr: 0.0003130278404617365
    samples: 31
  tangential_outside_fraction:
    mean: 0.0008081482006207499
    stderr: 0.000267857923978047
    samples: 31
  theta_second_moment:
    mean: 1.7713932813802193
    stderr: 0.016224863217622402
    samples: 31
  theta_second_moment_run: 1.890171299798398
  underflow_fraction:
    mean: 0.0005152625335817417
    stderr: 0.0001600844137181951
    samples: 31
force_distribution_contact:
  contacts:
    mean: 744.8709677419355
    stderr: 6.287083434793097
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.11776064829162329
    stderr: 0.002436746136571223
    samples: 31
  fraction_sticking:
    mean: 0.8822393517083768
    stderr: 0.0024367461365712223
    samples: 31
  mean_normal_force:
    mean: 646.9495999378389
    stderr: 36.34749710388526
    samples: 31
  mean_tangential_force:
    mean: 228.64077170445452
    stderr: 12.1258763931184
    samples: 31
  outside_fraction:
    mean: 0.000559939728420244
    stderr: 0.0002770640324536309
    samples: 31
  tangential_outside_fraction:
    mean: 0.0008081482006207499
    stderr: 0.000267857923978047
    samples: 31
  theta_second_moment:
    mean: 1.771364312308056
    stderr: 0.0162087492128655
    samples: 31
  theta_second_moment_run: 1.8897724555866122
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 943.0322580645161
    stderr: 4.132167168706186
    samples: 31
  fraction_frictionless:
    mean: 0.21021648826935604
    stderr: 0.0034499574786242917
    samples: 31
  fraction_sliding:
    mean: 0.09293182133992338
    stderr: 0.0018376093644494925
    samples: 31
  fraction_sticking:
    mean: 0.6968516903907204
    stderr: 0.004701924299062532
    samples: 31
  mean_normal_force:
    mean: 513.0726636809262
    stderr: 30.862026948803283
    samples: 31
  mean_tangential_force:
    mean: 181.14844825945246
    stderr: 10.341063121226696
    samples: 31
  outside_fraction:
    mean: 0.12655113321926398
    stderr: 0.00284273740462775
    samples: 31
  tangential_outside_fraction:
    mean: 0.0031142538537482544
    stderr: 0.00042574477965548767
    samples: 31
  theta_second_moment:
    mean: 2.245185209690968
    stderr: 0.020434796687911535
    samples: 31
  theta_second_moment_run: 2.3945252465737985
  underflow_fraction:
    mean: 0.12407758772211662
    stderr: 0.002880161205890716
    samples: 31
mobilization:
  contacts:
    mean: 744.8709677419355
    stderr: 6.287083434793097
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.11776064829162329
    stderr: 0.002436746136571223
    samples: 31
  sliding_fraction:
    mean: 0.11776064829162329
    stderr: 0.002436746136571223
    samples: 31
  sticking_fraction:
    mean: 0.8822393517083768
    stderr: 0.0024367461365712223
    samples: 31
physics:
  box: 8.98283 x 8.98283 x 8.98283 (Lees-Edwards offset 1.18451e-05)
  contact_stiffness: 5302127.349098072
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 5.30213e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000110436 d_s"
  contact_time: 3.49043e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 228 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.41491e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.53"
rheology:
  N1:
    mean: -12.432317963249352
    stderr: 3.6155837254403824
    samples: 151
  N2:
    mean: -53.70721250115882
    stderr: 3.5084068751159627
    samples: 151
  eta_s:
    mean: 149.25301935709902
    stderr: 6.642417618738143
    samples: 151
  eta_s_contact:
    mean: 142.96192568800635
    stderr: 6.650970400976383
    samples: 151
  eta_s_kinetic:
    mean: -6.2503915811954945e-06
    stderr: 1.2219612538186036e-05
    samples: 151
  eta_s_lubrication:
    mean: 3.9660999194842503
    stderr: 0.07031327543439381
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.324999999999997
    stderr: 1.666567661532422e-15
    samples: 151
  max_overlap:
    mean: 0.0006705255602128049
    stderr: 4.3357499817912277e-05
    samples: 151
  mean_overlap:
    mean: 0.00011574325570130732
    stderr: 5.9802096144606354e-06
    samples: 151
  particle_pressure:
    mean: 245.81363938910204
    stderr: 14.070805130930424
    samples: 151
  shear_stress:
    mean: 149.25301935709902
    stderr: 6.642417618738143
    samples: 151
  stress_contact:
    xx:
      mean: -271.47468934207893
      stderr: 15.948122543033389
      samples: 151
    xy:
      mean: 142.96192568800635
      stderr: 6.650970400976383
      samples: 151
    xz:
      mean: -3.091987244260611
      stderr: 2.7683730378437246
      samples: 151
    yy:
      mean: -259.79415944009855
      stderr: 13.981953770245541
      samples: 151
    yz:
      mean: 0.5803638337816267
      stderr: 2.310609386643245
      samples: 151
    zz:
      mean: -206.0515577315152
      stderr: 12.59042100636213
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0008290741911947059
      stderr: 3.5408403829431236e-05
      samples: 151
    xy:
      mean: -6.2503915811954945e-06
      stderr: 1.2219612538186036e-05
      samples: 151
    xz:
      mean: 1.2290388522909451e-05
      stderr: 6.332773696108228e-06
      samples: 151
    yy:
      mean: -0.0007652890597679564
      stderr: 2.331319748074319e-05
      samples: 151
    yz:
      mean: 1.744775900610696e-06
      stderr: 7.062921601309573e-06
      samples: 151
    zz:
      mean: -0.0006269336167885758
      stderr: 2.105562423026453e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.5287371153845383
      stderr: 0.10355726669775565
      samples: 151
    xy:
      mean: 3.9660999194842503
      stderr: 0.07031327543439381
      samples: 151
    xz:
      mean: 0.010117820468032732
      stderr: 0.06724745328252486
      samples: 151
    yy:
      mean: 0.22298716075322594
      stderr: 0.10416259704189466
      samples: 151
    yz:
      mean: -0.07041754745744809
      stderr: 0.07279051901867559
      samples: 151
    zz:
      mean: 0.18745959788552616
      stderr: 0.1331037693267104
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
      mean: 1.324999999999997
      stderr: 1.666567661532422e-15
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
      mean: -272.0042555316546
      stderr: 15.940725721365984
      samples: 151
    xy:
      mean: 149.25301935709902
      stderr: 6.642417618738143
      samples: 151
    xz:
      mean: -3.0818571334040543
      stderr: 2.7552769450318255
      samples: 151
    yy:
      mean: -259.5719375684054
      stderr: 14.029668602655155
      samples: 151
    yz:
      mean: 0.5099480311000782
      stderr: 2.353324647919133
      samples: 151
    zz:
      mean: -205.86472506724638
      stderr: 12.589841075164244
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0013.h5
  particle_steps_per_second: 2904436.3148529134
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 516.342359559

