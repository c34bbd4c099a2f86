coordination:
  Z:
    mean: 4.321129568106312
    stderr: 0.04381016004230228
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.797378501534048
    stderr: 0.03110360067643589
    samples: 301
  Z_s0_s0:
    mean: 2.397781529691556
    stderr: 0.025721997712690705
    samples: 301
  Z_s0_s1:
    mean: 1.3995969718424934
    stderr: 0.007619518040780697
    samples: 301
  Z_s1:
    mean: 5.751673526057417
    stderr: 0.07519831231523934
    samples: 301
  Z_s1_s0:
    mean: 3.82277978876382
    stderr: 0.02081151942481875
    samples: 301
  Z_s1_s1:
    mean: 1.9288937372935986
    stderr: 0.053060944356765206
    samples: 301
  Z_sliding:
    mean: 3.382205980066447
    stderr: 0.011330630018633506
    samples: 301
  Z_sticking:
    mean: 0.9389235880398676
    stderr: 0.03690348044799789
    samples: 301
  Z_within_gap_min:
    mean: 5.158990033222589
    stderr: 0.02964516654086348
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 1080.282392026578
    stderr: 10.952540010575518
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 4.321129568106312
    stderr: 0.04381016004230228
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.797378501534048
    stderr: 0.03110360067643589
    samples: 301
  Z_s0_s0:
    mean: 2.397781529691556
    stderr: 0.025721997712690705
    samples: 301
  Z_s0_s1:
    mean: 1.3995969718424934
    stderr: 0.007619518040780697
    samples: 301
  Z_s1:
    mean: 5.751673526057417
    stderr: 0.07519831231523934
    samples: 301
  Z_s1_s0:
    mean: 3.82277978876382
    stderr: 0.02081151942481875
    samples: 301
  Z_s1_s1:
    mean: 1.9288937372935986
    stderr: 0.053060944356765206
    samples: 301
  Z_sliding:
    mean: 3.382205980066447
    stderr: 0.011330630018633506
    samples: 301
  Z_sticking:
    mean: 0.9389235880398676
    stderr: 0.03690348044799789
    samples: 301
  Z_within_gap_min:
    mean: 5.158990033222589
    stderr: 0.02964516654086348
    samples: 301
  Z_without_rattlers:
    mean: 4.570817540232391
    stderr: 0.02430108994587746
    samples: 301
  contacts:
    mean: 1080.282392026578
    stderr: 10.952540010575518
    samples: 301
  rattler_fraction:
    mean: 0.07191362126245844
    stderr: 0.00316711474356082
    samples: 301
force_distribution:
  contacts:
    mean: 1082.4754098360656
    stderr: 10.230472990243742
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.7828869461621697
    stderr: 0.004324291067825453
    samples: 61
  fraction_sticking:
    mean: 0.2171130538378303
    stderr: 0.004324291067825453
    samples: 61
  mean_normal_force:
    mean: 681.0482973227473
    stderr: 58.74603536667671
    samples: 61
  mean_tangential_force:
    mean: 58.71827792678113
    stderr: 4.9158453466022305
    samples: 61
  outside_fraction:
    mean: 0.0015279720828937022
    stderr: 0.00019451475230990167
    samples: 61
  tangential_outside_fraction:
    mean: 0.0008282523843814388
    stderr: 0.00016868258234617353
    samples: 61
  theta_second_moment:
    mean: 1.7875577776211786
    stderr: 0.011249447023056731
    samples: 61
  theta_second_moment_run: 1.9932719013563542
  underflow_fraction:
    mean: 0.00048368505364252074
    stderr: 7.99295731486528e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1082.4754098360656
    stderr: 10.230472990243742
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.7828869461621697
    stderr: 0.004324291067825453
    samples: 61
  fraction_sticking:
    mean: 0.2171130538378303
    stderr: 0.004324291067825453
    samples: 61
  mean_normal_force:
    mean: 681.045037502787
    stderr: 58.807658164098115
    samples: 61
  mean_tangential_force:
    mean: 58.71827792678113
    stderr: 4.9158453466022305
    samples: 61
  outside_fraction:
    mean: 0.0010597088943715492
    stderr: 0.00018278627653849517
    samples: 61
  tangential_outside_fraction:
    mean: 0.0008282523843814388
    stderr: 0.00016868258234617353
    samples: 61
  theta_second_moment:
    mean: 1.7875226678043654
    stderr: 0.011236175122220674
    samples: 61
  theta_second_moment_run: 1.9933936752319752
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1292.0655737704917
    stderr: 6.9957707668557925
    samples: 61
  fraction_frictionless:
    mean: 0.1624309726063852
    stderr: 0.002705611376472622
    samples: 61
  fraction_sliding:
    mean: 0.6553495010139019
    stderr: 0.002426955033265067
    samples: 61
  fraction_sticking:
    mean: 0.18221952637971303
    stderr: 0.004050147379688422
    samples: 61
  mean_normal_force:
    mean: 573.8253134523454
    stderr: 52.04362947730696
    samples: 61
  mean_tangential_force:
    mean: 49.45724494358314
    stderr: 4.368511427601221
    samples: 61
  outside_fraction:
    mean: 0.10667191060414966
    stderr: 0.0023945352965900036
    samples: 61
  tangential_outside_fraction:
    mean: 0.0024396357310099556
    stderr: 0.00025199586089339447
    samples: 61
  theta_second_moment:
    mean: 2.14130622871636
    stderr: 0.017652928200634195
    samples: 61
  theta_second_moment_run: 2.3821832871459554
  underflow_fraction:
    mean: 0.10359375352297996
    stderr: 0.0021954382843425544
    samples: 61
