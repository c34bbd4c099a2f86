coordination:
  Z:
    mean: 3.1498013245033127
    stderr: 0.036324842672614086
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.7333260956103227
    stderr: 0.03659691238697907
    samples: 151
  Z_s0_s0:
    mean: 1.7050627872471318
    stderr: 0.024783872564177037
    samples: 151
  Z_s0_s1:
    mean: 1.0282633083631885
    stderr: 0.016153359351654205
    samples: 151
  Z_s1:
    mean: 4.287338143718491
    stderr: 0.03644838341248792
    samples: 151
  Z_s1_s0:
    mean: 2.8085400810516945
    stderr: 0.04412036957242866
    samples: 151
  Z_s1_s1:
    mean: 1.4787980626667983
    stderr: 0.021094991062864877
    samples: 151
  Z_sliding:
    mean: 0.0252450331125828
    stderr: 0.0007537963894059405
    samples: 151
  Z_sticking:
    mean: 3.124556291390729
    stderr: 0.03651241374796651
    samples: 151
  Z_within_gap_min:
    mean: 3.902569536423839
    stderr: 0.025343309322523763
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 787.4503311258278
    stderr: 9.081210668153567
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.1498013245033127
    stderr: 0.036324842672614086
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.7333260956103227
    stderr: 0.03659691238697907
    samples: 151
  Z_s0_s0:
    mean: 1.7050627872471318
    stderr: 0.024783872564177037
    samples: 151
  Z_s0_s1:
    mean: 1.0282633083631885
    stderr: 0.016153359351654205
    samples: 151
  Z_s1:
    mean: 4.287338143718491
    stderr: 0.03644838341248792
    samples: 151
  Z_s1_s0:
    mean: 2.8085400810516945
    stderr: 0.04412036957242866
    samples: 151
  Z_s1_s1:
    mean: 1.4787980626667983
    stderr: 0.021094991062864877
    samples: 151
  Z_sliding:
    mean: 0.0252450331125828
    stderr: 0.0007537963894059405
    samples: 151
  Z_sticking:
    mean: 3.124556291390729
    stderr: 0.03651241374796651
    samples: 151
  Z_within_gap_min:
    mean: 3.902569536423839
    stderr: 0.025343309322523763
    samples: 151
  Z_without_rattlers:
    mean: 3.6053660454766887
    stderr: 0.026771252668952816
    samples: 151
  contacts:
    mean: 787.4503311258278
    stderr: 9.081210668153567
    samples: 151
  rattler_fraction:
    mean: 0.15753642384105956
    stderr: 0.0026468139299040496
    samples: 151
force_distribution:
  contacts:
    mean: 786.9677419354839
    stderr: 5.561481173283862
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.008316008056912608
    stderr: 0.0005633298792784135
    samples: 31
  fraction_sticking:
    mean: 0.9916839919430873
    stderr: 0.0005633298792784106
    samples: 31
  mean_normal_force:
    mean: 3032.3034002520567
    stderr: 458.4940323602374
    samples: 31
  mean_tangential_force:
    mean: 1190.78896197813
    stderr: 178.95856938997625
    samples: 31
  outside_fraction:
    mean: 0.0015172232708008276
    stderr: 0.0004172540151664137
    samples: 31
  tangential_outside_fraction:
    mean: 0.00048254444804099575
    stderr: 0.00015902404904782186
    samples: 31
  theta_second_moment:
    mean: 1.7741046647383143
    stderr: 0.015417376891074945
    samples: 31
  theta_second_moment_run: 2.9658927532043444
  underflow_fraction:
    mean: 0.0007857517699518916
    stderr: 0.00018622316901316748
    samples: 31
force_distribution_contact:
  contacts:
    mean: 786.9677419354839
    stderr: 5.561481173283862
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.008316008056912608
    stderr: 0.0005633298792784135
    samples: 31
  fraction_sticking:
    mean: 0.9916839919430873
    stderr: 0.0005633298792784106
    samples: 31
  mean_normal_force:
    mean: 3031.5658412486264
    stderr: 458.4177221461133
    samples: 31
  mean_tangential_force:
    mean: 1190.78896197813
    stderr: 178.95856938997625
    samples: 31
  outside_fraction:
    mean: 0.0007314715008489361
    stderr: 0.0003512979930779863
    samples: 31
  tangential_outside_fraction:
    mean: 0.00048254444804099575
    stderr: 0.00015902404904782186
    samples: 31
  theta_second_moment:
    mean: 1.7742068702990585
    stderr: 0.015467231934844224
    samples: 31
  theta_second_moment_run: 2.965864947927978
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 974.483870967742
    stderr: 4.115857083613181
    samples: 31
  fraction_frictionless:
    mean: 0.19265826071394546
    stderr: 0.00382072238450918
    samples: 31
  fraction_sliding:
    mean: 0.0066895750305869025
    stderr: 0.00044038477629061246
    samples: 31
  fraction_sticking:
    mean: 0.8006521642554677
    stderr: 0.003980819979218085
    samples: 31
  mean_normal_force:
    mean: 2483.0574740138627
    stderr: 391.42490500049746
    samples: 31
  mean_tangential_force:
    mean: 974.8828639990112
    stderr: 152.6936136711837
    samples: 31
  outside_fraction:
    mean: 0.11016918648348878
    stderr: 0.0036337339499635025
    samples: 31
  tangential_outside_fraction:
    mean: 0.002215788842125193
    stderr: 0.0005366647066773605
    samples: 31
  theta_second_moment:
    mean: 2.2004282962644046
    stderr: 0.023592924686221706
    samples: 31
  theta_second_moment_run: 3.673669317940388
  underflow_fraction:
    mean: 0.1071153294167333
    stderr: 0.0029540116274188797
    samples: 31
