coordination:
  Z:
    mean: 3.3864186046511633
    stderr: 0.015137640380378958
    samples: 301
  Z_frictionless:
    mean: 0.004199335548172761
    stderr: 0.00028895546719098585
    samples: 301
  Z_s0:
    mean: 2.944692554871738
    stderr: 0.030320122227230618
    samples: 301
  Z_s0_s0:
    mean: 1.8687616869088457
    stderr: 0.031441076673491296
    samples: 301
  Z_s0_s1:
    mean: 1.0759308679628932
    stderr: 0.007377520860767864
    samples: 301
  Z_s1:
    mean: 4.59292408389944
    stderr: 0.02778848655061592
    samples: 301
  Z_s1_s0:
    mean: 2.9387365498090934
    stderr: 0.020150542052545115
    samples: 301
  Z_s1_s1:
    mean: 1.6541875340903451
    stderr: 0.012632864742335395
    samples: 301
  Z_sliding:
    mean: 0.9948039867109639
    stderr: 0.0076539120517636625
    samples: 301
  Z_sticking:
    mean: 2.387415282392026
    stderr: 0.018866766572527564
    samples: 301
  Z_within_gap_min:
    mean: 4.260558139534885
    stderr: 0.01311432468536273
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 846.6046511627907
    stderr: 3.7844100950947426
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.3864186046511633
    stderr: 0.015137640380378958
    samples: 301
  Z_frictionless:
    mean: 0.004199335548172761
    stderr: 0.00028895546719098585
    samples: 301
  Z_s0:
    mean: 2.944692554871738
    stderr: 0.030320122227230618
    samples: 301
  Z_s0_s0:
    mean: 1.8687616869088457
    stderr: 0.031441076673491296
    samples: 301
  Z_s0_s1:
    mean: 1.0759308679628932
    stderr: 0.007377520860767864
    samples: 301
  Z_s1:
    mean: 4.59292408389944
    stderr: 0.02778848655061592
    samples: 301
  Z_s1_s0:
    mean: 2.9387365498090934
    stderr: 0.020150542052545115
    samples: 301
  Z_s1_s1:
    mean: 1.6541875340903451
    stderr: 0.012632864742335395
    samples: 301
  Z_sliding:
    mean: 0.9948039867109639
    stderr: 0.0076539120517636625
    samples: 301
  Z_sticking:
    mean: 2.387415282392026
    stderr: 0.018866766572527564
    samples: 301
  Z_within_gap_min:
    mean: 4.260558139534885
    stderr: 0.01311432468536273
    samples: 301
  Z_without_rattlers:
    mean: 3.7919508101892387
    stderr: 0.01130933486205633
    samples: 301
  contacts:
    mean: 846.6046511627907
    stderr: 3.7844100950947426
    samples: 301
  rattler_fraction:
    mean: 0.14265116279069767
    stderr: 0.002705708746827034
    samples: 301
force_distribution:
  contacts:
    mean: 847.1147540983607
    stderr: 4.50447982997674
    samples: 61
  fraction_frictionless:
    mean: 0.001127646410672356
    stderr: 0.00015419410730578703
    samples: 61
  fraction_sliding:
    mean: 0.2954449426632784
    stderr: 0.0030311835425115737
    samples: 61
  fraction_sticking:
    mean: 0.7034274109260497
    stderr: 0.0030892262160907044
    samples: 61
  mean_normal_force:
    mean: 1040.9907937386088
    stderr: 50.74803476417157
    samples: 61
  mean_tangential_force:
    mean: 278.99364169354567
    stderr: 12.100451577096969
    samples: 61
  outside_fraction:
    mean: 0.0012995078552462747
    stderr: 0.00023571267777905593
    samples: 61
  tangential_outside_fraction:
    mean: 0.00044718514552322044
    stderr: 0.00015833123096628632
    samples: 61
  theta_second_moment:
    mean: 1.8082393055739674
    stderr: 0.014091750467272297
    samples: 61
  theta_second_moment_run: 2.0183625275515094
  underflow_fraction:
    mean: 0.00048172176042941546
    stderr: 0.0001014175101197407
    samples: 61
force_distribution_contact:
  contacts:
    mean: 847.1147540983607
    stderr: 4.50447982997674
    samples: 61
  fraction_frictionless:
    mean: 0.001127646410672356
    stderr: 0.00015419410730578703
    samples: 61
  fraction_sliding:
    mean: 0.2954449426632784
    stderr: 0.0030311835425115737
    samples: 61
  fraction_sticking:
    mean: 0.7034274109260497
    stderr: 0.0030892262160907044
    samples: 61
  mean_normal_force:
    mean: 1041.0476336204974
    stderr: 50.751031096867365
    samples: 61
  mean_tangential_force:
    mean: 278.99364169354567
    stderr: 12.100451577096969
    samples: 61
  outside_fraction:
    mean: 0.0008177860948168595
    stderr: 0.0001985766388504754
    samples: 61
  tangential_outside_fraction:
    mean: 0.00044718514552322044
    stderr: 0.00015833123096628632
    samples: 61
  theta_second_moment:
    mean: 1.8081595928120995
    stderr: 0.014070031629123268
    samples: 61
  theta_second_moment_run: 2.018291077963835
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1064.1639344262296
    stderr: 3.960651531180074
    samples: 61
  fraction_frictionless:
    mean: 0.20492830323772543
    stderr: 0.002233202926903976
    samples: 61
  fraction_sliding:
    mean: 0.23501897548628173
    stderr: 0.002237128208548144
    samples: 61
  fraction_sticking:
    mean: 0.5600527212759927
    stderr: 0.0033362022133070373
    samples: 61
  mean_normal_force:
    mean: 832.0107400902455
    stderr: 38.47241076631932
    samples: 61
  mean_tangential_force:
    mean: 222.9642348739755
    stderr: 10.031172130284416
    samples: 61
  outside_fraction:
    mean: 0.12427243845264259
    stderr: 0.0019975923783537176
    samples: 61
  tangential_outside_fraction:
    mean: 0.002518475270010447
    stderr: 0.00032012182080367143
    samples: 61
  theta_second_moment:
    mean: 2.276900453365313
    stderr: 0.021732226812860994
    samples: 61
  theta_second_moment_run: 2.5375919983255715
  underflow_fraction:
    mean: 0.12073754287010889
    stderr: 0.0018745661887188832
    samples: 61
