coordination:
  Z:
    mean: 3.2316291390728487
    stderr: 0.030244410559152467
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.7666196214670866
    stderr: 0.036750723290798704
    samples: 151
  Z_s0_s0:
    mean: 1.6671733072775314
    stderr: 0.031170632504607665
    samples: 151
  Z_s0_s1:
    mean: 1.0994463141895563
    stderr: 0.006677593490900487
    samples: 151
  Z_s1:
    mean: 4.501729761787094
    stderr: 0.04735863373748882
    samples: 151
  Z_s1_s0:
    mean: 3.0029653059207266
    stderr: 0.018238800131862545
    samples: 151
  Z_s1_s1:
    mean: 1.4987644558663629
    stderr: 0.028878216683505452
    samples: 151
  Z_sliding:
    mean: 0.29470198675496706
    stderr: 0.003470576582642489
    samples: 151
  Z_sticking:
    mean: 2.936927152317879
    stderr: 0.03321245409428119
    samples: 151
  Z_within_gap_min:
    mean: 4.133456953642383
    stderr: 0.01643090408542013
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 807.9072847682119
    stderr: 7.561102639788123
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.2316291390728487
    stderr: 0.030244410559152467
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.7666196214670866
    stderr: 0.036750723290798704
    samples: 151
  Z_s0_s0:
    mean: 1.6671733072775314
    stderr: 0.031170632504607665
    samples: 151
  Z_s0_s1:
    mean: 1.0994463141895563
    stderr: 0.006677593490900487
    samples: 151
  Z_s1:
    mean: 4.501729761787094
    stderr: 0.04735863373748882
    samples: 151
  Z_s1_s0:
    mean: 3.0029653059207266
    stderr: 0.018238800131862545
    samples: 151
  Z_s1_s1:
    mean: 1.4987644558663629
    stderr: 0.028878216683505452
    samples: 151
  Z_sliding:
    mean: 0.29470198675496706
    stderr: 0.003470576582642489
    samples: 151
  Z_sticking:
    mean: 2.936927152317879
    stderr: 0.03321245409428119
    samples: 151
  Z_within_gap_min:
    mean: 4.133456953642383
    stderr: 0.01643090408542013
    samples: 151
  Z_without_rattlers:
    mean: 3.7204262916726023
    stderr: 0.02868827659139238
    samples: 151
  contacts:
    mean: 807.9072847682119
    stderr: 7.561102639788123
    samples: 151
  rattler_fraction:
    mean: 0.16446357615894042
    stderr: 0.003623137208261548
    samples: 151
force_distribution:
  contacts:
    mean: 811
    stderr: 7.8139831925422865
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.09233864307604545
    stderr: 0.002223359592551927
    samples: 31
  fraction_sticking:
    mean: 0.9076613569239546
    stderr: 0.002223359592551927
    samples: 31
  mean_normal_force:
    mean: 4152.201757212954
    stderr: 631.2662928841432
    samples: 31
  mean_tangential_force:
    mean: 1375.1836767957511
    stderr: 217.68427076481507
    samples: 31
  outside_fraction:
    mean: 0.0006057468355553546
    stderr: 0.00017523202619931867
    samples: 31
  tangential_outside_fraction:
    mean: 0.00038847732714071705
    stderr: 0.00020134618375398968
    samples: 31
  theta_second_moment:
    mean: 1.7244031837586724
    stderr: 0.014005505297545589
    samples: 31
  theta_second_moment_run: 2.449104496559776
  underflow_fraction:
    mean: 0.0003626177647500422
    stderr: 0.00015823182767938393
    samples: 31
force_distribution_contact:
  contacts:
    mean: 811
    stderr: 7.8139831925422865
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.09233864307604545
    stderr: 0.002223359592551927
    samples: 31
  fraction_sticking:
    mean: 0.9076613569239546
    stderr: 0.002223359592551927
    samples: 31
  mean_normal_force:
    mean: 4152.8362356386915
    stderr: 631.6019367519497
    samples: 31
  mean_tangential_force:
    mean: 1375.1836767957511
    stderr: 217.68427076481507
    samples: 31
  outside_fraction:
    mean: 0.00024312907080531235
    stderr: 0.00010745454726800662
    samples: 31
  tangential_outside_fraction:
    mean: 0.00038847732714071705
    stderr: 0.00020134618375398968
    samples: 31
  theta_second_moment:
    mean: 1.7243600281859863
    stderr: 0.013995283645040676
    samples: 31
  theta_second_moment_run: 2.4495324560449823
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1033.8064516129032
    stderr: 4.586205680405752
    samples: 31
  fraction_frictionless:
    mean: 0.21565436466516988
    stderr: 0.005203135786474279
    samples: 31
  fraction_sliding:
    mean: 0.07227562320229802
    stderr: 0.001553872855732215
    samples: 31
  fraction_sticking:
    mean: 0.7120700121325321
    stderr: 0.005947036417275135
    samples: 31
  mean_normal_force:
    mean: 3307.3810652734805
    stderr: 530.7607421262284
    samples: 31
  mean_tangential_force:
    mean: 1095.939745783594
    stderr: 183.21478165217067
    samples: 31
  outside_fraction:
    mean: 0.12397121290322397
    stderr: 0.0033537851467749184
    samples: 31
  tangential_outside_fraction:
    mean: 0.0022427919969954225
    stderr: 0.00034135690424800673
    samples: 31
  theta_second_moment:
    mean: 2.2022178302965068
    stderr: 0.032362775287344735
    samples: 31
  theta_second_moment_run: 3.1226099827934815
  underflow_fraction:
    mean: 0.1213653314645236
    stderr: 0.0031675735705354174
    samples: 31
