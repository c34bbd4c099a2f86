coordination:
  Z:
    mean: 2.9516677740863773
    stderr: 0.01964822840473283
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5410108381896395
    stderr: 0.012622595040319094
    samples: 301
  Z_s0_s0:
    mean: 1.543761233048308
    stderr: 0.011014408307567145
    samples: 301
  Z_s0_s1:
    mean: 0.9972496051413322
    stderr: 0.00988597725601768
    samples: 301
  Z_s1:
    mean: 4.073312837804332
    stderr: 0.033762491072564675
    samples: 301
  Z_s1_s0:
    mean: 2.7238310110576665
    stderr: 0.027001997579869198
    samples: 301
  Z_s1_s1:
    mean: 1.349481826746666
    stderr: 0.016603223138576713
    samples: 301
  Z_sliding:
    mean: 0.01278405315614619
    stderr: 0.0003810425091046067
    samples: 301
  Z_sticking:
    mean: 2.938883720930231
    stderr: 0.019681838384966233
    samples: 301
  Z_within_gap_min:
    mean: 3.7686910299003338
    stderr: 0.01641344180490492
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 737.9169435215947
    stderr: 4.912057101183199
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.9516677740863773
    stderr: 0.01964822840473283
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5410108381896395
    stderr: 0.012622595040319094
    samples: 301
  Z_s0_s0:
    mean: 1.543761233048308
    stderr: 0.011014408307567145
    samples: 301
  Z_s0_s1:
    mean: 0.9972496051413322
    stderr: 0.00988597725601768
    samples: 301
  Z_s1:
    mean: 4.073312837804332
    stderr: 0.033762491072564675
    samples: 301
  Z_s1_s0:
    mean: 2.7238310110576665
    stderr: 0.027001997579869198
    samples: 301
  Z_s1_s1:
    mean: 1.349481826746666
    stderr: 0.016603223138576713
    samples: 301
  Z_sliding:
    mean: 0.01278405315614619
    stderr: 0.0003810425091046067
    samples: 301
  Z_sticking:
    mean: 2.938883720930231
    stderr: 0.019681838384966233
    samples: 301
  Z_within_gap_min:
    mean: 3.7686910299003338
    stderr: 0.01641344180490492
    samples: 301
  Z_without_rattlers:
    mean: 3.4520857405202037
    stderr: 0.010245121107530118
    samples: 301
  contacts:
    mean: 737.9169435215947
    stderr: 4.912057101183199
    samples: 301
  rattler_fraction:
    mean: 0.18408637873754144
    stderr: 0.003691920636389653
    samples: 301
force_distribution:
  contacts:
    mean: 736.0655737704918
    stderr: 4.5227836095639855
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.004522153018213378
    stderr: 0.0003114960001060849
    samples: 61
  fraction_sticking:
    mean: 0.9954778469817862
    stderr: 0.00031149600010608476
    samples: 61
  mean_normal_force:
    mean: 1354.5557159811954
    stderr: 93.75470997633312
    samples: 61
  mean_tangential_force:
    mean: 551.0763328176628
    stderr: 42.46470866469875
    samples: 61
  outside_fraction:
    mean: 0.002613340309236889
    stderr: 0.00024382534568439157
    samples: 61
  tangential_outside_fraction:
    mean: 0.000494294587412677
    stderr: 0.00013200808226243395
    samples: 61
  theta_second_moment:
    mean: 1.745832993210252
    stderr: 0.012445188662734669
    samples: 61
  theta_second_moment_run: 2.0763380115646197
  underflow_fraction:
    mean: 0.0016591225980350816
    stderr: 0.00022737501346228834
    samples: 61
force_distribution_contact:
  contacts:
    mean: 736.0655737704918
    stderr: 4.5227836095639855
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.004522153018213378
    stderr: 0.0003114960001060849
    samples: 61
  fraction_sticking:
    mean: 0.9954778469817862
    stderr: 0.00031149600010608476
    samples: 61
  mean_normal_force:
    mean: 1354.6181058268148
    stderr: 93.82721741143538
    samples: 61
  mean_tangential_force:
    mean: 551.0763328176628
    stderr: 42.46470866469875
    samples: 61
  outside_fraction:
    mean: 0.0009319440119858422
    stderr: 0.00019531261973827492
    samples: 61
  tangential_outside_fraction:
    mean: 0.000494294587412677
    stderr: 0.00013200808226243395
    samples: 61
  theta_second_moment:
    mean: 1.7454022244355556
    stderr: 0.012400335585374777
    samples: 61
  theta_second_moment_run: 2.0761896002275906
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 942.0491803278688
    stderr: 4.707251257123562
    samples: 61
  fraction_frictionless:
    mean: 0.21865047318665526
    stderr: 0.0030555998616111145
    samples: 61
  fraction_sliding:
    mean: 0.0035287656875565227
    stderr: 0.00024110180793701947
    samples: 61
  fraction_sticking:
    mean: 0.7778207611257881
    stderr: 0.003116404738502805
    samples: 61
  mean_normal_force:
    mean: 1064.7064730472325
    stderr: 79.6682891051505
    samples: 61
  mean_tangential_force:
    mean: 433.2686227381575
    stderr: 35.790734906183175
    samples: 61
  outside_fraction:
    mean: 0.12939830916062092
    stderr: 0.002503894198212042
    samples: 61
  tangential_outside_fraction:
    mean: 0.002257121874507072
    stderr: 0.0004193315164989686
    samples: 61
  theta_second_moment:
    mean: 2.242378871478764
    stderr: 0.022409471934282103
    samples: 61
  theta_second_moment_run: 2.6627418779456566
  underflow_fraction:
    mean: 0.12603182625949338
    stderr: 0.0021854810178239224
    samples: 61
