coordination:
  Z:
    mean: 2.7384318936877086
    stderr: 0.036513093086605664
    samples: 301
  Z_frictionless:
    mean: 0.431641196013289
    stderr: 0.022230155786057436
    samples: 301
  Z_s0:
    mean: 2.37458925621335
    stderr: 0.022600056237777784
    samples: 301
  Z_s0_s0:
    mean: 1.4965415827024666
    stderr: 0.036057186053060304
    samples: 301
  Z_s0_s1:
    mean: 0.8780476735108829
    stderr: 0.01225542166050588
    samples: 301
  Z_s1:
    mean: 3.7322110378340865
    stderr: 0.04759180953795936
    samples: 301
  Z_s1_s0:
    mean: 2.3982496157088296
    stderr: 0.03347376363988919
    samples: 301
  Z_s1_s1:
    mean: 1.3339614221252538
    stderr: 0.026986558475116527
    samples: 301
  Z_sliding:
    mean: 0.6686644518272424
    stderr: 0.009985286894233177
    samples: 301
  Z_sticking:
    mean: 1.638126245847176
    stderr: 0.03020502814638058
    samples: 301
  Z_within_gap_min:
    mean: 3.6317209302325524
    stderr: 0.039473465615724464
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 684.6079734219269
    stderr: 9.128273271651441
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.7384318936877086
    stderr: 0.036513093086605664
    samples: 301
  Z_frictionless:
    mean: 0.431641196013289
    stderr: 0.022230155786057436
    samples: 301
  Z_s0:
    mean: 2.37458925621335
    stderr: 0.022600056237777784
    samples: 301
  Z_s0_s0:
    mean: 1.4965415827024666
    stderr: 0.036057186053060304
    samples: 301
  Z_s0_s1:
    mean: 0.8780476735108829
    stderr: 0.01225542166050588
    samples: 301
  Z_s1:
    mean: 3.7322110378340865
    stderr: 0.04759180953795936
    samples: 301
  Z_s1_s0:
    mean: 2.3982496157088296
    stderr: 0.03347376363988919
    samples: 301
  Z_s1_s1:
    mean: 1.3339614221252538
    stderr: 0.026986558475116527
    samples: 301
  Z_sliding:
    mean: 0.6686644518272424
    stderr: 0.009985286894233177
    samples: 301
  Z_sticking:
    mean: 1.638126245847176
    stderr: 0.03020502814638058
    samples: 301
  Z_within_gap_min:
    mean: 3.6317209302325524
    stderr: 0.039473465615724464
    samples: 301
  Z_without_rattlers:
    mean: 3.254010115567885
    stderr: 0.020168874313830947
    samples: 301
  contacts:
    mean: 684.6079734219269
    stderr: 9.128273271651441
    samples: 301
  rattler_fraction:
    mean: 0.24233887043189384
    stderr: 0.007795527906295466
    samples: 301
force_distribution:
  contacts:
    mean: 684.7704918032787
    stderr: 5.50614093241713
    samples: 61
  fraction_frictionless:
    mean: 0.1606247378098307
    stderr: 0.0076939709922066845
    samples: 61
  fraction_sliding:
    mean: 0.2396113585273548
    stderr: 0.0027817891666892217
    samples: 61
  fraction_sticking:
    mean: 0.5997639036628146
    stderr: 0.006388232457503422
    samples: 61
  mean_normal_force:
    mean: 191.0791824918011
    stderr: 9.118796009891705
    samples: 61
  mean_tangential_force:
    mean: 53.86494952150369
    stderr: 2.429351528047305
    samples: 61
  outside_fraction:
    mean: 0.002845742014039948
    stderr: 0.0003310285828114103
    samples: 61
  tangential_outside_fraction:
    mean: 0.001446586876634862
    stderr: 0.00026043105189781535
    samples: 61
  theta_second_moment:
    mean: 1.9437513936549238
    stderr: 0.020397232925000355
    samples: 61
  theta_second_moment_run: 2.0974706833707226
  underflow_fraction:
    mean: 0.001120170452316732
    stderr: 0.0001718015662277442
    samples: 61
force_distribution_contact:
  contacts:
    mean: 684.7704918032787
    stderr: 5.50614093241713
    samples: 61
  fraction_frictionless:
    mean: 0.1606247378098307
    stderr: 0.0076939709922066845
    samples: 61
  fraction_sliding:
    mean: 0.2396113585273548
    stderr: 0.0027817891666892217
    samples: 61
  fraction_sticking:
    mean: 0.5997639036628146
    stderr: 0.006388232457503422
    samples: 61
  mean_normal_force:
    mean: 190.99823854181287
    stderr: 9.105788341117977
    samples: 61
  mean_tangential_force:
    mean: 53.86494952150369
    stderr: 2.429351528047305
    samples: 61
  outside_fraction:
    mean: 0.0017499303174779725
    stderr: 0.00032322763764055937
    samples: 61
  tangential_outside_fraction:
    mean: 0.001446586876634862
    stderr: 0.00026043105189781535
    samples: 61
  theta_second_moment:
    mean: 1.9437172628956791
    stderr: 0.020372309234654502
    samples: 61
  theta_second_moment_run: 2.0972561470229927
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 907.8196721311475
    stderr: 6.444037457470225
    samples: 61
  fraction_frictionless:
    mean: 0.3661898705532079
    stderr: 0.008610885440642198
    samples: 61
  fraction_sliding:
    mean: 0.1809367643671772
    stderr: 0.002720981901826141
    samples: 61
  fraction_sticking:
    mean: 0.45287336507961473
    stderr: 0.00668472519642552
    samples: 61
  mean_normal_force:
    mean: 144.98825966727748
    stderr: 7.537527082509934
    samples: 61
  mean_tangential_force:
    mean: 40.872468162995304
    stderr: 2.016143882110453
    samples: 61
  outside_fraction:
    mean: 0.16253290164765796
    stderr: 0.0035672860056282655
    samples: 61
  tangential_outside_fraction:
    mean: 0.0061728416970933285
    stderr: 0.0005701781696553187
    samples: 61
  theta_second_moment:
    mean: 2.603853808592312
    stderr: 0.03455203702350843
    samples: 61
  theta_second_moment_run: 2.7987787425802138
  underflow_fraction:
    mean: 0.15590644746834645
    stderr: 0.0032904047659707276
    samples: 61
