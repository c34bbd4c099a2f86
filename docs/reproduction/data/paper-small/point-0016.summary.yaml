coordination:
  Z:
    mean: 5.033009966777409
    stderr: 0.024889687867084266
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.44845052012418
    stderr: 0.025410961942216655
    samples: 301
  Z_s0_s0:
    mean: 2.820343844743385
    stderr: 0.02101614773311948
    samples: 301
  Z_s0_s1:
    mean: 1.6281066753807882
    stderr: 0.014016382378546776
    samples: 301
  Z_s1:
    mean: 6.629642485248181
    stderr: 0.029210813988546126
    samples: 301
  Z_s1_s0:
    mean: 4.4469182327564845
    stderr: 0.03828355186976206
    samples: 301
  Z_s1_s1:
    mean: 2.182724252491693
    stderr: 0.05492030848068315
    samples: 301
  Z_sliding:
    mean: 3.035122923588042
    stderr: 0.026214706660555975
    samples: 301
  Z_sticking:
    mean: 1.9978870431893674
    stderr: 0.04977596373306739
    samples: 301
  Z_within_gap_min:
    mean: 5.699667774086376
    stderr: 0.013671124245102655
    samples: 301
  Z_without_rattlers:
    mean: 2.968169565083778
    stderr: 0.3185889127049594
    samples: 301
  contacts:
    mean: 1258.252491694352
    stderr: 6.2224219667710665
    samples: 301
  rattler_fraction:
    mean: 0.5426312292358803
    stderr: 0.05013987411645804
    samples: 301
coordination_frictional:
  Z:
    mean: 5.033009966777409
    stderr: 0.024889687867084266
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.44845052012418
    stderr: 0.025410961942216655
    samples: 301
  Z_s0_s0:
    mean: 2.820343844743385
    stderr: 0.02101614773311948
    samples: 301
  Z_s0_s1:
    mean: 1.6281066753807882
    stderr: 0.014016382378546776
    samples: 301
  Z_s1:
    mean: 6.629642485248181
    stderr: 0.029210813988546126
    samples: 301
  Z_s1_s0:
    mean: 4.4469182327564845
    stderr: 0.03828355186976206
    samples: 301
  Z_s1_s1:
    mean: 2.182724252491693
    stderr: 0.05492030848068315
    samples: 301
  Z_sliding:
    mean: 3.035122923588042
    stderr: 0.026214706660555975
    samples: 301
  Z_sticking:
    mean: 1.9978870431893674
    stderr: 0.04977596373306739
    samples: 301
  Z_within_gap_min:
    mean: 5.699667774086376
    stderr: 0.013671124245102655
    samples: 301
  Z_without_rattlers:
    mean: 5.227275284667496
    stderr: 0.022120774437041937
    samples: 301
  contacts:
    mean: 1258.252491694352
    stderr: 6.2224219667710665
    samples: 301
  rattler_fraction:
    mean: 0.04420598006644521
    stderr: 0.0014658508628372752
    samples: 301
force_distribution:
  contacts:
    mean: 1258.5737704918033
    stderr: 6.100231072233348
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.5992393121456904
    stderr: 0.007988460422932987
    samples: 61
  fraction_sticking:
    mean: 0.4007606878543099
    stderr: 0.00798846042293299
    samples: 61
  mean_normal_force:
    mean: 49879.06845611818
    stderr: 8911.0410666615
    samples: 61
  mean_tangential_force:
    mean: 3812.6835075337685
    stderr: 677.1855304596257
    samples: 61
  outside_fraction:
    mean: 0.000374555277740902
    stderr: 9.465619517439315e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003345984370328455
    stderr: 0.00011403346321570513
    samples: 61
  theta_second_moment:
    mean: 1.7096128067647374
    stderr: 0.007862482021728111
    samples: 61
  theta_second_moment_run: 4.897991084193103
  underflow_fraction:
    mean: 0.00010654920956465014
    stderr: 3.9042452927089825e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1258.5737704918033
    stderr: 6.100231072233348
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.5992393121456904
    stderr: 0.007988460422932987
    samples: 61
  fraction_sticking:
    mean: 0.4007606878543099
    stderr: 0.00798846042293299
    samples: 61
  mean_normal_force:
    mean: 49878.82099458489
    stderr: 8910.94641873063
    samples: 61
  mean_tangential_force:
    mean: 3812.6835075337685
    stderr: 677.1855304596257
    samples: 61
  outside_fraction:
    mean: 0.00026800606817625175
    stderr: 8.270259169672232e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003345984370328455
    stderr: 0.00011403346321570513
    samples: 61
  theta_second_moment:
    mean: 1.7096049355589698
    stderr: 0.007860871941205456
    samples: 61
  theta_second_moment_run: 4.897957588348581
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1424.688524590164
    stderr: 3.215124778439945
    samples: 61
  fraction_frictionless:
    mean: 0.11682521928373393
    stderr: 0.002942423940555733
    samples: 61
  fraction_sliding:
    mean: 0.5282315471279304
    stderr: 0.005597999014656722
    samples: 61
  fraction_sticking:
    mean: 0.3549432335883357
    stderr: 0.008018178716638536
    samples: 61
  mean_normal_force:
    mean: 45135.55335173918
    stderr: 8227.300953073896
    samples: 61
  mean_tangential_force:
    mean: 3449.785308519099
    stderr: 625.4187988377608
    samples: 61
  outside_fraction:
    mean: 0.07158830562784593
    stderr: 0.002044844465024732
    samples: 61
  tangential_outside_fraction:
    mean: 0.0009475494308793291
    stderr: 0.00014994740172875643
    samples: 61
  theta_second_moment:
    mean: 1.938236278335538
    stderr: 0.01322478230898395
    samples: 61
  theta_second_moment_run: 5.544475840744123
  underflow_fraction:
    mean: 0.07065155465315308
    stderr: 0.00196733935774404
    samples: 61
