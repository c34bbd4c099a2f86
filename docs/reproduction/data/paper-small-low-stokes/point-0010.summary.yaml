coordination:
  Z:
    mean: 2.1567682119205314
    stderr: 0.05116062804074843
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 1.870535229616763
    stderr: 0.05755142124184963
    samples: 151
  Z_s0_s0:
    mean: 1.1786270039445583
    stderr: 0.05158776412229857
    samples: 151
  Z_s0_s1:
    mean: 0.6919082256722033
    stderr: 0.009142574031807524
    samples: 151
  Z_s1:
    mean: 2.9385687456755947
    stderr: 0.07101435939421667
    samples: 151
  Z_s1_s0:
    mean: 1.8898388850449752
    stderr: 0.024971508176429548
    samples: 151
  Z_s1_s1:
    mean: 1.0487298606306217
    stderr: 0.04483899915001169
    samples: 151
  Z_sliding:
    mean: 0.02656953642384108
    stderr: 0.00115714053200008
    samples: 151
  Z_sticking:
    mean: 2.1301986754966897
    stderr: 0.05235347559460378
    samples: 151
  Z_within_gap_min:
    mean: 2.8622251655629127
    stderr: 0.05169954060032372
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 539.1920529801324
    stderr: 12.790157010187071
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 2.1567682119205314
    stderr: 0.05116062804074843
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 1.870535229616763
    stderr: 0.05755142124184963
    samples: 151
  Z_s0_s0:
    mean: 1.1786270039445583
    stderr: 0.05158776412229857
    samples: 151
  Z_s0_s1:
    mean: 0.6919082256722033
    stderr: 0.009142574031807524
    samples: 151
  Z_s1:
    mean: 2.9385687456755947
    stderr: 0.07101435939421667
    samples: 151
  Z_s1_s0:
    mean: 1.8898388850449752
    stderr: 0.024971508176429548
    samples: 151
  Z_s1_s1:
    mean: 1.0487298606306217
    stderr: 0.04483899915001169
    samples: 151
  Z_sliding:
    mean: 0.02656953642384108
    stderr: 0.00115714053200008
    samples: 151
  Z_sticking:
    mean: 2.1301986754966897
    stderr: 0.05235347559460378
    samples: 151
  Z_within_gap_min:
    mean: 2.8622251655629127
    stderr: 0.05169954060032372
    samples: 151
  Z_without_rattlers:
    mean: 2.7852475457042543
    stderr: 0.022283237120145585
    samples: 151
  contacts:
    mean: 539.1920529801324
    stderr: 12.790157010187071
    samples: 151
  rattler_fraction:
    mean: 0.3582384105960265
    stderr: 0.017920139086583384
    samples: 151
force_distribution:
  contacts:
    mean: 540.1290322580645
    stderr: 10.672038972206304
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.013191143648699898
    stderr: 0.000988436384991057
    samples: 31
  fraction_sticking:
    mean: 0.9868088563513
    stderr: 0.0009884363849910608
    samples: 31
  mean_normal_force:
    mean: 100.10443984356586
    stderr: 4.514904149712922
    samples: 31
  mean_tangential_force:
    mean: 47.73075526287399
    stderr: 2.2120954589223722
    samples: 31
  outside_fraction:
    mean: 0.0022090001097567332
    stderr: 0.0004733263800512387
    samples: 31
  tangential_outside_fraction:
    mean: 0.0006279315301185366
    stderr: 0.00032907331211272833
    samples: 31
  theta_second_moment:
    mean: 1.8528835512874786
    stderr: 0.013470033562681236
    samples: 31
  theta_second_moment_run: 1.8891316808824916
  underflow_fraction:
    mean: 0.001072239066290443
    stderr: 0.00026654365141911873
    samples: 31
force_distribution_contact:
  contacts:
    mean: 540.1290322580645
    stderr: 10.672038972206304
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.013191143648699898
    stderr: 0.000988436384991057
    samples: 31
  fraction_sticking:
    mean: 0.9868088563513
    stderr: 0.0009884363849910608
    samples: 31
  mean_normal_force:
    mean: 100.15010624656989
    stderr: 4.5010835033829375
    samples: 31
  mean_tangential_force:
    mean: 47.73075526287399
    stderr: 2.2120954589223722
    samples: 31
  outside_fraction:
    mean: 0.00113676104346629
    stderr: 0.0003087416118729555
    samples: 31
  tangential_outside_fraction:
    mean: 0.0006279315301185366
    stderr: 0.00032907331211272833
    samples: 31
  theta_second_moment:
    mean: 1.8530332226595456
    stderr: 0.013485965165877533
    samples: 31
  theta_second_moment_run: 1.8889708477782692
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 716
    stderr: 9.79043811948314
    samples: 31
  fraction_frictionless:
    mean: 0.2458079759525533
    stderr: 0.0039281804544144235
    samples: 31
  fraction_sliding:
    mean: 0.009923818172741973
    stderr: 0.0007206404198139578
    samples: 31
  fraction_sticking:
    mean: 0.7442682058747049
    stderr: 0.004751732008526278
    samples: 31
  mean_normal_force:
    mean: 75.67081786070611
    stderr: 3.83838264467839
    samples: 31
  mean_tangential_force:
    mean: 36.03740501841599
    stderr: 1.8783791561419763
    samples: 31
  outside_fraction:
    mean: 0.15954489394236365
    stderr: 0.004225920938637977
    samples: 31
  tangential_outside_fraction:
    mean: 0.003150608058155454
    stderr: 0.0006215551926657448
    samples: 31
  theta_second_moment:
    mean: 2.4880322475119234
    stderr: 0.031503784745579376
    samples: 31
  theta_second_moment_run: 2.5306483773804826
  underflow_fraction:
    mean: 0.15455771507940586
    stderr: 0.004057791439299748
    samples: 31
