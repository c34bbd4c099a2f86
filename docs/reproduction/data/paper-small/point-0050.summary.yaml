coordination:
  Z:
    mean: 3.0734219269103007
    stderr: 0.01858124362932862
    samples: 301
  Z_frictionless:
    mean: 0.0030697674418604676
    stderr: 0.00021035051914600498
    samples: 301
  Z_s0:
    mean: 2.6711598859902335
    stderr: 0.016854076597307012
    samples: 301
  Z_s0_s0:
    mean: 1.6766334440753046
    stderr: 0.013514875569317276
    samples: 301
  Z_s0_s1:
    mean: 0.9945264419149286
    stderr: 0.00856111248723779
    samples: 301
  Z_s1:
    mean: 4.1721376506173415
    stderr: 0.032291844247144395
    samples: 301
  Z_s1_s0:
    mean: 2.716393117469133
    stderr: 0.023383337092007715
    samples: 301
  Z_s1_s1:
    mean: 1.4557445331482128
    stderr: 0.04746800466781113
    samples: 301
  Z_sliding:
    mean: 1.0678405315614623
    stderr: 0.010109444667076325
    samples: 301
  Z_sticking:
    mean: 2.002511627906977
    stderr: 0.025841527343158435
    samples: 301
  Z_within_gap_min:
    mean: 3.943215946843858
    stderr: 0.014568018134269427
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 768.3554817275748
    stderr: 4.6453109073321555
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.0734219269103007
    stderr: 0.01858124362932862
    samples: 301
  Z_frictionless:
    mean: 0.0030697674418604676
    stderr: 0.00021035051914600498
    samples: 301
  Z_s0:
    mean: 2.6711598859902335
    stderr: 0.016854076597307012
    samples: 301
  Z_s0_s0:
    mean: 1.6766334440753046
    stderr: 0.013514875569317276
    samples: 301
  Z_s0_s1:
    mean: 0.9945264419149286
    stderr: 0.00856111248723779
    samples: 301
  Z_s1:
    mean: 4.1721376506173415
    stderr: 0.032291844247144395
    samples: 301
  Z_s1_s0:
    mean: 2.716393117469133
    stderr: 0.023383337092007715
    samples: 301
  Z_s1_s1:
    mean: 1.4557445331482128
    stderr: 0.04746800466781113
    samples: 301
  Z_sliding:
    mean: 1.0678405315614623
    stderr: 0.010109444667076325
    samples: 301
  Z_sticking:
    mean: 2.002511627906977
    stderr: 0.025841527343158435
    samples: 301
  Z_within_gap_min:
    mean: 3.943215946843858
    stderr: 0.014568018134269427
    samples: 301
  Z_without_rattlers:
    mean: 3.5172747193601035
    stderr: 0.016287706994836598
    samples: 301
  contacts:
    mean: 768.3554817275748
    stderr: 4.6453109073321555
    samples: 301
  rattler_fraction:
    mean: 0.18158803986710964
    stderr: 0.00271890995142928
    samples: 301
force_distribution:
  contacts:
    mean: 766.4426229508197
    stderr: 7.099695093361281
    samples: 61
  fraction_frictionless:
    mean: 0.0009442446425293314
    stderr: 0.0001438642690731516
    samples: 61
  fraction_sliding:
    mean: 0.3478990811537465
    stderr: 0.004605831819670435
    samples: 61
  fraction_sticking:
    mean: 0.6511566742037244
    stderr: 0.0046526555311301775
    samples: 61
  mean_normal_force:
    mean: 371.8379304591252
    stderr: 19.523754176654545
    samples: 61
  mean_tangential_force:
    mean: 103.88377713429249
    stderr: 5.05461972126851
    samples: 61
  outside_fraction:
    mean: 0.001464151266608608
    stderr: 0.00028476352720287787
    samples: 61
  tangential_outside_fraction:
    mean: 0.0009487924554442919
    stderr: 0.00018303417892262755
    samples: 61
  theta_second_moment:
    mean: 1.8763491990521173
    stderr: 0.016268246992600474
    samples: 61
  theta_second_moment_run: 2.0098745284927677
  underflow_fraction:
    mean: 0.0005262226487220763
    stderr: 0.00011315201464557389
    samples: 61
force_distribution_contact:
  contacts:
    mean: 766.4426229508197
    stderr: 7.099695093361281
    samples: 61
  fraction_frictionless:
    mean: 0.0009442446425293314
    stderr: 0.0001438642690731516
    samples: 61
  fraction_sliding:
    mean: 0.3478990811537465
    stderr: 0.004605831819670435
    samples: 61
  fraction_sticking:
    mean: 0.6511566742037244
    stderr: 0.0046526555311301775
    samples: 61
  mean_normal_force:
    mean: 371.8071132449163
    stderr: 19.526100394384464
    samples: 61
  mean_tangential_force:
    mean: 103.88377713429249
    stderr: 5.05461972126851
    samples: 61
  outside_fraction:
    mean: 0.0009379286178865314
    stderr: 0.00025727298992304036
    samples: 61
  tangential_outside_fraction:
    mean: 0.0009487924554442919
    stderr: 0.00018303417892262755
    samples: 61
  theta_second_moment:
    mean: 1.8765986708131077
    stderr: 0.01620049953240375
    samples: 61
  theta_second_moment_run: 2.009793562547088
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 987.2131147540983
    stderr: 5.328647155741453
    samples: 61
  fraction_frictionless:
    mean: 0.22441316644675394
    stderr: 0.0028507082505222097
    samples: 61
  fraction_sliding:
    mean: 0.2698111662641468
    stderr: 0.003240037901060171
    samples: 61
  fraction_sticking:
    mean: 0.5057756672890993
    stderr: 0.0055251060522868815
    samples: 61
  mean_normal_force:
    mean: 290.2224873143317
    stderr: 16.155595283877005
    samples: 61
  mean_tangential_force:
    mean: 81.03496473098593
    stderr: 4.19670345415564
    samples: 61
  outside_fraction:
    mean: 0.14315131352565683
    stderr: 0.002375040507523847
    samples: 61
  tangential_outside_fraction:
    mean: 0.0037623540175236642
    stderr: 0.0004591660978739782
    samples: 61
  theta_second_moment:
    mean: 2.4278650730181317
    stderr: 0.022834867383419156
    samples: 61
  theta_second_moment_run: 2.5950313626921964
  underflow_fraction:
    mean: 0.13866257596635756
    stderr: 0.0021887168651671153
    samples: 61
