coordination:
  Z:
    mean: 3.668385382059799
    stderr: 0.026924240752746156
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1753444801481376
    stderr: 0.02546415193921403
    samples: 301
  Z_s0_s0:
    mean: 1.9683749977306972
    stderr: 0.01858992086763151
    samples: 301
  Z_s0_s1:
    mean: 1.2069694824174424
    stderr: 0.00994889231937959
    samples: 301
  Z_s1:
    mean: 5.015049338027472
    stderr: 0.045219864653468736
    samples: 301
  Z_s1_s0:
    mean: 3.2966479892894336
    stderr: 0.027173840215618833
    samples: 301
  Z_s1_s1:
    mean: 1.7184013487380372
    stderr: 0.036508378982474075
    samples: 301
  Z_sliding:
    mean: 0.8150830564784062
    stderr: 0.01282343139457482
    samples: 301
  Z_sticking:
    mean: 2.8533023255813945
    stderr: 0.038878306041116216
    samples: 301
  Z_within_gap_min:
    mean: 4.64805315614618
    stderr: 0.014868784917494078
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 917.0963455149501
    stderr: 6.7310601881865395
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.668385382059799
    stderr: 0.026924240752746156
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1753444801481376
    stderr: 0.02546415193921403
    samples: 301
  Z_s0_s0:
    mean: 1.9683749977306972
    stderr: 0.01858992086763151
    samples: 301
  Z_s0_s1:
    mean: 1.2069694824174424
    stderr: 0.00994889231937959
    samples: 301
  Z_s1:
    mean: 5.015049338027472
    stderr: 0.045219864653468736
    samples: 301
  Z_s1_s0:
    mean: 3.2966479892894336
    stderr: 0.027173840215618833
    samples: 301
  Z_s1_s1:
    mean: 1.7184013487380372
    stderr: 0.036508378982474075
    samples: 301
  Z_sliding:
    mean: 0.8150830564784062
    stderr: 0.01282343139457482
    samples: 301
  Z_sticking:
    mean: 2.8533023255813945
    stderr: 0.038878306041116216
    samples: 301
  Z_within_gap_min:
    mean: 4.64805315614618
    stderr: 0.014868784917494078
    samples: 301
  Z_without_rattlers:
    mean: 4.113964475438964
    stderr: 0.02188772496187015
    samples: 301
  contacts:
    mean: 917.0963455149501
    stderr: 6.7310601881865395
    samples: 301
  rattler_fraction:
    mean: 0.12764784053156145
    stderr: 0.0030791964377661013
    samples: 301
force_distribution:
  contacts:
    mean: 914.2950819672132
    stderr: 6.7349163508198036
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.22026584384934014
    stderr: 0.004119438615384145
    samples: 61
  fraction_sticking:
    mean: 0.77973415615066
    stderr: 0.004119438615384144
    samples: 61
  mean_normal_force:
    mean: 18233.202789894793
    stderr: 3517.38289911319
    samples: 61
  mean_tangential_force:
    mean: 4396.0676366207335
    stderr: 835.576531819696
    samples: 61
  outside_fraction:
    mean: 0.0011031626130442508
    stderr: 0.00019187658417833944
    samples: 61
  tangential_outside_fraction:
    mean: 0.00046582821756408166
    stderr: 0.00011352598339147572
    samples: 61
  theta_second_moment:
    mean: 1.7265770411967718
    stderr: 0.010247479941552156
    samples: 61
  theta_second_moment_run: 5.460173936187926
  underflow_fraction:
    mean: 0.0005019168040224426
    stderr: 8.694843173916132e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 914.2950819672132
    stderr: 6.7349163508198036
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.22026584384934014
    stderr: 0.004119438615384145
    samples: 61
  fraction_sticking:
    mean: 0.77973415615066
    stderr: 0.004119438615384144
    samples: 61
  mean_normal_force:
    mean: 18233.378693058145
    stderr: 3517.366764667612
    samples: 61
  mean_tangential_force:
    mean: 4396.0676366207335
    stderr: 835.576531819696
    samples: 61
  outside_fraction:
    mean: 0.0006012458090218079
    stderr: 0.00018173724010783117
    samples: 61
  tangential_outside_fraction:
    mean: 0.00046582821756408166
    stderr: 0.00011352598339147572
    samples: 61
  theta_second_moment:
    mean: 1.726554233127534
    stderr: 0.010252996256329588
    samples: 61
  theta_second_moment_run: 5.460159228561627
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1160.8032786885246
    stderr: 3.2129644509209387
    samples: 61
  fraction_frictionless:
    mean: 0.21258953749466844
    stderr: 0.004404069003716452
    samples: 61
  fraction_sliding:
    mean: 0.17276180128240684
    stderr: 0.0027801094009815702
    samples: 61
  fraction_sticking:
    mean: 0.6146486612229248
    stderr: 0.005937248106674302
    samples: 61
  mean_normal_force:
    mean: 15023.472704083935
    stderr: 3033.147762579532
    samples: 61
  mean_tangential_force:
    mean: 3619.86192383185
    stderr: 720.897250955637
    samples: 61
  outside_fraction:
    mean: 0.12072854934419722
    stderr: 0.0025563438790047665
    samples: 61
  tangential_outside_fraction:
    mean: 0.0018791797812495181
    stderr: 0.00022591493104483017
    samples: 61
  theta_second_moment:
    mean: 2.196779822704722
    stderr: 0.018042845346218517
    samples: 61
  theta_second_moment_run: 6.933034554078977
  underflow_fraction:
    mean: 0.11844012398065122
    stderr: 0.0024501934337213737
    samples: 61