mobilization:
  contacts:
    mean: 540.1290322580645
    stderr: 10.672038972206304
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.013191143648699898
    stderr: 0.000988436384991057
    samples: 31
  sliding_fraction:
    mean: 0.013191143648699898
    stderr: 0.000988436384991057
    samples: 31
  sticking_fraction:
    mean: 0.9868088563513
    stderr: 0.0009884363849910608
    samples: 31
physics:
  box: 9.41714 x 9.41714 x 9.41714 (Lees-Edwards offset 1.2418e-05)
  contact_stiffness: 740060.843850875
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 740061 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000111545 d_s"
  contact_time: 9.34266e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 153 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.90304e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.46"
rheology:
  N1:
    mean: -0.017257220424637686
    stderr: 0.6932967402855432
    samples: 151
  N2:
    mean: -11.618739950218961
    stderr: 1.077144769501602
    samples: 151
  eta_s:
    mean: 26.485172982370933
    stderr: 1.0669222158335365
    samples: 151
  eta_s_contact:
    mean: 21.90917595991885
    stderr: 1.0579416407824416
    samples: 151
  eta_s_kinetic:
    mean: 6.857619493642275e-05
    stderr: 8.14686701558481e-06
    samples: 151
  eta_s_lubrication:
    mean: 2.4259284462571364
    stderr: 0.04891760711137143
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.1500000000000032
    stderr: 1.922962686383564e-15
    samples: 151
  max_overlap:
    mean: 0.0008053398232349554
    stderr: 4.444786789638924e-05
    samples: 151
  mean_overlap:
    mean: 0.0001355762059417468
    stderr: 5.3181323024962855e-06
    samples: 151
  particle_pressure:
    mean: 25.535096854238343
    stderr: 1.358755751756497
    samples: 151
  shear_stress:
    mean: 26.485172982370933
    stderr: 1.0669222158335365
    samples: 151
  stress_contact:
    xx:
      mean: -28.954349982383263
      stderr: 1.614892320274889
      samples: 151
    xy:
      mean: 21.90917595991885
      stderr: 1.0579416407824416
      samples: 151
    xz:
      mean: 0.24216666710602172
      stderr: 0.43639026687772564
      samples: 151
    yy:
      mean: -29.63715775682497
      stderr: 1.5709533939502367
      samples: 151
    yz:
      mean: -0.19257808598309373
      stderr: 0.5321047170204207
      samples: 151
    zz:
      mean: -17.960259188943994
      stderr: 1.094452126347749
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.00031226177057772217
      stderr: 1.1606222571336982e-05
      samples: 151
    xy:
      mean: 6.857619493642275e-05
      stderr: 8.14686701558481e-06
      samples: 151
    xz:
      mean: 1.1949692908973837e-05
      stderr: 6.131550294295727e-06
      samples: 151
    yy:
      mean: -0.0002903852406502866
      stderr: 7.006284947658337e-06
      samples: 151
    yz:
      mean: -6.711725905114024e-06
      stderr: 4.654756693064609e-06
      samples: 151
    zz:
      mean: -0.00018724225112764232
      stderr: 9.460691749469213e-06
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.46485274044057606
      stderr: 0.08699685574421648
      samples: 151
    xy:
      mean: 2.4259284462571364
      stderr: 0.04891760711137143
      samples: 151
    xz:
      mean: -0.040920527126798556
      stderr: 0.04265805091271029
      samples: 151
    yy:
      mean: 0.2351903778958384
      stderr: 0.06928836850541269
      samples: 151
    yz:
      mean: 0.06357982532812662
      stderr: 0.0478932664807851
      samples: 151
    zz:
      mean: 0.17692861724432055
      stderr: 0.06753807340546703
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
      mean: 1.1500000000000032
      stderr: 1.922962686383564e-15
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
      mean: -29.419514984594414
      stderr: 1.6127228916291774
      samples: 151
    xy:
      mean: 26.485172982370933
      stderr: 1.0669222158335365
      samples: 151
    xz:
      mean: 0.20125808967213218
      stderr: 0.45065852789790806
      samples: 151
    yy:
      mean: -29.402257764169786
      stderr: 1.5833881182081246
      samples: 151
    yz:
      mean: -0.12900497238087213
      stderr: 0.5212815719992842
      samples: 151
    zz:
      mean: -17.783517813950816
      stderr: 1.115198921002315
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0010.h5
  particle_steps_per_second: 1685640.1275405278
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 889.681893245

