coordination:
  Z:
    mean: 3.0317475083056467
    stderr: 0.017892293872113146
    samples: 301
  Z_frictionless:
    mean: 0.01254485049833888
    stderr: 0.0004587645814701617
    samples: 301
  Z_s0:
    mean: 2.6221247934934553
    stderr: 0.019086338109666288
    samples: 301
  Z_s0_s0:
    mean: 1.6384546956411232
    stderr: 0.016219252528331632
    samples: 301
  Z_s0_s1:
    mean: 0.9836700978523321
    stderr: 0.014996862569550858
    samples: 301
  Z_s1:
    mean: 4.150567759210591
    stderr: 0.022418617508963526
    samples: 301
  Z_s1_s0:
    mean: 2.686740715029502
    stderr: 0.040961579854146654
    samples: 301
  Z_s1_s1:
    mean: 1.4638270441810877
    stderr: 0.015740512969226895
    samples: 301
  Z_sliding:
    mean: 1.033262458471761
    stderr: 0.009637735887782765
    samples: 301
  Z_sticking:
    mean: 1.9859401993355486
    stderr: 0.01961152556265688
    samples: 301
  Z_within_gap_min:
    mean: 3.9124518272425233
    stderr: 0.014438200393418175
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 757.936877076412
    stderr: 4.473073468028281
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.0317475083056467
    stderr: 0.017892293872113146
    samples: 301
  Z_frictionless:
    mean: 0.01254485049833888
    stderr: 0.0004587645814701617
    samples: 301
  Z_s0:
    mean: 2.6221247934934553
    stderr: 0.019086338109666288
    samples: 301
  Z_s0_s0:
    mean: 1.6384546956411232
    stderr: 0.016219252528331632
    samples: 301
  Z_s0_s1:
    mean: 0.9836700978523321
    stderr: 0.014996862569550858
    samples: 301
  Z_s1:
    mean: 4.150567759210591
    stderr: 0.022418617508963526
    samples: 301
  Z_s1_s0:
    mean: 2.686740715029502
    stderr: 0.040961579854146654
    samples: 301
  Z_s1_s1:
    mean: 1.4638270441810877
    stderr: 0.015740512969226895
    samples: 301
  Z_sliding:
    mean: 1.033262458471761
    stderr: 0.009637735887782765
    samples: 301
  Z_sticking:
    mean: 1.9859401993355486
    stderr: 0.01961152556265688
    samples: 301
  Z_within_gap_min:
    mean: 3.9124518272425233
    stderr: 0.014438200393418175
    samples: 301
  Z_without_rattlers:
    mean: 3.4948800996982
    stderr: 0.013350256206702295
    samples: 301
  contacts:
    mean: 757.936877076412
    stderr: 4.473073468028281
    samples: 301
  rattler_fraction:
    mean: 0.19
    stderr: 0.0037150055639082503
    samples: 301
force_distribution:
  contacts:
    mean: 757.9016393442623
    stderr: 4.330097003388401
    samples: 61
  fraction_frictionless:
    mean: 0.0038271746101626865
    stderr: 0.00029320773326184894
    samples: 61
  fraction_sliding:
    mean: 0.34234197848348713
    stderr: 0.00361609608947251
    samples: 61
  fraction_sticking:
    mean: 0.6538308469063498
    stderr: 0.0036756139875720245
    samples: 61
  mean_normal_force:
    mean: 357.83745956579605
    stderr: 14.165036873541037
    samples: 61
  mean_tangential_force:
    mean: 100.37392028065932
    stderr: 3.7959675317188726
    samples: 61
  outside_fraction:
    mean: 0.0021511513442538247
    stderr: 0.00034196253507881303
    samples: 61
  tangential_outside_fraction:
    mean: 0.001244799222024923
    stderr: 0.0002478736803323644
    samples: 61
  theta_second_moment:
    mean: 1.88928539839322
    stderr: 0.014476642453682848
    samples: 61
  theta_second_moment_run: 2.005571240295285
  underflow_fraction:
    mean: 0.000664963189322496
    stderr: 0.0001208779229097964
    samples: 61
force_distribution_contact:
  contacts:
    mean: 757.9016393442623
    stderr: 4.330097003388401
    samples: 61
  fraction_frictionless:
    mean: 0.0038271746101626865
    stderr: 0.00029320773326184894
    samples: 61
  fraction_sliding:
    mean: 0.34234197848348713
    stderr: 0.00361609608947251
    samples: 61
  fraction_sticking:
    mean: 0.6538308469063498
    stderr: 0.0036756139875720245
    samples: 61
  mean_normal_force:
    mean: 357.7588217699941
    stderr: 14.153341244701503
    samples: 61
  mean_tangential_force:
    mean: 100.37392028065932
    stderr: 3.7959675317188726
    samples: 61
  outside_fraction:
    mean: 0.0014861881549313284
    stderr: 0.0003162124913918419
    samples: 61
  tangential_outside_fraction:
    mean: 0.001244799222024923
    stderr: 0.0002478736803323644
    samples: 61
  theta_second_moment:
    mean: 1.8892110858901046
    stderr: 0.014486456940090561
    samples: 61
  theta_second_moment_run: 2.0054546462027782
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 978.2950819672132
    stderr: 4.6475719720421536
    samples: 61
  fraction_frictionless:
    mean: 0.2283411727116556
    stderr: 0.002976927693609558
    samples: 61
  fraction_sliding:
    mean: 0.2650199524388111
    stderr: 0.0023684195059161706
    samples: 61
  fraction_sticking:
    mean: 0.5066388748495331
    stderr: 0.00418336179065276
    samples: 61
  mean_normal_force:
    mean: 278.0869900794117
    stderr: 11.773074280789952
    samples: 61
  mean_tangential_force:
    mean: 78.0394480623892
    stderr: 3.168425116498805
    samples: 61
  outside_fraction:
    mean: 0.1462547689611596
    stderr: 0.0026052586460681097
    samples: 61
  tangential_outside_fraction:
    mean: 0.004583364105488124
    stderr: 0.000402635957334744
    samples: 61
  theta_second_moment:
    mean: 2.454136591415303
    stderr: 0.023823311508977315
    samples: 61
  theta_second_moment_run: 2.599093465086426
  underflow_fraction:
    mean: 0.14087026256172808
    stderr: 0.0025221294820051937
    samples: 61
