coordination:
  Z:
    mean: 3.411523178807944
    stderr: 0.019435554109329154
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.9400535591502917
    stderr: 0.027872266117652235
    samples: 151
  Z_s0_s0:
    mean: 1.8095755075453261
    stderr: 0.022218438084859696
    samples: 151
  Z_s0_s1:
    mean: 1.130478051604965
    stderr: 0.007126864633949934
    samples: 151
  Z_s1:
    mean: 4.6992685578728866
    stderr: 0.04469279145292811
    samples: 151
  Z_s1_s0:
    mean: 3.08772363348819
    stderr: 0.019465913850937874
    samples: 151
  Z_s1_s1:
    mean: 1.6115449243847002
    stderr: 0.05850989756972521
    samples: 151
  Z_sliding:
    mean: 0.26299337748344387
    stderr: 0.0031423532555529938
    samples: 151
  Z_sticking:
    mean: 3.148529801324505
    stderr: 0.0211465552837693
    samples: 151
  Z_within_gap_min:
    mean: 4.30948344370861
    stderr: 0.017301038040130938
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 852.8807947019867
    stderr: 4.858888527332284
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.411523178807944
    stderr: 0.019435554109329154
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.9400535591502917
    stderr: 0.027872266117652235
    samples: 151
  Z_s0_s0:
    mean: 1.8095755075453261
    stderr: 0.022218438084859696
    samples: 151
  Z_s0_s1:
    mean: 1.130478051604965
    stderr: 0.007126864633949934
    samples: 151
  Z_s1:
    mean: 4.6992685578728866
    stderr: 0.04469279145292811
    samples: 151
  Z_s1_s0:
    mean: 3.08772363348819
    stderr: 0.019465913850937874
    samples: 151
  Z_s1_s1:
    mean: 1.6115449243847002
    stderr: 0.05850989756972521
    samples: 151
  Z_sliding:
    mean: 0.26299337748344387
    stderr: 0.0031423532555529938
    samples: 151
  Z_sticking:
    mean: 3.148529801324505
    stderr: 0.0211465552837693
    samples: 151
  Z_within_gap_min:
    mean: 4.30948344370861
    stderr: 0.017301038040130938
    samples: 151
  Z_without_rattlers:
    mean: 3.874204512888725
    stderr: 0.01658436222873216
    samples: 151
  contacts:
    mean: 852.8807947019867
    stderr: 4.858888527332284
    samples: 151
  rattler_fraction:
    mean: 0.14407947019867556
    stderr: 0.004248485671231853
    samples: 151
force_distribution:
  contacts:
    mean: 852.6451612903226
    stderr: 8.124640390665144
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.07527954454086772
    stderr: 0.0032444521992052535
    samples: 31
  fraction_sticking:
    mean: 0.9247204554591325
    stderr: 0.0032444521992052527
    samples: 31
  mean_normal_force:
    mean: 19610.55572582347
    stderr: 4276.461578137763
    samples: 31
  mean_tangential_force:
    mean: 5968.242620235035
    stderr: 1254.7596197190076
    samples: 31
  outside_fraction:
    mean: 0.0003795024053549073
    stderr: 0.00010071714081341967
    samples: 31
  tangential_outside_fraction:
    mean: 0.0003026811852228046
    stderr: 0.00012294104534135518
    samples: 31
  theta_second_moment:
    mean: 1.7152262595147916
    stderr: 0.014455829771090048
    samples: 31
  theta_second_moment_run: 4.179358589177815
  underflow_fraction:
    mean: 0.0001472970868705252
    stderr: 7.003377856877069e-05
    samples: 31
force_distribution_contact:
  contacts:
    mean: 852.6451612903226
    stderr: 8.124640390665144
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.07527954454086772
    stderr: 0.0032444521992052535
    samples: 31
  fraction_sticking:
    mean: 0.9247204554591325
    stderr: 0.0032444521992052527
    samples: 31
  mean_normal_force:
    mean: 19608.577749821357
    stderr: 4276.085321319873
    samples: 31
  mean_tangential_force:
    mean: 5968.242620235035
    stderr: 1254.7596197190076
    samples: 31
  outside_fraction:
    mean: 0.0002322053184843821
    stderr: 8.671460917429123e-05
    samples: 31
  tangential_outside_fraction:
    mean: 0.0003026811852228046
    stderr: 0.00012294104534135518
    samples: 31
  theta_second_moment:
    mean: 1.7152432936510156
    stderr: 0.014444608564539241
    samples: 31
  theta_second_moment_run: 4.179417977824366
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1075.5483870967741
    stderr: 3.5767585222080616
    samples: 31
  fraction_frictionless:
    mean: 0.20744189864117868
    stderr: 0.006231986276385495
    samples: 31
  fraction_sliding:
    mean: 0.05936788782837107
    stderr: 0.002270446844941724
    samples: 31
  fraction_sticking:
    mean: 0.73319021353045
    stderr: 0.007262122765294422
    samples: 31
  mean_normal_force:
    mean: 16253.617600010735
    stderr: 3736.387384571353
    samples: 31
  mean_tangential_force:
    mean: 4940.039970869854
    stderr: 1096.2108888600076
    samples: 31
  outside_fraction:
    mean: 0.11599299578994102
    stderr: 0.0040089792811880305
    samples: 31
  tangential_outside_fraction:
    mean: 0.0019189909598025345
    stderr: 0.000286274931788473
    samples: 31
  theta_second_moment:
    mean: 2.1677005322977063
    stderr: 0.02333045160648751
    samples: 31
  theta_second_moment_run: 5.27228802425555
  underflow_fraction:
    mean: 0.1141937643021546
    stderr: 0.00391357516040993
    samples: 31