mobilization:
  contacts:
    mean: 684.7704918032787
    stderr: 5.50614093241713
    samples: 61
  frictional_fraction:
    mean: 0.8393752621901693
    stderr: 0.007693970992206683
    samples: 61
  mobilized_fraction:
    mean: 0.2396113585273548
    stderr: 0.0027817891666892217
    samples: 61
  sliding_fraction:
    mean: 0.2396113585273548
    stderr: 0.0027817891666892217
    samples: 61
  sticking_fraction:
    mean: 0.5997639036628146
    stderr: 0.006388232457503422
    samples: 61
physics:
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 6.60709e-05)
  contact_stiffness: 1197046.8973794107
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.19705e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000131082 d_s (1.31082 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 302 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.31809e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.52"
rheology:
  N1:
    mean: -6.706325766028064
    stderr: 1.2490325990496296
    samples: 301
  N2:
    mean: -19.567537194016488
    stderr: 1.6627117863195335
    samples: 301
  eta_s:
    mean: 53.00156151746501
    stderr: 2.5340119452467995
    samples: 301
  eta_s_contact:
    mean: 46.52847937439641
    stderr: 2.5407142237286133
    samples: 301
  eta_s_kinetic:
    mean: 0.0007912037789749351
    stderr: 6.747512817594622e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.172290939289567
    stderr: 0.040142426011202034
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.300000000000007
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0009859683448589691
    stderr: 5.6828600464635085e-05
    samples: 301
  mean_overlap:
    mean: 0.00015899779871861717
    stderr: 7.548930869697851e-06
    samples: 301
  particle_pressure:
    mean: 69.6664790402217
    stderr: 3.8208269437768987
    samples: 301
  shear_stress:
    mean: 53.00156151746501
    stderr: 2.5340119452467995
    samples: 301
  stress_contact:
    xx:
      mean: -79.98487726420139
      stderr: 4.401346396266126
      samples: 301
    xy:
      mean: 46.52847937439641
      stderr: 2.5407142237286133
      samples: 301
    xz:
      mean: 0.9084328846397951
      stderr: 0.753025764720662
      samples: 301
    yy:
      mean: -74.22922179207166
      stderr: 3.9243845332052074
      samples: 301
    yz:
      mean: -0.4388301767568433
      stderr: 0.9202121918876726
      samples: 301
    zz:
      mean: -54.71224251018523
      stderr: 3.244161583881218
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.006514487913931463
      stderr: 0.00028108504999145735
      samples: 301
    xy:
      mean: 0.0007912037789749351
      stderr: 6.747512817594622e-05
      samples: 301
    xz:
      mean: -5.086727190611416e-05
      stderr: 6.295613445843703e-05
      samples: 301
    yy:
      mean: -0.006337724795092004
      stderr: 0.00020498767139560608
      samples: 301
    yz:
      mean: 5.965657752606388e-06
      stderr: 8.530913379498557e-05
      samples: 301
    zz:
      mean: -0.004646604125623889
      stderr: 0.00016900071426549832
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6684835301305533
      stderr: 0.08736719262163789
      samples: 301
    xy:
      mean: 4.172290939289567
      stderr: 0.040142426011202034
      samples: 301
    xz:
      mean: -0.02215406427031731
      stderr: 0.03858846772226694
      samples: 301
    yy:
      mean: 0.28201000064891574
      stderr: 0.06726103890032978
      samples: 301
    yz:
      mean: 0.001596591430168838
      stderr: 0.04356760855763127
      samples: 301
    zz:
      mean: 0.33087679210949655
      stderr: 0.08209761843477364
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
      mean: 1.300000000000007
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
      mean: -80.65987528224589
      stderr: 4.434752382854832
      samples: 301
    xy:
      mean: 53.00156151746501
      stderr: 2.5340119452467995
      samples: 301
    xz:
      mean: 0.8862279530975731
      stderr: 0.7674207764152805
      samples: 301
    yy:
      mean: -73.95354951621786
      stderr: 3.9325631976013935
      samples: 301
    yz:
      mean: -0.4372276196689242
      stderr: 0.9170165583771935
      samples: 301
    zz:
      mean: -54.38601232220132
      stderr: 3.2709910741688297
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0059.h5
  particle_steps_per_second: 1391489.8275285931
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 117.879410079