mobilization:
  contacts:
    mean: 786.9677419354839
    stderr: 5.561481173283862
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.008316008056912608
    stderr: 0.0005633298792784135
    samples: 31
  sliding_fraction:
    mean: 0.008316008056912608
    stderr: 0.0005633298792784135
    samples: 31
  sticking_fraction:
    mean: 0.9916839919430873
    stderr: 0.0005633298792784106
    samples: 31
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 1.1772e-05)
  contact_stiffness: 26437129.126072414
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.64371e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.51596e-05 d_s"
  contact_time: 1.56314e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 372 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.64998e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.54"
rheology:
  N1:
    mean: -5.844833941276578
    stderr: 24.15994593249351
    samples: 151
  N2:
    mean: -251.05450535308907
    stderr: 62.91582146693249
    samples: 151
  eta_s:
    mean: 648.5168799841182
    stderr: 66.5941417708454
    samples: 151
  eta_s_contact:
    mean: 642.0398365276525
    stderr: 66.58551344467536
    samples: 151
  eta_s_kinetic:
    mean: -0.00037874998964474924
    stderr: 6.160024993931208e-05
    samples: 151
  eta_s_lubrication:
    mean: 4.127422206455291
    stderr: 0.1460423256801273
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.3499999999999963
    stderr: 1.922962686383564e-15
    samples: 151
  max_overlap:
    mean: 0.0006565942179479529
    stderr: 7.230396461820639e-05
    samples: 151
  mean_overlap:
    mean: 0.00011683293351577844
    stderr: 1.2157841556287033e-05
    samples: 151
  particle_pressure:
    mean: 1356.4496792386628
    stderr: 150.66228745199274
    samples: 151
  shear_stress:
    mean: 648.5168799841182
    stderr: 66.5941417708454
    samples: 151
  stress_contact:
    xx:
      mean: -1443.3973578834605
      stderr: 164.35250149145105
      samples: 151
    xy:
      mean: 642.0398365276525
      stderr: 66.58551344467536
      samples: 151
    xz:
      mean: -5.617701151789484
      stderr: 10.2149412177737
      samples: 151
    yy:
      mean: -1438.283461328494
      stderr: 161.04331974722055
      samples: 151
    yz:
      mean: 12.528063065080437
      stderr: 18.17149083500683
      samples: 151
    zz:
      mean: -1186.8526579314546
      stderr: 127.50513303421482
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.002633558941148004
      stderr: 0.00019278709064360504
      samples: 151
    xy:
      mean: -0.00037874998964474924
      stderr: 6.160024993931208e-05
      samples: 151
    xz:
      mean: -9.794180249652384e-06
      stderr: 2.8638522629251812e-05
      samples: 151
    yy:
      mean: -0.002518085328512552
      stderr: 0.00030949736726564037
      samples: 151
    yz:
      mean: 4.6587507937058265e-06
      stderr: 3.697838679616637e-05
      samples: 151
    zz:
      mean: -0.002311945017992703
      stderr: 0.00017489946313867247
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.6310788748088545
      stderr: 0.25528800817461766
      samples: 151
    xy:
      mean: 4.127422206455291
      stderr: 0.1460423256801273
      samples: 151
    xz:
      mean: 0.005857072286497009
      stderr: 0.1395772171120002
      samples: 151
    yy:
      mean: 0.09974303788858986
      stderr: 0.2286925753930061
      samples: 151
    yz:
      mean: -0.0978207966418757
      stderr: 0.154880684231832
      samples: 151
    zz:
      mean: -0.27676114637237464
      stderr: 0.27433190223936094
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
      mean: 1.3499999999999963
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
      mean: -1444.0310703172106
      stderr: 164.37213387428332
      samples: 151
    xy:
      mean: 648.5168799841182
      stderr: 66.5941417708454
      samples: 151
    xz:
      mean: -5.611853873683237
      stderr: 10.233064266611752
      samples: 151
    yy:
      mean: -1438.1862363759346
      stderr: 161.1979929610927
      samples: 151
    yz:
      mean: 12.430246927189353
      stderr: 18.045215780724515
      samples: 151
    zz:
      mean: -1187.1317310228449
      stderr: 127.67988703649222
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0001.h5
  particle_steps_per_second: 2152450.3821762833
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 696.733133743