mobilization:
  contacts:
    mean: 757.9016393442623
    stderr: 4.330097003388401
    samples: 61
  frictional_fraction:
    mean: 0.9961728253898373
    stderr: 0.0002932077332618484
    samples: 61
  mobilized_fraction:
    mean: 0.34234197848348713
    stderr: 0.00361609608947251
    samples: 61
  sliding_fraction:
    mean: 0.34234197848348713
    stderr: 0.00361609608947251
    samples: 61
  sticking_fraction:
    mean: 0.6538308469063498
    stderr: 0.0036756139875720245
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 4.43415e-05)
  contact_stiffness: 3395992.2354958355
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.39599e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000108199 d_s"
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
    mean: -4.744887153010183
    stderr: 6.219598397102988
    samples: 301
  N2:
    mean: -39.359016961127
    stderr: 3.18406792439026
    samples: 301
  eta_s:
    mean: 97.81674742219415
    stderr: 3.866619448029579
    samples: 301
  eta_s_contact:
    mean: 90.84469342941209
    stderr: 3.861293904122111
    samples: 301
  eta_s_kinetic:
    mean: 0.0003745971982554081
    stderr: 9.65066741053234e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.621679395583745
    stderr: 0.046163224987387834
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
    mean: 0.0006443128908887692
    stderr: 2.6384932356383813e-05
    samples: 301
  mean_overlap:
    mean: 0.00010563512952057339
    stderr: 4.456623011664434e-06
    samples: 301
  particle_pressure:
    mean: 150.26209785740542
    stderr: 7.016001872266544
    samples: 301
  shear_stress:
    mean: 97.81674742219415
    stderr: 3.866619448029579
    samples: 301
  stress_contact:
    xx:
      mean: -165.94151486041946
      stderr: 8.200421946877501
      samples: 301
    xy:
      mean: 90.84469342941209
      stderr: 3.861293904122111
      samples: 301
    xz:
      mean: -0.46999194107745096
      stderr: 2.557996829013561
      samples: 301
    yy:
      mean: -162.07999173855518
      stderr: 7.588331133066577
      samples: 301
    yz:
      mean: -0.059190154941668495
      stderr: 1.6573655565663594
      samples: 301
    zz:
      mean: -122.79480597708977
      stderr: 5.994713843120485
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.008913607550556896
      stderr: 0.000355064553139634
      samples: 301
    xy:
      mean: 0.0003745971982554081
      stderr: 9.65066741053234e-05
      samples: 301
    xz:
      mean: -0.00012118834309747703
      stderr: 0.00010408694079039339
      samples: 301
    yy:
      mean: -0.008570435105525407
      stderr: 0.00023571483383848577
      samples: 301
    yz:
      mean: -0.00010745363331063858
      stderr: 0.00010809287302959655
      samples: 301
    zz:
      mean: -0.006525212569560366
      stderr: 0.000246990459667813
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5945998118176594
      stderr: 0.0751058091694529
      samples: 301
    xy:
      mean: 4.621679395583745
      stderr: 0.046163224987387834
      samples: 301
    xz:
      mean: -0.009756454019011408
      stderr: 0.04003885581489552
      samples: 301
    yy:
      mean: 0.28842104688301007
      stderr: 0.07375521274969321
      samples: 301
    yz:
      mean: -0.002818766449303544
      stderr: 0.04640591126225141
      samples: 301
    zz:
      mean: 0.36020702400872623
      stderr: 0.07003365755770707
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
      mean: -166.54502827978783
      stderr: 8.238550001900299
      samples: 301
    xy:
      mean: 97.81674742219415
      stderr: 3.866619448029579
      samples: 301
    xz:
      mean: -0.4798695834395581
      stderr: 2.584706551734285
      samples: 301
    yy:
      mean: -161.8001411267776
      stderr: 7.5997360851964455
      samples: 301
    yz:
      mean: -0.06211637502428189
      stderr: 1.6672600171833571
      samples: 301
    zz:
      mean: -122.44112416565059
      stderr: 5.999946741056059
      samples: 301
run:
  dt: 1.7445396211080634e-05
  events: 301
  final_strain: 7.000004967109987
  output: results/point-0051.h5
  particle_steps_per_second: 1212945.6006194605
  particles: 500
  seed: 1
  status: complete
  steps: 394326
  wall_seconds: 162.548922144