mobilization:
  contacts:
    mean: 852.6451612903226
    stderr: 8.124640390665144
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.07527954454086772
    stderr: 0.0032444521992052535
    samples: 31
  sliding_fraction:
    mean: 0.07527954454086772
    stderr: 0.0032444521992052535
    samples: 31
  sticking_fraction:
    mean: 0.9247204554591325
    stderr: 0.0032444521992052527
    samples: 31
physics:
  box: 8.76758 x 8.76758 x 8.76758 (Lees-Edwards offset 4.11341e-06)
  contact_stiffness: 107204212.24000035
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.07204e+08 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 4.99163e-05 d_s (0.499163 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 7.76244e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 459 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.22867e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "7.76244e-07"
  timestep_changes: 0 changes
  timestep_limit: 7.76244e-07 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.57"
rheology:
  N1:
    mean: -342.9024448747566
    stderr: 101.41048565439678
    samples: 151
  N2:
    mean: -1139.6302062118527
    stderr: 285.12859160954054
    samples: 151
  eta_s:
    mean: 3445.6769592745195
    stderr: 557.1250555181616
    samples: 151
  eta_s_contact:
    mean: 3437.76843414261
    stderr: 557.053497715586
    samples: 151
  eta_s_kinetic:
    mean: -0.0008582736133983302
    stderr: 0.00014244903917418972
    samples: 151
  eta_s_lubrication:
    mean: 5.484383405522598
    stderr: 0.24790285699919162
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
    mean: 0.0007873851078111532
    stderr: 0.00011997825190261439
    samples: 151
  mean_overlap:
    mean: 0.00014707581389541624
    stderr: 2.1947617165772187e-05
    samples: 151
  particle_pressure:
    mean: 8148.3563190806035
    stderr: 1319.8259893204163
    samples: 151
  shear_stress:
    mean: 3445.6769592745195
    stderr: 557.1250555181616
    samples: 151
  stress_contact:
    xx:
      mean: -8755.892078303608
      stderr: 1427.5769165786505
      samples: 151
    xy:
      mean: 3437.76843414261
      stderr: 557.053497715586
      samples: 151
    xz:
      mean: 40.77772121742634
      stderr: 51.97761350359689
      samples: 151
    yy:
      mean: -8413.337816345946
      stderr: 1357.5085441005501
      samples: 151
    yz:
      mean: 18.944828989769988
      stderr: 110.06096508470516
      samples: 151
    zz:
      mean: -7274.210061040067
      stderr: 1177.2475849898733
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0044266367887231895
      stderr: 0.0005012633925071071
      samples: 151
    xy:
      mean: -0.0008582736133983302
      stderr: 0.00014244903917418972
      samples: 151
    xz:
      mean: -9.978529250324165e-05
      stderr: 4.920885600140246e-05
      samples: 151
    yy:
      mean: -0.004405381726979297
      stderr: 0.0004989355143382091
      samples: 151
    yz:
      mean: -4.1059467692062413e-05
      stderr: 4.684376900759118e-05
      samples: 151
    zz:
      mean: -0.004119993980049763
      stderr: 0.0005515132747964136
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.9381794606650387
      stderr: 0.5247780241169386
      samples: 151
    xy:
      mean: 5.484383405522598
      stderr: 0.24790285699919162
      samples: 151
    xz:
      mean: -0.09750894817639796
      stderr: 0.23545807812148764
      samples: 151
    yy:
      mean: -0.590017798631679
      stderr: 0.5294252735435021
      samples: 151
    yz:
      mean: 0.18236182995965652
      stderr: 0.2200183251451657
      samples: 151
    zz:
      mean: -0.08785228040461283
      stderr: 0.38933680788257147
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
      mean: -8756.834684401061
      stderr: 1427.8655269427118
      samples: 151
    xy:
      mean: 3445.6769592745195
      stderr: 557.1250555181616
      samples: 151
    xz:
      mean: 40.68011248395742
      stderr: 52.003980497029715
      samples: 151
    yy:
      mean: -8413.932239526299
      stderr: 1357.7812168300622
      samples: 151
    yz:
      mean: 19.12714976026191
      stderr: 110.26005744745163
      samples: 151
    zz:
      mean: -7274.302033314452
      stderr: 1177.489196027882
      samples: 151
run:
  dt: 7.762440162801325e-07
  events: 151
  final_strain: 4.000000469196403
  output: results-low-stokes/point-0017.h5
  particle_steps_per_second: 2346635.096351803
  particles: 500
  seed: 1
  status: complete
  steps: 4912288
  wall_seconds: 1046.666353801

