coordination:
  Z:
    mean: 3.0349235880398684
    stderr: 0.023877055584969473
    samples: 301
  Z_frictionless:
    mean: 0.24483720930232553
    stderr: 0.01771602166833434
    samples: 301
  Z_s0:
    mean: 2.6302035110651194
    stderr: 0.02345290240115258
    samples: 301
  Z_s0_s0:
    mean: 1.655556160702939
    stderr: 0.022902057405123508
    samples: 301
  Z_s0_s1:
    mean: 0.9746473503621804
    stderr: 0.008215724875648985
    samples: 301
  Z_s1:
    mean: 4.1403530520156675
    stderr: 0.031021488407946846
    samples: 301
  Z_s1_s0:
    mean: 2.6620964942728227
    stderr: 0.022439964958862187
    samples: 301
  Z_s1_s1:
    mean: 1.4782565577428473
    stderr: 0.023405881099668072
    samples: 301
  Z_sliding:
    mean: 0.8247840531561471
    stderr: 0.010190441534439659
    samples: 301
  Z_sticking:
    mean: 1.9653023255813955
    stderr: 0.035975176633444114
    samples: 301
  Z_within_gap_min:
    mean: 3.9336079734219287
    stderr: 0.01557326346894562
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 758.7308970099667
    stderr: 5.969263896242361
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.0349235880398684
    stderr: 0.023877055584969473
    samples: 301
  Z_frictionless:
    mean: 0.24483720930232553
    stderr: 0.01771602166833434
    samples: 301
  Z_s0:
    mean: 2.6302035110651194
    stderr: 0.02345290240115258
    samples: 301
  Z_s0_s0:
    mean: 1.655556160702939
    stderr: 0.022902057405123508
    samples: 301
  Z_s0_s1:
    mean: 0.9746473503621804
    stderr: 0.008215724875648985
    samples: 301
  Z_s1:
    mean: 4.1403530520156675
    stderr: 0.031021488407946846
    samples: 301
  Z_s1_s0:
    mean: 2.6620964942728227
    stderr: 0.022439964958862187
    samples: 301
  Z_s1_s1:
    mean: 1.4782565577428473
    stderr: 0.023405881099668072
    samples: 301
  Z_sliding:
    mean: 0.8247840531561471
    stderr: 0.010190441534439659
    samples: 301
  Z_sticking:
    mean: 1.9653023255813955
    stderr: 0.035975176633444114
    samples: 301
  Z_within_gap_min:
    mean: 3.9336079734219287
    stderr: 0.01557326346894562
    samples: 301
  Z_without_rattlers:
    mean: 3.499167270948039
    stderr: 0.019860006176698038
    samples: 301
  contacts:
    mean: 758.7308970099667
    stderr: 5.969263896242361
    samples: 301
  rattler_fraction:
    mean: 0.19073089700996673
    stderr: 0.004534941821528997
    samples: 301
force_distribution:
  contacts:
    mean: 760.0983606557377
    stderr: 5.677431950970902
    samples: 61
  fraction_frictionless:
    mean: 0.08385328240649045
    stderr: 0.004719622121329118
    samples: 61
  fraction_sliding:
    mean: 0.2720849628045032
    stderr: 0.0030111061190835455
    samples: 61
  fraction_sticking:
    mean: 0.6440617547890065
    stderr: 0.005227087517529792
    samples: 61
  mean_normal_force:
    mean: 361.97782557470646
    stderr: 17.486205761741356
    samples: 61
  mean_tangential_force:
    mean: 100.76018644943196
    stderr: 4.532909919185543
    samples: 61
  outside_fraction:
    mean: 0.0025906933976245546
    stderr: 0.00038853376872257094
    samples: 61
  tangential_outside_fraction:
    mean: 0.0011577217929546997
    stderr: 0.00023823652074717356
    samples: 61
  theta_second_moment:
    mean: 1.8932133355442553
    stderr: 0.018975006230029356
    samples: 61
  theta_second_moment_run: 2.0314699684400277
  underflow_fraction:
    mean: 0.0007499164551658131
    stderr: 0.0001238361726934234
    samples: 61
force_distribution_contact:
  contacts:
    mean: 760.0983606557377
    stderr: 5.677431950970902
    samples: 61
  fraction_frictionless:
    mean: 0.08385328240649045
    stderr: 0.004719622121329118
    samples: 61
  fraction_sliding:
    mean: 0.2720849628045032
    stderr: 0.0030111061190835455
    samples: 61
  fraction_sticking:
    mean: 0.6440617547890065
    stderr: 0.005227087517529792
    samples: 61
  mean_normal_force:
    mean: 361.96264739179446
    stderr: 17.4927004443758
    samples: 61
  mean_tangential_force:
    mean: 100.76018644943196
    stderr: 4.532909919185543
    samples: 61
  outside_fraction:
    mean: 0.0018407769424587414
    stderr: 0.00038525809505593115
    samples: 61
  tangential_outside_fraction:
    mean: 0.0011577217929546997
    stderr: 0.00023823652074717356
    samples: 61
  theta_second_moment:
    mean: 1.8927863669092995
    stderr: 0.018985155000098064
    samples: 61
  theta_second_moment_run: 2.0314832547987103
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 983.5901639344262
    stderr: 4.500817980341085
    samples: 61
  fraction_frictionless:
    mean: 0.291722063782635
    stderr: 0.006545912630900475
    samples: 61
  fraction_sliding:
    mean: 0.21022077933417563
    stderr: 0.0026960067781523645
    samples: 61
  fraction_sticking:
    mean: 0.49805715688318947
    stderr: 0.005788606557857692
    samples: 61
  mean_normal_force:
    mean: 281.3527790481596
    stderr: 14.447546173724705
    samples: 61
  mean_tangential_force:
    mean: 78.29753062602711
    stderr: 3.7542389485365235
    samples: 61
  outside_fraction:
    mean: 0.14710137542491186
    stderr: 0.002816127708097284
    samples: 61
  tangential_outside_fraction:
    mean: 0.004487955171217375
    stderr: 0.0004428471664767701
    samples: 61
  theta_second_moment:
    mean: 2.469097163279337
    stderr: 0.03397249399340905
    samples: 61
  theta_second_moment_run: 2.6367868190086927
  underflow_fraction:
    mean: 0.1417542535135569
    stderr: 0.002479835792590337
    samples: 61