mobilization:
  contacts:
    mean: 847.1147540983607
    stderr: 4.50447982997674
    samples: 61
  frictional_fraction:
    mean: 0.9988723535893278
    stderr: 0.00015419410730578694
    samples: 61
  mobilized_fraction:
    mean: 0.2954449426632784
    stderr: 0.0030311835425115737
    samples: 61
  sliding_fraction:
    mean: 0.2954449426632784
    stderr: 0.0030311835425115737
    samples: 61
  sticking_fraction:
    mean: 0.7034274109260497
    stderr: 0.0030892262160907044
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 2.3989e-05)
  contact_stiffness: 10387528.789847277
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.03875e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000149372 d_s (1.49372 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 410 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.51816e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.56"
rheology:
  N1:
    mean: -20.398368482107404
    stderr: 11.588030594451153
    samples: 301
  N2:
    mean: -72.30135001612976
    stderr: 6.161892529134691
    samples: 301
  eta_s:
    mean: 266.15267572660395
    stderr: 10.140960246730218
    samples: 301
  eta_s_contact:
    mean: 258.5891052490283
    stderr: 10.166751982147744
    samples: 301
  eta_s_kinetic:
    mean: -0.0007315263459759251
    stderr: 0.0001483732279070228
    samples: 301
  eta_s_lubrication:
    mean: 5.16430200392195
    stderr: 0.06664838550499065
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3999999999999937
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.0005940503434999557
    stderr: 2.7183560960366348e-05
    samples: 301
  mean_overlap:
    mean: 0.00010337919645020583
    stderr: 4.2683735752332644e-06
    samples: 301
  particle_pressure:
    mean: 519.6814429358401
    stderr: 22.889835520709322
    samples: 301
  shear_stress:
    mean: 266.15267572660395
    stderr: 10.140960246730218
    samples: 301
  stress_contact:
    xx:
      mean: -556.7341550963938
      stderr: 24.410504461630794
      samples: 301
    xy:
      mean: 258.5891052490283
      stderr: 10.166751982147744
      samples: 301
    xz:
      mean: -1.2414357872678459
      stderr: 3.380176686487359
      samples: 301
    yy:
      mean: -537.2908690970257
      stderr: 23.727706649970848
      samples: 301
    yz:
      mean: -1.5458355132871657
      stderr: 5.605865602126407
      samples: 301
    zz:
      mean: -465.08787362896567
      stderr: 21.424221282379932
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.014098458782573257
      stderr: 0.0004097875281482901
      samples: 301
    xy:
      mean: -0.0007315263459759251
      stderr: 0.0001483732279070228
      samples: 301
    xz:
      mean: 7.006304144846216e-05
      stderr: 0.00012628581030012806
      samples: 301
    yy:
      mean: -0.014409325527920087
      stderr: 0.0004561569691977561
      samples: 301
    yz:
      mean: 5.713674153423059e-07
      stderr: 0.0001247846954661574
      samples: 301
    zz:
      mean: -0.011139077677169954
      stderr: 0.0003275208798562676
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6325517074450049
      stderr: 0.0973678776344816
      samples: 301
    xy:
      mean: 5.16430200392195
      stderr: 0.06664838550499065
      samples: 301
    xz:
      mean: -0.007643667340139504
      stderr: 0.06153144560816039
      samples: 301
    yy:
      mean: 0.3228416420396642
      stderr: 0.09381813566281345
      samples: 301
    yz:
      mean: 0.03321122170977328
      stderr: 0.06367548394496887
      samples: 301
    zz:
      mean: 0.41792594225884294
      stderr: 0.09613532585630256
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
      mean: 1.3999999999999937
      stderr: 4.3587154224694115e-15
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
      mean: -557.380805262621
      stderr: 24.42390960882087
      samples: 301
    xy:
      mean: 266.15267572660395
      stderr: 10.140960246730218
      samples: 301
    xz:
      mean: -1.249009391566537
      stderr: 3.3851188023904375
      samples: 301
    yy:
      mean: -536.9824367805139
      stderr: 23.717328183117473
      samples: 301
    yz:
      mean: -1.5126237202099762
      stderr: 5.600677670362062
      samples: 301
    zz:
      mean: -464.6810867643844
      stderr: 21.429515720612454
      samples: 301
run:
  dt: 9.974888767164898e-06
  events: 301
  final_strain: 7.000002720005123
  output: results/point-0062.h5
  particle_steps_per_second: 1497935.8968283325
  particles: 500
  seed: 1
  status: complete
  steps: 682136
  wall_seconds: 227.691986501

