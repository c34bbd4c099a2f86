coordination:
  Z:
    mean: 3.377086092715232
    stderr: 0.016685188594041424
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.906343864220316
    stderr: 0.01650501600689201
    samples: 151
  Z_s0_s0:
    mean: 1.77327832663844
    stderr: 0.034812058837905585
    samples: 151
  Z_s0_s1:
    mean: 1.1330655375818763
    stderr: 0.011300140683883747
    samples: 151
  Z_s1:
    mean: 4.662844716813284
    stderr: 0.025490057993368953
    samples: 151
  Z_s1_s0:
    mean: 3.0947909459325875
    stderr: 0.030864563360458615
    samples: 151
  Z_s1_s1:
    mean: 1.5680537708806952
    stderr: 0.02609721063787233
    samples: 151
  Z_sliding:
    mean: 0.24874172185430474
    stderr: 0.003118476782985316
    samples: 151
  Z_sticking:
    mean: 3.128344370860928
    stderr: 0.018553792235012877
    samples: 151
  Z_within_gap_min:
    mean: 4.3617748344370835
    stderr: 0.012013200265011275
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 844.2715231788079
    stderr: 4.171297148510357
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.377086092715232
    stderr: 0.016685188594041424
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.906343864220316
    stderr: 0.01650501600689201
    samples: 151
  Z_s0_s0:
    mean: 1.77327832663844
    stderr: 0.034812058837905585
    samples: 151
  Z_s0_s1:
    mean: 1.1330655375818763
    stderr: 0.011300140683883747
    samples: 151
  Z_s1:
    mean: 4.662844716813284
    stderr: 0.025490057993368953
    samples: 151
  Z_s1_s0:
    mean: 3.0947909459325875
    stderr: 0.030864563360458615
    samples: 151
  Z_s1_s1:
    mean: 1.5680537708806952
    stderr: 0.02609721063787233
    samples: 151
  Z_sliding:
    mean: 0.24874172185430474
    stderr: 0.003118476782985316
    samples: 151
  Z_sticking:
    mean: 3.128344370860928
    stderr: 0.018553792235012877
    samples: 151
  Z_within_gap_min:
    mean: 4.3617748344370835
    stderr: 0.012013200265011275
    samples: 151
  Z_without_rattlers:
    mean: 3.8540570804011773
    stderr: 0.012850197884445391
    samples: 151
  contacts:
    mean: 844.2715231788079
    stderr: 4.171297148510357
    samples: 151
  rattler_fraction:
    mean: 0.14807947019867562
    stderr: 0.0026485287324612694
    samples: 151
force_distribution:
  contacts:
    mean: 855.9677419354839
    stderr: 6.267252981774791
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.07013280857272645
    stderr: 0.0029627079341103335
    samples: 31
  fraction_sticking:
    mean: 0.9298671914272734
    stderr: 0.002962707934110335
    samples: 31
  mean_normal_force:
    mean: 25913.67294327774
    stderr: 5528.873999272021
    samples: 31
  mean_tangential_force:
    mean: 7439.539400580432
    stderr: 1798.5100336959101
    samples: 31
  outside_fraction:
    mean: 0.0009578565290577491
    stderr: 0.00025114645966805725
    samples: 31
  tangential_outside_fraction:
    mean: 0.0005422792123217852
    stderr: 0.0002162645091672194
    samples: 31
  theta_second_moment:
    mean: 1.7364208596568942
    stderr: 0.01634180618981362
    samples: 31
  theta_second_moment_run: 3.942146468274725
  underflow_fraction:
    mean: 0.00022570098338277558
    stderr: 0.00010129895974955237
    samples: 31
force_distribution_contact:
  contacts:
    mean: 855.9677419354839
    stderr: 6.267252981774791
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.07013280857272645
    stderr: 0.0029627079341103335
    samples: 31
  fraction_sticking:
    mean: 0.9298671914272734
    stderr: 0.002962707934110335
    samples: 31
  mean_normal_force:
    mean: 25914.14972788416
    stderr: 5529.264034190284
    samples: 31
  mean_tangential_force:
    mean: 7439.539400580432
    stderr: 1798.5100336959101
    samples: 31
  outside_fraction:
    mean: 0.0007321555456749735
    stderr: 0.00023518487900132856
    samples: 31
  tangential_outside_fraction:
    mean: 0.0005422792123217852
    stderr: 0.0002162645091672194
    samples: 31
  theta_second_moment:
    mean: 1.7364587605498842
    stderr: 0.016339354918979806
    samples: 31
  theta_second_moment_run: 3.9424107016902594
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1090.032258064516
    stderr: 3.9061372772497482
    samples: 31
  fraction_frictionless:
    mean: 0.21485150080886634
    stderr: 0.004534794992043057
    samples: 31
  fraction_sliding:
    mean: 0.054853946342128576
    stderr: 0.002209030498984235
    samples: 31
  fraction_sticking:
    mean: 0.730294552849005
    stderr: 0.005796759961519629
    samples: 31
  mean_normal_force:
    mean: 20894.74056731488
    stderr: 4641.5738179671225
    samples: 31
  mean_tangential_force:
    mean: 5993.873852332354
    stderr: 1515.8349480541556
    samples: 31
  outside_fraction:
    mean: 0.11784513869774872
    stderr: 0.0029597525177681608
    samples: 31
  tangential_outside_fraction:
    mean: 0.0020173838506168987
    stderr: 0.00033391421741860513
    samples: 31
  theta_second_moment:
    mean: 2.21414056184648
    stderr: 0.02707602428991888
    samples: 31
  theta_second_moment_run: 5.0200985382721
  underflow_fraction:
    mean: 0.1155286391562566
    stderr: 0.002880997869571363
    samples: 31