mobilization:
  contacts:
    mean: 760.0983606557377
    stderr: 5.677431950970902
    samples: 61
  frictional_fraction:
    mean: 0.9161467175935096
    stderr: 0.00471962212132912
    samples: 61
  mobilized_fraction:
    mean: 0.2720849628045032
    stderr: 0.0030111061190835455
    samples: 61
  sliding_fraction:
    mean: 0.2720849628045032
    stderr: 0.0030111061190835455
    samples: 61
  sticking_fraction:
    mean: 0.6440617547890065
    stderr: 0.005227087517529792
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 0.000110232)
  contact_stiffness: 3539120.2084152605
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.53912e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.63857e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 337 times so far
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
    mean: -7.1563106079590995
    stderr: 3.532242886132762
    samples: 301
  N2:
    mean: -34.79488640201842
    stderr: 3.5272137917701607
    samples: 301
  eta_s:
    mean: 97.667723407049
    stderr: 5.7832910377749975
    samples: 301
  eta_s_contact:
    mean: 90.59749138396512
    stderr: 5.806662142771825
    samples: 301
  eta_s_kinetic:
    mean: 0.000441685287896888
    stderr: 9.539884572042481e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.719790337795922
    stderr: 0.048479979221696404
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
    mean: 0.000643639228678291
    stderr: 3.625911510895555e-05
    samples: 301
  mean_overlap:
    mean: 0.00010299394041621289
    stderr: 6.662894844881499e-06
    samples: 301
  particle_pressure:
    mean: 153.65944744199706
    stderr: 11.000254155963692
    samples: 301
  shear_stress:
    mean: 97.667723407049
    stderr: 5.7832910377749975
    samples: 301
  stress_contact:
    xx:
      mean: -169.35369998785427
      stderr: 12.049640926480714
      samples: 301
    xy:
      mean: 90.59749138396512
      stderr: 5.806662142771825
      samples: 301
    xz:
      mean: -2.3111242605913396
      stderr: 1.8119352532938728
      samples: 301
    yy:
      mean: -163.18043714361875
      stderr: 11.508242008629798
      samples: 301
    yz:
      mean: 1.6952233319149095
      stderr: 1.6316367399420426
      samples: 301
    zz:
      mean: -128.47125553447847
      stderr: 9.730619112876536
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.008493255980474254
      stderr: 0.0002864897237792351
      samples: 301
    xy:
      mean: 0.000441685287896888
      stderr: 9.539884572042481e-05
      samples: 301
    xz:
      mean: -0.0001739776214982611
      stderr: 8.356581883396724e-05
      samples: 301
    yy:
      mean: -0.008799893568570477
      stderr: 0.00039146629033260635
      samples: 301
    yz:
      mean: -0.00015307184297296488
      stderr: 0.00010384208611792392
      samples: 301
    zz:
      mean: -0.006488735378834129
      stderr: 0.00044251771864773514
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.666423404141113
      stderr: 0.09139684404282282
      samples: 301
    xy:
      mean: 4.719790337795922
      stderr: 0.048479979221696404
      samples: 301
    xz:
      mean: -0.04226090406652963
      stderr: 0.047299396721383696
      samples: 301
    yy:
      mean: 0.3169309971705946
      stderr: 0.08646626129197836
      samples: 301
    yz:
      mean: -0.03182140394110376
      stderr: 0.0469202814522475
      samples: 301
    zz:
      mean: 0.40032463185892625
      stderr: 0.07748354940299995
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
      mean: -170.02861664797587
      stderr: 12.0658367827434
      samples: 301
    xy:
      mean: 97.667723407049
      stderr: 5.7832910377749975
      samples: 301
    xz:
      mean: -2.35355914227937
      stderr: 1.8585440735819558
      samples: 301
    yy:
      mean: -162.87230604001672
      stderr: 11.548046304140781
      samples: 301
    yz:
      mean: 1.663248856130833
      stderr: 1.6286858469360685
      samples: 301
    zz:
      mean: -128.07741963799845
      stderr: 9.795207858867297
      samples: 301
run:
  dt: 1.708899507817717e-05
  events: 301
  final_strain: 7.00001234812069
  output: results/point-0053.h5
  particle_steps_per_second: 1312914.07710425
  particles: 500
  seed: 1
  status: complete
  steps: 401762
  wall_seconds: 153.00391968