mobilization:
  contacts:
    mean: 914.2950819672132
    stderr: 6.7349163508198036
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.22026584384934014
    stderr: 0.004119438615384145
    samples: 61
  sliding_fraction:
    mean: 0.22026584384934014
    stderr: 0.004119438615384145
    samples: 61
  sticking_fraction:
    mean: 0.77973415615066
    stderr: 0.004119438615384144
    samples: 61
physics:
  box: 8.692 x 8.692 x 8.692 (Lees-Edwards offset 1.65718e-06)
  contact_stiffness: 100388305.60208485
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.00388e+08 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 7.71758e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 622 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.6934e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.585"
rheology:
  N1:
    mean: -221.74994309424838
    stderr: 516.8299881007932
    samples: 301
  N2:
    mean: -1573.2277184442523
    stderr: 306.1184104520656
    samples: 301
  eta_s:
    mean: 3883.423922229664
    stderr: 667.7157195747069
    samples: 301
  eta_s_contact:
    mean: 3874.897583473785
    stderr: 667.7651838295805
    samples: 301
  eta_s_kinetic:
    mean: -0.006307946509426291
    stderr: 0.0005722895819049699
    samples: 301
  eta_s_lubrication:
    mean: 6.070146702388907
    stderr: 0.1385817138677487
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4624999999999928
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0009629011151680877
    stderr: 0.00017444147045336299
    samples: 301
  mean_overlap:
    mean: 0.0001670890534682872
    stderr: 2.8028363062905454e-05
    samples: 301
  particle_pressure:
    mean: 9657.682807203046
    stderr: 1737.042552973398
    samples: 301
  shear_stress:
    mean: 3883.423922229664
    stderr: 667.7157195747069
    samples: 301
  stress_contact:
    xx:
      mean: -10329.090805863912
      stderr: 1910.7658639669446
      samples: 301
    xy:
      mean: 3874.897583473785
      stderr: 667.7651838295805
      samples: 301
    xz:
      mean: -103.81833902694589
      stderr: 73.03795966579422
      samples: 301
    yy:
      mean: -10108.369918243165
      stderr: 1794.528764288337
      samples: 301
    yz:
      mean: -49.844541213379856
      stderr: 40.39773432908949
      samples: 301
    zz:
      mean: -8535.531268549665
      stderr: 1516.2893355635165
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.04138213136340639
      stderr: 0.0027296596018178006
      samples: 301
    xy:
      mean: -0.006307946509426291
      stderr: 0.0005722895819049699
      samples: 301
    xz:
      mean: 0.0003666435182316639
      stderr: 0.0003076886076545962
      samples: 301
    yy:
      mean: -0.04145066882855853
      stderr: 0.002680726695420329
      samples: 301
    yz:
      mean: 0.0002561059218749907
      stderr: 0.0005301838582361781
      samples: 301
    zz:
      mean: -0.03734213967707403
      stderr: 0.0028229272448324675
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7931540853526536
      stderr: 0.2258617061518874
      samples: 301
    xy:
      mean: 6.070146702388907
      stderr: 0.1385817138677487
      samples: 301
    xz:
      mean: 0.04298287867614459
      stderr: 0.12237986346950631
      samples: 301
    yy:
      mean: 0.2359699256130332
      stderr: 0.25272001351952944
      samples: 301
    yz:
      mean: -0.039280654938193556
      stderr: 0.1431029701300033
      samples: 301
    zz:
      mean: 0.6209301472178566
      stderr: 0.25682118643330815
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
      mean: 1.4624999999999928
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
      mean: -10329.925342080618
      stderr: 1910.7991691693992
      samples: 301
    xy:
      mean: 3883.423922229664
      stderr: 667.7157195747069
      samples: 301
    xz:
      mean: -103.77498950475149
      stderr: 73.10193632823021
      samples: 301
    yy:
      mean: -10108.175398986374
      stderr: 1794.5366644487144
      samples: 301
    yz:
      mean: -49.88356576239614
      stderr: 40.39639573026862
      samples: 301
    zz:
      mean: -8534.947680542124
      stderr: 1516.268894917736
      samples: 301
run:
  dt: 3.2086520159857392e-06
  events: 301
  final_strain: 7.000000190672599
  output: results/point-0033.h5
  particle_steps_per_second: 1333152.0822882252
  particles: 500
  seed: 1
  status: complete
  steps: 2100671
  wall_seconds: 787.858725163