mobilization:
  contacts:
    mean: 766.4426229508197
    stderr: 7.099695093361281
    samples: 61
  frictional_fraction:
    mean: 0.9990557553574708
    stderr: 0.00014386426907315073
    samples: 61
  mobilized_fraction:
    mean: 0.3478990811537465
    stderr: 0.004605831819670435
    samples: 61
  sliding_fraction:
    mean: 0.3478990811537465
    stderr: 0.004605831819670435
    samples: 61
  sticking_fraction:
    mean: 0.6511566742037244
    stderr: 0.0046526555311301775
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 0.0001157)
  contact_stiffness: 3398411.030950128
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.39841e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000109976 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 334 times so far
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
    mean: -8.824936126464769
    stderr: 3.404744080988832
    samples: 301
  N2:
    mean: -34.52452225413599
    stderr: 5.576419521572478
    samples: 301
  eta_s:
    mean: 100.8839708828194
    stderr: 4.716562104849082
    samples: 301
  eta_s_contact:
    mean: 93.88946271792886
    stderr: 4.72738273122241
    samples: 301
  eta_s_kinetic:
    mean: 0.0005765401398425025
    stderr: 8.419902750631064e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.643931624750751
    stderr: 0.05011817409651941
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
    mean: 0.0006419974957842757
    stderr: 3.522210372705475e-05
    samples: 301
  mean_overlap:
    mean: 0.00010941741204056444
    stderr: 5.740287102419879e-06
    samples: 301
  particle_pressure:
    mean: 158.24196903917556
    stderr: 9.311637859413047
    samples: 301
  shear_stress:
    mean: 100.8839708828194
    stderr: 4.716562104849082
    samples: 301
  stress_contact:
    xx:
      mean: -174.9513905521556
      stderr: 10.46929127494027
      samples: 301
    xy:
      mean: 93.88946271792886
      stderr: 4.72738273122241
      samples: 301
    xz:
      mean: -0.3097524803048634
      stderr: 1.1279409661563422
      samples: 301
    yy:
      mean: -167.02375302482852
      stderr: 9.873641431491684
      samples: 301
    yz:
      mean: -1.0640239314943052
      stderr: 1.5003211192502697
      samples: 301
    zz:
      mean: -132.70090916331574
      stderr: 7.998687609516782
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.008906496990196938
      stderr: 0.0004456252748926738
      samples: 301
    xy:
      mean: 0.0005765401398425025
      stderr: 8.419902750631064e-05
      samples: 301
    xz:
      mean: -0.00021483345090577037
      stderr: 6.286964676182057e-05
      samples: 301
    yy:
      mean: -0.00856944112852834
      stderr: 0.00036012554789553345
      samples: 301
    yz:
      mean: 1.0385759226363337e-05
      stderr: 9.571526310567851e-05
      samples: 301
    zz:
      mean: -0.006557707248509489
      stderr: 0.00031851514316551504
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6731368257182841
      stderr: 0.06752531815002165
      samples: 301
    xy:
      mean: 4.643931624750751
      stderr: 0.05011817409651941
      samples: 301
    xz:
      mean: 0.0007667962078729706
      stderr: 0.04249664670856285
      samples: 301
    yy:
      mean: 0.2238247175576381
      stderr: 0.07325029067293368
      samples: 301
    yz:
      mean: 0.00279737236762142
      stderr: 0.05431327438737626
      samples: 301
    zz:
      mean: 0.4234913763008785
      stderr: 0.058606531148693936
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
      mean: -175.63343387486412
      stderr: 10.491335124787389
      samples: 301
    xy:
      mean: 100.8839708828194
      stderr: 4.716562104849082
      samples: 301
    xz:
      mean: -0.309200517547897
      stderr: 1.1394845920188166
      samples: 301
    yy:
      mean: -166.80849774839942
      stderr: 9.900256604401063
      samples: 301
    yz:
      mean: -1.0612161733674579
      stderr: 1.517007283563401
      samples: 301
    zz:
      mean: -132.28397549426347
      stderr: 8.001155337961992
      samples: 301
run:
  dt: 1.7439186786194944e-05
  events: 301
  final_strain: 7.000012960663711
  output: results/point-0050.h5
  particle_steps_per_second: 1601733.3082003281
  particles: 500
  seed: 1
  status: complete
  steps: 394456
  wall_seconds: 123.134106652

