coordination:
  Z:
    mean: 2.14689700996678
    stderr: 0.030721683586754887
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.8576057948913456
    stderr: 0.04041184296358441
    samples: 301
  Z_s0_s0:
    mean: 1.169598605740428
    stderr: 0.023878900355248957
    samples: 301
  Z_s0_s1:
    mean: 0.6880071891509174
    stderr: 0.022604428774527806
    samples: 301
  Z_s1:
    mean: 2.9370506272623573
    stderr: 0.035060604497617394
    samples: 301
  Z_s1_s0:
    mean: 1.8791838151435527
    stderr: 0.06174045471251606
    samples: 301
  Z_s1_s1:
    mean: 1.0578668121188077
    stderr: 0.026681558378432075
    samples: 301
  Z_sliding:
    mean: 0.3897408637873757
    stderr: 0.0046874371065148135
    samples: 301
  Z_sticking:
    mean: 1.7571561461794016
    stderr: 0.040046681890431465
    samples: 301
  Z_within_gap_min:
    mean: 2.9626976744186035
    stderr: 0.03649248720963161
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 536.7242524916943
    stderr: 7.680420896688711
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.14689700996678
    stderr: 0.030721683586754887
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.8576057948913456
    stderr: 0.04041184296358441
    samples: 301
  Z_s0_s0:
    mean: 1.169598605740428
    stderr: 0.023878900355248957
    samples: 301
  Z_s0_s1:
    mean: 0.6880071891509174
    stderr: 0.022604428774527806
    samples: 301
  Z_s1:
    mean: 2.9370506272623573
    stderr: 0.035060604497617394
    samples: 301
  Z_s1_s0:
    mean: 1.8791838151435527
    stderr: 0.06174045471251606
    samples: 301
  Z_s1_s1:
    mean: 1.0578668121188077
    stderr: 0.026681558378432075
    samples: 301
  Z_sliding:
    mean: 0.3897408637873757
    stderr: 0.0046874371065148135
    samples: 301
  Z_sticking:
    mean: 1.7571561461794016
    stderr: 0.040046681890431465
    samples: 301
  Z_within_gap_min:
    mean: 2.9626976744186035
    stderr: 0.03649248720963161
    samples: 301
  Z_without_rattlers:
    mean: 2.773968618248378
    stderr: 0.02466197672690966
    samples: 301
  contacts:
    mean: 536.7242524916943
    stderr: 7.680420896688711
    samples: 301
  rattler_fraction:
    mean: 0.3759335548172758
    stderr: 0.011774937449959597
    samples: 301
force_distribution:
  contacts:
    mean: 536.9180327868852
    stderr: 6.5538491680927145
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.18313593589605853
    stderr: 0.003764330840487987
    samples: 61
  fraction_sticking:
    mean: 0.8168640641039411
    stderr: 0.0037643308404879624
    samples: 61
  mean_normal_force:
    mean: 96.02458799595426
    stderr: 4.320340633114825
    samples: 61
  mean_tangential_force:
    mean: 37.519027421315606
    stderr: 1.5803422118468204
    samples: 61
  outside_fraction:
    mean: 0.003141545344099976
    stderr: 0.0005422808511407082
    samples: 61
  tangential_outside_fraction:
    mean: 0.001215736970827576
    stderr: 0.0003173188609145299
    samples: 61
  theta_second_moment:
    mean: 1.906651645462381
    stderr: 0.018115850780504598
    samples: 61
  theta_second_moment_run: 1.9724708438416754
  underflow_fraction:
    mean: 0.0013094710064475764
    stderr: 0.00019866723063187444
    samples: 61
force_distribution_contact:
  contacts:
    mean: 536.9180327868852
    stderr: 6.5538491680927145
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.18313593589605853
    stderr: 0.003764330840487987
    samples: 61
  fraction_sticking:
    mean: 0.8168640641039411
    stderr: 0.0037643308404879624
    samples: 61
  mean_normal_force:
    mean: 96.05068511846153
    stderr: 4.320536735072357
    samples: 61
  mean_tangential_force:
    mean: 37.519027421315606
    stderr: 1.5803422118468204
    samples: 61
  outside_fraction:
    mean: 0.001768593273264031
    stderr: 0.00040018446312114667
    samples: 61
  tangential_outside_fraction:
    mean: 0.001215736970827576
    stderr: 0.0003173188609145299
    samples: 61
  theta_second_moment:
    mean: 1.905254523497902
    stderr: 0.01815507376397864
    samples: 61
  theta_second_moment_run: 1.9712206840247117
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 740.5245901639345
    stderr: 6.038922774230655
    samples: 61
  fraction_frictionless:
    mean: 0.2751902861064261
    stderr: 0.003881662895148191
    samples: 61
  fraction_sliding:
    mean: 0.13262074742758148
    stderr: 0.0016716275463717213
    samples: 61
  fraction_sticking:
    mean: 0.5921889664659923
    stderr: 0.004777963001917223
    samples: 61
  mean_normal_force:
    mean: 69.84719020330735
    stderr: 3.3857207613455254
    samples: 61
  mean_tangential_force:
    mean: 27.246639706200586
    stderr: 1.0418771270668152
    samples: 61
  outside_fraction:
    mean: 0.18265782046785145
    stderr: 0.004035388824180693
    samples: 61
  tangential_outside_fraction:
    mean: 0.005587587574495437
    stderr: 0.0005295383708159863
    samples: 61
  theta_second_moment:
    mean: 2.665281647791656
    stderr: 0.033397003071579286
    samples: 61
  theta_second_moment_run: 2.7472741493927306
  underflow_fraction:
    mean: 0.17505235499728602
    stderr: 0.0037673734024883114
    samples: 61