mobilization:
  contacts:
    mean: 1258.5737704918033
    stderr: 6.100231072233348
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.5992393121456904
    stderr: 0.007988460422932987
    samples: 61
  sliding_fraction:
    mean: 0.5992393121456904
    stderr: 0.007988460422932987
    samples: 61
  sticking_fraction:
    mean: 0.4007606878543099
    stderr: 0.00798846042293299
    samples: 61
physics:
  box: 8.52526 x 8.52526 x 8.52526 (Lees-Edwards offset 3.26456e-08)
  contact_stiffness: 3.0e+08
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3e+08 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 4.99783e-05 d_s (0.499783 x the target, k_n at its bound: widen forces.contact.auto_stiffness.smallest/largest)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 848 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.70801e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.62"
rheology:
  N1:
    mean: 540.8955667616395
    stderr: 510.42138758784466
    samples: 301
  N2:
    mean: -2499.6850458422896
    stderr: 410.16102773691847
    samples: 301
  eta_s:
    mean: 10440.724632298086
    stderr: 1266.8046630629804
    samples: 301
  eta_s_contact:
    mean: 10429.971797512717
    stderr: 1266.8140796608573
    samples: 301
  eta_s_kinetic:
    mean: -0.0037136097871860807
    stderr: 0.0003592691487717778
    samples: 301
  eta_s_lubrication:
    mean: 8.206548395158572
    stderr: 0.15852802056842732
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5500000000000076
    stderr: 4.6151104473205536e-15
    samples: 301
  max_overlap:
    mean: 0.0008175199113863123
    stderr: 9.998013939118611e-05
    samples: 301
  mean_overlap:
    mean: 0.00014726131765436571
    stderr: 1.7632962602313296e-05
    samples: 301
  particle_pressure:
    mean: 35999.83951171059
    stderr: 4415.470814102658
    samples: 301
  shear_stress:
    mean: 10440.724632298086
    stderr: 1266.8046630629804
    samples: 301
  stress_contact:
    xx:
      mean: -36471.5869577115
      stderr: 4484.633776677493
      samples: 301
    xy:
      mean: 10429.971797512717
      stderr: 1266.8140796608573
      samples: 301
    xz:
      mean: -124.71992163725258
      stderr: 176.2216069323817
      samples: 301
    yy:
      mean: -37013.33649504653
      stderr: 4543.551286369147
      samples: 301
    yz:
      mean: 574.3612409156674
      stderr: 519.4525854652567
      samples: 301
    zz:
      mean: -34513.951037934625
      stderr: 4227.133079880808
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.04239214327099318
      stderr: 0.0015410457343912217
      samples: 301
    xy:
      mean: -0.0037136097871860807
      stderr: 0.0003592691487717778
      samples: 301
    xz:
      mean: 0.0004614492508155958
      stderr: 0.00029747155312052426
      samples: 301
    yy:
      mean: -0.039472133830778335
      stderr: 0.0016433592085323481
      samples: 301
    yz:
      mean: 0.00018932563015496617
      stderr: 0.00030270266201870284
      samples: 301
    zz:
      mean: -0.03677085671408763
      stderr: 0.001563790282437661
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.8414659621350473
      stderr: 0.2379896685565928
      samples: 301
    xy:
      mean: 8.206548395158572
      stderr: 0.15852802056842732
      samples: 301
    xz:
      mean: -0.07128975968764299
      stderr: 0.12325081281475074
      samples: 301
    yy:
      mean: 0.009584601807795969
      stderr: 0.25135701570653424
      samples: 301
    yz:
      mean: -0.03217026813563177
      stderr: 0.1245957508873397
      samples: 301
    zz:
      mean: 0.3064720550776951
      stderr: 0.2179965126503249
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
      mean: 1.5500000000000076
      stderr: 4.6151104473205536e-15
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
      mean: -36472.47081581687
      stderr: 4484.6685923080195
      samples: 301
    xy:
      mean: 10440.724632298086
      stderr: 1266.8046630629804
      samples: 301
    xz:
      mean: -124.79074994768975
      stderr: 176.23158356555362
      samples: 301
    yy:
      mean: -37013.36638257858
      stderr: 4543.575151100998
      samples: 301
    yz:
      mean: 574.3292599731622
      stderr: 519.4375566947929
      samples: 301
    zz:
      mean: -34513.68133673626
      stderr: 4227.161242445654
      samples: 301
run:
  dt: 1.8561093322772359e-06
  events: 301
  final_strain: 7.000000003861559
  output: results/point-0016.h5
  particle_steps_per_second: 1477673.7964675662
  particles: 500
  seed: 1
  status: complete
  steps: 3593978
  wall_seconds: 1216.093162304

