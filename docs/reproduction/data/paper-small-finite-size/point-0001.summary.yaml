coordination:
  Z:
    mean: 3.5797661640684875
    stderr: 0.009452258636240583
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.0967813798514183
    stderr: 0.013997829841701502
    samples: 301
  Z_s0_s0:
    mean: 1.9298451226717557
    stderr: 0.012417717960760974
    samples: 301
  Z_s0_s1:
    mean: 1.166936257179663
    stderr: 0.003218867608053631
    samples: 301
  Z_s1:
    mean: 4.905076411960134
    stderr: 0.011406882538487467
    samples: 301
  Z_s1_s0:
    mean: 3.2020730897009946
    stderr: 0.008832572716499182
    samples: 301
  Z_s1_s1:
    mean: 1.7030033222591372
    stderr: 0.02274753330472912
    samples: 301
  Z_sliding:
    mean: 0.918704034983105
    stderr: 0.005323895603964828
    samples: 301
  Z_sticking:
    mean: 2.6610621290853866
    stderr: 0.019110756312515027
    samples: 301
  Z_within_gap_min:
    mean: 4.487931964676152
    stderr: 0.008735820678750707
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 3350.6611295681064
    stderr: 8.847314083521193
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.5797661640684875
    stderr: 0.009452258636240583
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.0967813798514183
    stderr: 0.013997829841701502
    samples: 301
  Z_s0_s0:
    mean: 1.9298451226717557
    stderr: 0.012417717960760974
    samples: 301
  Z_s0_s1:
    mean: 1.166936257179663
    stderr: 0.003218867608053631
    samples: 301
  Z_s1:
    mean: 4.905076411960134
    stderr: 0.011406882538487467
    samples: 301
  Z_s1_s0:
    mean: 3.2020730897009946
    stderr: 0.008832572716499182
    samples: 301
  Z_s1_s1:
    mean: 1.7030033222591372
    stderr: 0.02274753330472912
    samples: 301
  Z_sliding:
    mean: 0.918704034983105
    stderr: 0.005323895603964828
    samples: 301
  Z_sticking:
    mean: 2.6610621290853866
    stderr: 0.019110756312515027
    samples: 301
  Z_within_gap_min:
    mean: 4.487931964676152
    stderr: 0.008735820678750707
    samples: 301
  Z_without_rattlers:
    mean: 3.9898653609254895
    stderr: 0.011072101861839432
    samples: 301
  contacts:
    mean: 3350.6611295681064
    stderr: 8.847314083521193
    samples: 301
  rattler_fraction:
    mean: 0.1297828463526138
    stderr: 0.0014873370948113183
    samples: 301
force_distribution:
  contacts:
    mean: 3358.590163934426
    stderr: 9.409197251787708
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2579865919080365
    stderr: 0.0024652562670935173
    samples: 61
  fraction_sticking:
    mean: 0.7420134080919635
    stderr: 0.0024652562670935173
    samples: 61
  mean_normal_force:
    mean: 3117.1902159486804
    stderr: 141.64008303901505
    samples: 61
  mean_tangential_force:
    mean: 796.9170010264195
    stderr: 34.08995346726373
    samples: 61
  outside_fraction:
    mean: 0.0014653192226246968
    stderr: 0.00010967316271973941
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007380444160500947
    stderr: 0.00012485646559047968
    samples: 61
  theta_second_moment:
    mean: 1.800632886141464
    stderr: 0.008790744026796356
    samples: 61
  theta_second_moment_run: 1.9688283007608554
  underflow_fraction:
    mean: 0.0005592837129033025
    stderr: 5.89065480942886e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 3358.590163934426
    stderr: 9.409197251787708
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2579865919080365
    stderr: 0.0024652562670935173
    samples: 61
  fraction_sticking:
    mean: 0.7420134080919635
    stderr: 0.0024652562670935173
    samples: 61
  mean_normal_force:
    mean: 3117.2539055591033
    stderr: 141.596141175154
    samples: 61
  mean_tangential_force:
    mean: 796.9170010264195
    stderr: 34.08995346726373
    samples: 61
  outside_fraction:
    mean: 0.0009011853787678581
    stderr: 0.00010772559766445131
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007380444160500947
    stderr: 0.00012485646559047968
    samples: 61
  theta_second_moment:
    mean: 1.8005997671640201
    stderr: 0.008793127448579973
    samples: 61
  theta_second_moment_run: 1.9686752472436135
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 4198.6557377049185
    stderr: 10.955785517816746
    samples: 61
  fraction_frictionless:
    mean: 0.20013038742839948
    stderr: 0.0015781304250946275
    samples: 61
  fraction_sliding:
    mean: 0.20624084454824024
    stderr: 0.0017575232883265091
    samples: 61
  fraction_sticking:
    mean: 0.5936287680233604
    stderr: 0.0028638420183770973
    samples: 61
  mean_normal_force:
    mean: 2501.847790137282
    stderr: 117.79815562373916
    samples: 61
  mean_tangential_force:
    mean: 639.4730025014703
    stderr: 28.374935910697214
    samples: 61
  outside_fraction:
    mean: 0.11765441782075421
    stderr: 0.0011700448732808893
    samples: 61
  tangential_outside_fraction:
    mean: 0.002615292320122604
    stderr: 0.00017343767137012272
    samples: 61
  theta_second_moment:
    mean: 2.2529738853779286
    stderr: 0.014124559452761417
    samples: 61
  theta_second_moment_run: 2.4619015693792243
  underflow_fraction:
    mean: 0.11458891473486613
    stderr: 0.0011004248863148377
    samples: 61
