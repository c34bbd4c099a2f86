coordination:
  Z:
    mean: 3.1457674418604644
    stderr: 0.03535537914692293
    samples: 301
  Z_frictionless:
    mean: 1.360757475083057
    stderr: 0.1451552764751143
    samples: 301
  Z_s0:
    mean: 2.7275929052520738
    stderr: 0.02902662666799841
    samples: 301
  Z_s0_s0:
    mean: 1.69289980574769
    stderr: 0.019083160533989268
    samples: 301
  Z_s0_s1:
    mean: 1.034693099504384
    stderr: 0.0186558112766335
    samples: 301
  Z_s1:
    mean: 4.2879456537908505
    stderr: 0.05806437575733379
    samples: 301
  Z_s1_s0:
    mean: 2.8261020479000356
    stderr: 0.05095542483020785
    samples: 301
  Z_s1_s1:
    mean: 1.461843605890812
    stderr: 0.02386020088838843
    samples: 301
  Z_sliding:
    mean: 0.2804119601328904
    stderr: 0.03601004611485856
    samples: 301
  Z_sticking:
    mean: 1.5045980066445177
    stderr: 0.1435329267387785
    samples: 301
  Z_within_gap_min:
    mean: 4.181222591362126
    stderr: 0.018513666097188394
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 786.4418604651163
    stderr: 8.83884478673073
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.1457674418604644
    stderr: 0.03535537914692293
    samples: 301
  Z_frictionless:
    mean: 1.360757475083057
    stderr: 0.1451552764751143
    samples: 301
  Z_s0:
    mean: 2.7275929052520738
    stderr: 0.02902662666799841
    samples: 301
  Z_s0_s0:
    mean: 1.69289980574769
    stderr: 0.019083160533989268
    samples: 301
  Z_s0_s1:
    mean: 1.034693099504384
    stderr: 0.0186558112766335
    samples: 301
  Z_s1:
    mean: 4.2879456537908505
    stderr: 0.05806437575733379
    samples: 301
  Z_s1_s0:
    mean: 2.8261020479000356
    stderr: 0.05095542483020785
    samples: 301
  Z_s1_s1:
    mean: 1.461843605890812
    stderr: 0.02386020088838843
    samples: 301
  Z_sliding:
    mean: 0.2804119601328904
    stderr: 0.03601004611485856
    samples: 301
  Z_sticking:
    mean: 1.5045980066445177
    stderr: 0.1435329267387785
    samples: 301
  Z_within_gap_min:
    mean: 4.181222591362126
    stderr: 0.018513666097188394
    samples: 301
  Z_without_rattlers:
    mean: 3.6190910465834008
    stderr: 0.031344942131709026
    samples: 301
  contacts:
    mean: 786.4418604651163
    stderr: 8.83884478673073
    samples: 301
  rattler_fraction:
    mean: 0.18782724252491703
    stderr: 0.0055241545836877785
    samples: 301
force_distribution:
  contacts:
    mean: 790.2131147540983
    stderr: 9.281318407421512
    samples: 61
  fraction_frictionless:
    mean: 0.44246627329155075
    stderr: 0.05335807849392867
    samples: 61
  fraction_sliding:
    mean: 0.08744514521264397
    stderr: 0.011788629747633849
    samples: 61
  fraction_sticking:
    mean: 0.47008858149580535
    stderr: 0.042025123257800966
    samples: 61
  mean_normal_force:
    mean: 570.283997922021
    stderr: 80.10188500207984
    samples: 61
  mean_tangential_force:
    mean: 136.64250947683374
    stderr: 21.6044963900976
    samples: 61
  outside_fraction:
    mean: 0.0029200342147216716
    stderr: 0.0005365406009240775
    samples: 61
  tangential_outside_fraction:
    mean: 0.014841360018850815
    stderr: 0.004252357131565056
    samples: 61
  theta_second_moment:
    mean: 2.0059825799893227
    stderr: 0.036904182769444044
    samples: 61
  theta_second_moment_run: 2.6696332715800244
  underflow_fraction:
    mean: 0.0005954456476790614
    stderr: 0.00013472303458374378
    samples: 61
force_distribution_contact:
  contacts:
    mean: 790.2131147540983
    stderr: 9.281318407421512
    samples: 61
  fraction_frictionless:
    mean: 0.44246627329155075
    stderr: 0.05335807849392867
    samples: 61
  fraction_sliding:
    mean: 0.08744514521264397
    stderr: 0.011788629747633849
    samples: 61
  fraction_sticking:
    mean: 0.47008858149580535
    stderr: 0.042025123257800966
    samples: 61
  mean_normal_force:
    mean: 570.204027925838
    stderr: 80.03439981124328
    samples: 61
  mean_tangential_force:
    mean: 136.64250947683374
    stderr: 21.6044963900976
    samples: 61
  outside_fraction:
    mean: 0.0023458235963469505
    stderr: 0.0004541698266328845
    samples: 61
  tangential_outside_fraction:
    mean: 0.014841360018850815
    stderr: 0.004252357131565056
    samples: 61
  theta_second_moment:
    mean: 2.0059957908940844
    stderr: 0.03685998201907095
    samples: 61
  theta_second_moment_run: 2.6695871169492196
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1045.672131147541
    stderr: 4.403495860400684
    samples: 61
  fraction_frictionless:
    mean: 0.5721978073876886
    stderr: 0.042873778573129684
    samples: 61
  fraction_sliding:
    mean: 0.06756603262223615
    stderr: 0.009362795968844179
    samples: 61
  fraction_sticking:
    mean: 0.3602361599900752
    stderr: 0.03382897027794736
    samples: 61
  mean_normal_force:
    mean: 441.3867587127826
    stderr: 64.69482916676742
    samples: 61
  mean_tangential_force:
    mean: 106.03814866254241
    stderr: 17.355659369411377
    samples: 61
  outside_fraction:
    mean: 0.15505986961497983
    stderr: 0.005370364876640617
    samples: 61
  tangential_outside_fraction:
    mean: 0.02026421381595701
    stderr: 0.0037494063992812732
    samples: 61
  theta_second_moment:
    mean: 2.687787235496478
    stderr: 0.0690410825797854
    samples: 61
  theta_second_moment_run: 3.5359644107611405
  underflow_fraction:
    mean: 0.146750747474263
    stderr: 0.004447328854880466
    samples: 61