mobilization:
  contacts:
    mean: 536.9180327868852
    stderr: 6.5538491680927145
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.18313593589605853
    stderr: 0.003764330840487987
    samples: 61
  sliding_fraction:
    mean: 0.18313593589605853
    stderr: 0.003764330840487987
    samples: 61
  sticking_fraction:
    mean: 0.8168640641039411
    stderr: 0.0037643308404879624
    samples: 61
physics:
  box: 9.34987 x 9.34987 x 9.34987 (Lees-Edwards offset 6.83354e-05)
  contact_stiffness: 735780.6708742462
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 735781 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000121562 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 271 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.78133e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.47"
rheology:
  N1:
    mean: -1.6234149845074826
    stderr: 0.5134329920583995
    samples: 301
  N2:
    mean: -10.455522424547826
    stderr: 0.5974303881131965
    samples: 301
  eta_s:
    mean: 25.62999482571346
    stderr: 0.7762606353413825
    samples: 301
  eta_s_contact:
    mean: 20.65539357273991
    stderr: 0.7777772703486593
    samples: 301
  eta_s_kinetic:
    mean: 0.0009822602134769822
    stderr: 4.255125489684376e-05
    samples: 301
  eta_s_lubrication:
    mean: 2.798618992760051
    stderr: 0.028694565949147405
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.1750000000000065
    stderr: 4.1023203976182695e-15
    samples: 301
  max_overlap:
    mean: 0.0007874258169696963
    stderr: 3.2509495977253486e-05
    samples: 301
  mean_overlap:
    mean: 0.00013138694125506702
    stderr: 4.545386561117005e-06
    samples: 301
  particle_pressure:
    mean: 25.042496152682816
    stderr: 1.0851795855029425
    samples: 301
  shear_stress:
    mean: 25.62999482571346
    stderr: 0.7762606353413825
    samples: 301
  stress_contact:
    xx:
      mean: -29.082800544933306
      stderr: 1.2838960346193644
      samples: 301
    xy:
      mean: 20.65539357273991
      stderr: 0.7777772703486593
      samples: 301
    xz:
      mean: -0.5664010606966899
      stderr: 0.6891601337213947
      samples: 301
    yy:
      mean: -28.1960293465928
      stderr: 1.1741079537499195
      samples: 301
    yz:
      mean: 0.25173435902527647
      stderr: 0.811603932884167
      samples: 301
    zz:
      mean: -17.746500509395858
      stderr: 0.8603165185010985
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.004411716538471937
      stderr: 0.0001572855154295162
      samples: 301
    xy:
      mean: 0.0009822602134769822
      stderr: 4.255125489684376e-05
      samples: 301
    xz:
      mean: 0.0001061099506341769
      stderr: 3.723513550225782e-05
      samples: 301
    yy:
      mean: -0.004454098525984788
      stderr: 0.00011760094001113875
      samples: 301
    yz:
      mean: 2.455805581412412e-06
      stderr: 5.777684008558355e-05
      samples: 301
    zz:
      mean: -0.002866269456538387
      stderr: 0.00011132140721847056
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5227346890652904
      stderr: 0.08805696026518442
      samples: 301
    xy:
      mean: 2.798618992760051
      stderr: 0.028694565949147405
      samples: 301
    xz:
      mean: -0.03797577975402504
      stderr: 0.021418905598400876
      samples: 301
    yy:
      mean: 0.21395147908919804
      stderr: 0.07047427726523066
      samples: 301
    yz:
      mean: 0.017344659994975715
      stderr: 0.025611422313121912
      samples: 301
    zz:
      mean: 0.2183572373706283
      stderr: 0.035513989033690185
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
      mean: 1.1750000000000065
      stderr: 4.1023203976182695e-15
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
      mean: -29.60994695053706
      stderr: 1.293577152126702
      samples: 301
    xy:
      mean: 25.62999482571346
      stderr: 0.7762606353413825
      samples: 301
    xz:
      mean: -0.6042707305000802
      stderr: 0.6821460882477249
      samples: 301
    yy:
      mean: -27.986531966029602
      stderr: 1.1893379846066798
      samples: 301
    yz:
      mean: 0.2690814748258338
      stderr: 0.8388306433513886
      samples: 301
    zz:
      mean: -17.53100954148175
      stderr: 0.8757195342560449
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0034.h5
  particle_steps_per_second: 2921085.5557606616
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 56.153096809