mobilization:
  contacts:
    mean: 811
    stderr: 7.8139831925422865
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.09233864307604545
    stderr: 0.002223359592551927
    samples: 31
  sliding_fraction:
    mean: 0.09233864307604545
    stderr: 0.002223359592551927
    samples: 31
  sticking_fraction:
    mean: 0.9076613569239546
    stderr: 0.002223359592551927
    samples: 31
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 1.01258e-05)
  contact_stiffness: 42340174.794953056
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.23402e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00011017 d_s"
  contact_time: 1.23517e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 341 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.51816e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.23517e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.23517e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.56"
rheology:
  N1:
    mean: 1.9034201653596008
    stderr: 15.787343941171924
    samples: 151
  N2:
    mean: -280.86820259509904
    stderr: 31.257545054605902
    samples: 151
  eta_s:
    mean: 861.048660116228
    stderr: 143.64654847854788
    samples: 151
  eta_s_contact:
    mean: 853.7632245814291
    stderr: 143.7116550976431
    samples: 151
  eta_s_kinetic:
    mean: -0.00035381884609701644
    stderr: 6.797035835309457e-05
    samples: 151
  eta_s_lubrication:
    mean: 4.885789353644703
    stderr: 0.12588597556466985
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.400000000000004
    stderr: 1.538370149106851e-15
    samples: 151
  max_overlap:
    mean: 0.0005071692516008213
    stderr: 8.024796912423485e-05
    samples: 151
  mean_overlap:
    mean: 9.458071413301723e-05
    stderr: 1.6570673773662347e-05
    samples: 151
  particle_pressure:
    mean: 1887.1002009917
    stderr: 351.4496332382648
    samples: 151
  shear_stress:
    mean: 861.048660116228
    stderr: 143.64654847854788
    samples: 151
  stress_contact:
    xx:
      mean: -1978.8202160736312
      stderr: 364.8942561127655
      samples: 151
    xy:
      mean: 853.7632245814291
      stderr: 143.7116550976431
      samples: 151
    xz:
      mean: -7.364883893763703
      stderr: 9.635086151195416
      samples: 151
    yy:
      mean: -1981.4296976050439
      stderr: 359.14042562447565
      samples: 151
    yz:
      mean: -11.50518069066532
      stderr: 22.93714564761365
      samples: 151
    zz:
      mean: -1700.7775980683346
      stderr: 330.8715288947867
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0023494107405145305
      stderr: 0.0002759786983300419
      samples: 151
    xy:
      mean: -0.00035381884609701644
      stderr: 6.797035835309457e-05
      samples: 151
    xz:
      mean: 2.339403683657767e-05
      stderr: 2.0013150872044915e-05
      samples: 151
    yy:
      mean: -0.0021968457770633557
      stderr: 0.00029518221941298285
      samples: 151
    yz:
      mean: -1.5419907439824778e-06
      stderr: 1.8269926728745803e-05
      samples: 151
    zz:
      mean: -0.0019358795096478887
      stderr: 0.00021951426715982922
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.631422928789005
      stderr: 0.23936800049701557
      samples: 151
    xy:
      mean: 4.885789353644703
      stderr: 0.12588597556466985
      samples: 151
    xz:
      mean: -0.10054016731552176
      stderr: 0.13521734490039827
      samples: 151
    yy:
      mean: 0.07448587230238057
      stderr: 0.29557650695550286
      samples: 151
    yz:
      mean: -0.15959583819580525
      stderr: 0.140304108062707
      samples: 151
    zz:
      mean: 0.2903279644241126
      stderr: 0.2678058470756847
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
      mean: 1.400000000000004
      stderr: 1.538370149106851e-15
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
      mean: -1979.453988413159
      stderr: 364.89986655099557
      samples: 151
    xy:
      mean: 861.048660116228
      stderr: 143.64654847854788
      samples: 151
    xz:
      mean: -7.4654006670423785
      stderr: 9.597013836052728
      samples: 151
    yy:
      mean: -1981.3574085785197
      stderr: 359.1452014817734
      samples: 151
    yz:
      mean: -11.664778070851877
      stderr: 22.849330420946497
      samples: 151
    zz:
      mean: -1700.4892059834199
      stderr: 330.82213977938534
      samples: 151
run:
  dt: 1.2351732199122867e-06
  events: 151
  final_strain: 4.000001148149918
  output: results-low-stokes/point-0015.h5
  particle_steps_per_second: 2423773.187283041
  particles: 500
  seed: 1
  status: complete
  steps: 3208532
  wall_seconds: 661.887840173