mobilization:
  contacts:
    mean: 790.2131147540983
    stderr: 9.281318407421512
    samples: 61
  frictional_fraction:
    mean: 0.5575337267084494
    stderr: 0.05335807849392867
    samples: 61
  mobilized_fraction:
    mean: 0.08744514521264397
    stderr: 0.011788629747633849
    samples: 61
  sliding_fraction:
    mean: 0.08744514521264397
    stderr: 0.011788629747633849
    samples: 61
  sticking_fraction:
    mean: 0.47008858149580535
    stderr: 0.042025123257800966
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 0.000110615)
  contact_stiffness: 6518541.509153327
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 6.51854e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 6.11493e-05 d_s (0.611493 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 354 times so far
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
    mean: -19.811322910070622
    stderr: 4.332557894657247
    samples: 301
  N2:
    mean: -52.52939309435191
    stderr: 6.494512339035866
    samples: 301
  eta_s:
    mean: 147.53026763533725
    stderr: 17.154861524817967
    samples: 301
  eta_s_contact:
    mean: 139.52520187420637
    stderr: 17.206512196896192
    samples: 301
  eta_s_kinetic:
    mean: 2.6427750166514068e-05
    stderr: 0.00010608116824067134
    samples: 301
  eta_s_lubrication:
    mean: 5.605039333380846
    stderr: 0.06109885752264489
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
    mean: 0.0005241390568261324
    stderr: 6.01540528021554e-05
    samples: 301
  mean_overlap:
    mean: 8.655802544086463e-05
    stderr: 1.1044209325495586e-05
    samples: 301
  particle_pressure:
    mean: 261.8899339809274
    stderr: 35.1759400839586
    samples: 301
  shear_stress:
    mean: 147.53026763533725
    stderr: 17.154861524817967
    samples: 301
  stress_contact:
    xx:
      mean: -291.9220136899701
      stderr: 38.7067453901695
      samples: 301
    xy:
      mean: 139.52520187420637
      stderr: 17.206512196896192
      samples: 301
    xz:
      mean: -0.2835882874214849
      stderr: 2.3244273154425734
      samples: 301
    yy:
      mean: -273.0212828965106
      stderr: 36.33438264372146
      samples: 301
    yz:
      mean: 1.739672612338659
      stderr: 2.240404111331376
      samples: 301
    zz:
      mean: -220.6511367585886
      stderr: 30.638990001995634
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.011617447612527759
      stderr: 0.0009285096672888483
      samples: 301
    xy:
      mean: 2.6427750166514068e-05
      stderr: 0.00010608116824067134
      samples: 301
    xz:
      mean: 0.00010454883859739623
      stderr: 0.0001110870930053711
      samples: 301
    yy:
      mean: -0.011099704664622559
      stderr: 0.000827006918974897
      samples: 301
    yz:
      mean: -0.00012392228139366902
      stderr: 0.00018354656796820592
      samples: 301
    zz:
      mean: -0.008910812844348302
      stderr: 0.0006530306289113586
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6736491481760116
      stderr: 0.07817161617109877
      samples: 301
    xy:
      mean: 5.605039333380846
      stderr: 0.06109885752264489
      samples: 301
    xz:
      mean: -0.03509899028914696
      stderr: 0.047482201799998215
      samples: 301
    yy:
      mean: 0.23642522548714134
      stderr: 0.14121816980478355
      samples: 301
    yz:
      mean: 0.061933214034135604
      stderr: 0.059402234392184
      samples: 301
    zz:
      mean: 0.39348329009663113
      stderr: 0.08231445834368684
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
      mean: -292.6072802857584
      stderr: 38.70807113603041
      samples: 301
    xy:
      mean: 147.53026763533725
      stderr: 17.154861524817967
      samples: 301
    xz:
      mean: -0.31858272887203337
      stderr: 2.334787783535164
      samples: 301
    yy:
      mean: -272.79595737568786
      stderr: 36.32417254655244
      samples: 301
    yz:
      mean: 1.8014819040914019
      stderr: 2.2486649015974414
      samples: 301
    zz:
      mean: -220.26656428133597
      stderr: 30.657680864586997
      samples: 301
run:
  dt: 1.2591833254805992e-05
  events: 301
  final_strain: 7.0000125420969495
  output: results/point-0074.h5
  particle_steps_per_second: 2255102.7460508365
  particles: 500
  seed: 1
  status: complete
  steps: 533041
  wall_seconds: 118.185524126