mobilization:
  contacts:
    mean: 736.0655737704918
    stderr: 4.5227836095639855
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.004522153018213378
    stderr: 0.0003114960001060849
    samples: 61
  sliding_fraction:
    mean: 0.004522153018213378
    stderr: 0.0003114960001060849
    samples: 61
  sticking_fraction:
    mean: 0.9954778469817862
    stderr: 0.00031149600010608476
    samples: 61
physics:
  box: 8.98283 x 8.98283 x 8.98283 (Lees-Edwards offset 3.83365e-05)
  contact_stiffness: 10367863.577280298
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.03679e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000115181 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 519 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.41491e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.53"
rheology:
  N1:
    mean: -1.5110466836134995
    stderr: 12.658638564533737
    samples: 301
  N2:
    mean: -127.5430250918611
    stderr: 16.017431165191425
    samples: 301
  eta_s:
    mean: 308.01283724584465
    stderr: 15.744931147887701
    samples: 301
  eta_s_contact:
    mean: 301.81136668702993
    stderr: 15.76574736276396
    samples: 301
  eta_s_kinetic:
    mean: -0.002766045229944684
    stderr: 0.00023646999291170593
    samples: 301
  eta_s_lubrication:
    mean: 3.879236604044563
    stderr: 0.06799486638576413
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.324999999999993
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0007876432483256403
    stderr: 4.674662729195742e-05
    samples: 301
  mean_overlap:
    mean: 0.00013465479212502503
    stderr: 6.909586171911383e-06
    samples: 301
  particle_pressure:
    mean: 560.4098366633461
    stderr: 32.19412426468846
    samples: 301
  shear_stress:
    mean: 308.01283724584465
    stderr: 15.744931147887701
    samples: 301
  stress_contact:
    xx:
      mean: -603.4270643300814
      stderr: 34.118730423221265
      samples: 301
    xy:
      mean: 301.81136668702993
      stderr: 15.76574736276396
      samples: 301
    xz:
      mean: -0.673073127341056
      stderr: 6.598168982662777
      samples: 301
    yy:
      mean: -602.7725959123997
      stderr: 35.120851093417166
      samples: 301
    yz:
      mean: -0.017680867868260466
      stderr: 8.149396006471493
      samples: 301
    zz:
      mean: -475.23810270959683
      stderr: 28.386371391636214
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.025488093522599887
      stderr: 0.0009337526582372607
      samples: 301
    xy:
      mean: -0.002766045229944684
      stderr: 0.00023646999291170593
      samples: 301
    xz:
      mean: 0.00015947076563509936
      stderr: 0.00017194229734943423
      samples: 301
    yy:
      mean: -0.024302850549626807
      stderr: 0.0014630050406104157
      samples: 301
    yz:
      mean: 0.00015203709337101252
      stderr: 0.00017106527212210315
      samples: 301
    zz:
      mean: -0.020998641649205542
      stderr: 0.0011531225524170736
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.4789903927719542
      stderr: 0.1084604280230171
      samples: 301
    xy:
      mean: 3.879236604044563
      stderr: 0.06799486638576413
      samples: 301
    xz:
      mean: -0.021433485209178923
      stderr: 0.07677916801398388
      samples: 301
    yy:
      mean: 0.37640263018686937
      stderr: 0.11018854594090068
      samples: 301
    yz:
      mean: -0.06592201547250502
      stderr: 0.06307783580797946
      samples: 301
    zz:
      mean: 0.38163031034507744
      stderr: 0.10081301070582409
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
      mean: 1.324999999999993
      stderr: 3.9741228851926985e-15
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
      mean: -603.9315428163758
      stderr: 34.0961143114109
      samples: 301
    xy:
      mean: 308.01283724584465
      stderr: 15.744931147887701
      samples: 301
    xz:
      mean: -0.6943471417845997
      stderr: 6.535662097158146
      samples: 301
    yy:
      mean: -602.420496132762
      stderr: 35.123813174580306
      samples: 301
    yz:
      mean: -0.08345084624739169
      stderr: 6.539848711948442
      samples: 301
    zz:
      mean: -474.87747104090084
      stderr: 28.39566075425793
      samples: 301
run:
  dt: 9.984344205063116e-06
  events: 301
  final_strain: 7.000004267761161
  output: results/point-0045.h5
  particle_steps_per_second: 1642682.6814182275
  particles: 500
  seed: 1
  status: complete
  steps: 682507
  wall_seconds: 207.741582632