mobilization:
  contacts:
    mean: 3358.590163934426
    stderr: 9.409197251787708
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.2579865919080365
    stderr: 0.0024652562670935173
    samples: 61
  sliding_fraction:
    mean: 0.2579865919080365
    stderr: 0.0024652562670935173
    samples: 61
  sticking_fraction:
    mean: 0.7420134080919635
    stderr: 0.0024652562670935173
    samples: 61
physics:
  box: 13.5697 x 13.5697 x 13.5697 (Lees-Edwards offset 3.13677e-05)
  contact_stiffness: 26292310.332316626
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.62923e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000171193 d_s (1.71193 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 595 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.94621e-05 of a diameter
  particles: 1872 (1372 of d = 1, 500 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: -1.1990116938763227
    stderr: 10.37646588563597
    samples: 301
  N2:
    mean: -244.16914692456888
    stderr: 26.656443308463206
    samples: 301
  eta_s:
    mean: 735.1923587796521
    stderr: 26.30815496815016
    samples: 301
  eta_s_contact:
    mean: 727.0932216237611
    stderr: 26.322527118331166
    samples: 301
  eta_s_kinetic:
    mean: -0.002143439573488984
    stderr: 0.00012217542824278393
    samples: 301
  eta_s_lubrication:
    mean: 5.663780595464692
    stderr: 0.044714232311461266
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4375000000000002
    stderr: 2.5639502485114184e-16
    samples: 301
  max_overlap:
    mean: 0.0007933705924680193
    stderr: 2.6199693280213464e-05
    samples: 301
  mean_overlap:
    mean: 0.00011833568804477332
    stderr: 4.422697446733799e-06
    samples: 301
  particle_pressure:
    mean: 1638.223466793601
    stderr: 65.25810175233707
    samples: 301
  shear_stress:
    mean: 735.1923587796521
    stderr: 26.30815496815016
    samples: 301
  stress_contact:
    xx:
      mean: -1719.6396179341882
      stderr: 68.23401395673629
      samples: 301
    xy:
      mean: 727.0932216237611
      stderr: 26.322527118331166
      samples: 301
    xz:
      mean: 0.39059797188324136
      stderr: 4.154277215656086
      samples: 301
    yy:
      mean: -1719.5843478111606
      stderr: 68.41518197123474
      samples: 301
    yz:
      mean: -4.931600834372568
      stderr: 5.124217001678344
      samples: 301
    zz:
      mean: -1475.518706597436
      stderr: 59.76723738105343
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.02581591357203742
      stderr: 0.0005018823324887559
      samples: 301
    xy:
      mean: -0.002143439573488984
      stderr: 0.00012217542824278393
      samples: 301
    xz:
      mean: -5.490272796364362e-05
      stderr: 0.00010179918811930481
      samples: 301
    yy:
      mean: -0.024971195567147386
      stderr: 0.0008725389220132658
      samples: 301
    yz:
      mean: 1.7769961736911533e-06
      stderr: 0.0001077197399148382
      samples: 301
    zz:
      mean: -0.020516809017760422
      stderr: 0.0004389489669177527
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7470897166150295
      stderr: 0.07431455225185248
      samples: 301
    xy:
      mean: 5.663780595464692
      stderr: 0.044714232311461266
      samples: 301
    xz:
      mean: -0.038182615890305936
      stderr: 0.04200217669401648
      samples: 301
    yy:
      mean: 0.3958071362293973
      stderr: 0.07963926342689882
      samples: 301
    yz:
      mean: -0.009095514149364875
      stderr: 0.03823089124375688
      samples: 301
    zz:
      mean: 0.49485846052590604
      stderr: 0.07033656901948705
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
      mean: 1.4375000000000002
      stderr: 2.5639502485114184e-16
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
      mean: -1720.4125235643733
      stderr: 68.2308148669882
      samples: 301
    xy:
      mean: 735.1923587796521
      stderr: 26.30815496815016
      samples: 301
    xz:
      mean: 0.35236045326497345
      stderr: 4.1529373387093225
      samples: 301
    yy:
      mean: -1719.213511870499
      stderr: 68.40626595610665
      samples: 301
    yz:
      mean: -4.940694571525756
      stderr: 5.143774551276107
      samples: 301
    zz:
      mean: -1475.0443649459298
      stderr: 59.771833484026324
      samples: 301
run:
  dt: 6.269743975886265e-06
  events: 301
  final_strain: 7.000002311579316
  output: results-finite-size/point-0001.h5
  particle_steps_per_second: 2163391.9895301284
  particles: 1872
  seed: 1
  status: complete
  steps: 1092417
  wall_seconds: 945.276969637