mobilization:
  contacts:
    mean: 855.9677419354839
    stderr: 6.267252981774791
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.07013280857272645
    stderr: 0.0029627079341103335
    samples: 31
  sliding_fraction:
    mean: 0.07013280857272645
    stderr: 0.0029627079341103335
    samples: 31
  sticking_fraction:
    mean: 0.9298671914272734
    stderr: 0.002962707934110335
    samples: 31
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 9.97444e-07)
  contact_stiffness: 285125387.6439367
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.85125e+08 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 8 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00013705 d_s (1.3705 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 4.75977e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 459 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.00098e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "4.75977e-07"
  timestep_changes: 0 changes
  timestep_limit: 4.75977e-07 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: 184.45590306184147
    stderr: 123.15280240767596
    samples: 151
  N2:
    mean: -1630.599285105343
    stderr: 204.22323729741592
    samples: 151
  eta_s:
    mean: 3766.690690777028
    stderr: 495.65776581076796
    samples: 151
  eta_s_contact:
    mean: 3759.1308330526153
    stderr: 495.84655176564604
    samples: 151
  eta_s_kinetic:
    mean: -0.0011272725867601705
    stderr: 0.00012817018846276822
    samples: 151
  eta_s_lubrication:
    mean: 5.123484996999381
    stderr: 0.3390112225902922
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.4374999999999998
    stderr: 3.8459253727671276e-16
    samples: 151
  max_overlap:
    mean: 0.00033946853107592667
    stderr: 4.352887983168686e-05
    samples: 151
  mean_overlap:
    mean: 6.28997785762363e-05
    stderr: 8.556467100973896e-06
    samples: 151
  particle_pressure:
    mean: 9097.37518253794
    stderr: 1309.9006518325402
    samples: 151
  shear_stress:
    mean: 3766.690690777028
    stderr: 495.65776581076796
    samples: 151
  stress_contact:
    xx:
      mean: -9517.932891884631
      stderr: 1334.9834017979429
      samples: 151
    xy:
      mean: 3759.1308330526153
      stderr: 495.84655176564604
      samples: 151
    xz:
      mean: 98.68143305278409
      stderr: 51.0359695274924
      samples: 151
    yy:
      mean: -9703.202814897959
      stderr: 1386.8597546910692
      samples: 151
    yz:
      mean: -140.1056166436527
      stderr: 49.68381350215012
      samples: 151
    zz:
      mean: -8072.238680164363
      stderr: 1213.4314565111772
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.00564380525801828
      stderr: 0.000549486785685909
      samples: 151
    xy:
      mean: -0.0011272725867601705
      stderr: 0.00012817018846276822
      samples: 151
    xz:
      mean: -3.5482969084955894e-05
      stderr: 4.9805078551196535e-05
      samples: 151
    yy:
      mean: -0.0054521546258376056
      stderr: 0.0004826030093110993
      samples: 151
    yz:
      mean: 0.0001872178573980192
      stderr: 7.175103901674452e-05
      samples: 151
    zz:
      mean: -0.0054599922864481416
      stderr: 0.0005577522540099727
      samples: 151
  stress_lubrication:
    xx:
      mean: 0.0008601580587800806
      stderr: 0.507571451682723
      samples: 151
    xy:
      mean: 5.123484996999381
      stderr: 0.3390112225902922
      samples: 151
    xz:
      mean: -0.3226026311418092
      stderr: 0.29500908818117294
      samples: 151
    yy:
      mean: 0.8146884589147146
      stderr: 0.6538782156108818
      samples: 151
    yz:
      mean: -0.4794250761285539
      stderr: 0.3219057769088857
      samples: 151
    zz:
      mean: 0.449846668320766
      stderr: 0.5382918899266629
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
      mean: 1.4374999999999998
      stderr: 3.8459253727671276e-16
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
      mean: -9517.93767553183
      stderr: 1334.8267666707923
      samples: 151
    xy:
      mean: 3766.690690777028
      stderr: 495.65776581076796
      samples: 151
    xz:
      mean: 98.3587949386732
      stderr: 50.9790958054397
      samples: 151
    yy:
      mean: -9702.393578593674
      stderr: 1386.5630616891845
      samples: 151
    yz:
      mean: -140.5848545019238
      stderr: 49.80093428612545
      samples: 151
    zz:
      mean: -8071.7942934883295
      stderr: 1213.3424332819695
      samples: 151
run:
  dt: 4.759773053294991e-07
  events: 151
  final_strain: 4.00000011416444
  output: results-low-stokes/point-0018.h5
  particle_steps_per_second: 2369605.907313336
  particles: 500
  seed: 1
  status: complete
  steps: 7513764
  wall_seconds: 1585.445912506