mobilization:
  contacts:
    mean: 1082.4754098360656
    stderr: 10.230472990243742
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.7828869461621697
    stderr: 0.004324291067825453
    samples: 61
  sliding_fraction:
    mean: 0.7828869461621697
    stderr: 0.004324291067825453
    samples: 61
  sticking_fraction:
    mean: 0.2171130538378303
    stderr: 0.004324291067825453
    samples: 61
physics:
  box: 8.61895 x 8.61895 x 8.61895 (Lees-Edwards offset 2.59829e-05)
  contact_stiffness: 5281927.606053487
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 5.28193e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 9.20374e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 422 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.63517e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.6"
rheology:
  N1:
    mean: -8.693148149693458
    stderr: 9.443733370671719
    samples: 301
  N2:
    mean: -44.20964863101929
    stderr: 9.55394444687483
    samples: 301
  eta_s:
    mean: 190.65104844343367
    stderr: 11.27256134348073
    samples: 301
  eta_s_contact:
    mean: 180.631484359748
    stderr: 11.286272048486653
    samples: 301
  eta_s_kinetic:
    mean: 9.61840987130941e-05
    stderr: 0.00010951538421604179
    samples: 301
  eta_s_lubrication:
    mean: 7.519467899586953
    stderr: 0.07389356469863238
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4999999999999998
    stderr: 1.2819751242557092e-16
    samples: 301
  max_overlap:
    mean: 0.0007516330430368877
    stderr: 3.52516695934657e-05
    samples: 301
  mean_overlap:
    mean: 0.0001263813856135805
    stderr: 1.0789753199128296e-05
    samples: 301
  particle_pressure:
    mean: 442.991343222658
    stderr: 41.59536321728988
    samples: 301
  shear_stress:
    mean: 190.65104844343367
    stderr: 11.27256134348073
    samples: 301
  stress_contact:
    xx:
      mean: -462.6544054774899
      stderr: 46.31458565024533
      samples: 301
    xy:
      mean: 180.631484359748
      stderr: 11.286272048486653
      samples: 301
    xz:
      mean: 0.8765554201913017
      stderr: 2.530586006624455
      samples: 301
    yy:
      mean: -455.1066804515306
      stderr: 38.90230020053939
      samples: 301
    yz:
      mean: 2.4863431179985604
      stderr: 2.3162591446915415
      samples: 301
    zz:
      mean: -411.0343054622113
      stderr: 31.993494644582785
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.013882626719867014
      stderr: 0.0004485321949840915
      samples: 301
    xy:
      mean: 9.61840987130941e-05
      stderr: 0.00010951538421604179
      samples: 301
    xz:
      mean: 0.0003884665159376315
      stderr: 0.00014739837478931883
      samples: 301
    yy:
      mean: -0.013346777930391669
      stderr: 0.000583339885643713
      samples: 301
    yz:
      mean: -9.6636805203266e-05
      stderr: 0.00011000069591619962
      samples: 301
    zz:
      mean: -0.010927784978853907
      stderr: 0.00043286102095007077
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.8550367619169433
      stderr: 0.11403425185945379
      samples: 301
    xy:
      mean: 7.519467899586953
      stderr: 0.07389356469863238
      samples: 301
    xz:
      mean: 0.005535517071852025
      stderr: 0.06541829979207948
      samples: 301
    yy:
      mean: 0.28985051302760945
      stderr: 0.10605880720561506
      samples: 301
    yz:
      mean: -0.006774710991630854
      stderr: 0.06996776890549396
      samples: 301
    zz:
      mean: 0.42470516177581746
      stderr: 0.11445484418732306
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
      mean: 1.4999999999999998
      stderr: 1.2819751242557092e-16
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
      mean: -463.523324866127
      stderr: 46.31751870192869
      samples: 301
    xy:
      mean: 190.65104844343367
      stderr: 11.27256134348073
      samples: 301
    xz:
      mean: 0.882479403779092
      stderr: 2.5275378059804243
      samples: 301
    yy:
      mean: -454.8301767164337
      stderr: 38.93212508515061
      samples: 301
    yz:
      mean: 2.4794717702017284
      stderr: 2.346224774308985
      samples: 301
    zz:
      mean: -410.6205280854143
      stderr: 32.00006031404261
      samples: 301
run:
  dt: 1.3988397324068299e-05
  events: 301
  final_strain: 7.00000301462764
  output: results/point-0013.h5
  particle_steps_per_second: 1557498.0123467832
  particles: 500
  seed: 1
  status: complete
  steps: 496312
  wall_seconds: 159.329898358

