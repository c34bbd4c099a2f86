coordination:
  Z:
    mean: 2.0838006644518274
    stderr: 0.04737671708551235
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.8268340504329843
    stderr: 0.04526495330788398
    samples: 301
  Z_s0_s0:
    mean: 1.185084327287912
    stderr: 0.02506500450102172
    samples: 301
  Z_s0_s1:
    mean: 0.6417497231450717
    stderr: 0.020508250621375273
    samples: 301
  Z_s1:
    mean: 2.78566469975703
    stderr: 0.06232232998446617
    samples: 301
  Z_s1_s0:
    mean: 1.7528387960529574
    stderr: 0.0560150725927116
    samples: 301
  Z_s1_s1:
    mean: 1.0328259037040712
    stderr: 0.04143860021355222
    samples: 301
  Z_sliding:
    mean: 2.0838006644518274
    stderr: 0.0473767170855124
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.1007574750830544
    stderr: 0.05109536508032398
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 520.9501661129568
    stderr: 11.844179271378097
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.0838006644518274
    stderr: 0.04737671708551235
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.8268340504329843
    stderr: 0.04526495330788398
    samples: 301
  Z_s0_s0:
    mean: 1.185084327287912
    stderr: 0.02506500450102172
    samples: 301
  Z_s0_s1:
    mean: 0.6417497231450717
    stderr: 0.020508250621375273
    samples: 301
  Z_s1:
    mean: 2.78566469975703
    stderr: 0.06232232998446617
    samples: 301
  Z_s1_s0:
    mean: 1.7528387960529574
    stderr: 0.0560150725927116
    samples: 301
  Z_s1_s1:
    mean: 1.0328259037040712
    stderr: 0.04143860021355222
    samples: 301
  Z_sliding:
    mean: 2.0838006644518274
    stderr: 0.0473767170855124
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.1007574750830544
    stderr: 0.05109536508032398
    samples: 301
  Z_without_rattlers:
    mean: 2.697501251681804
    stderr: 0.02227412027987227
    samples: 301
  contacts:
    mean: 520.9501661129568
    stderr: 11.844179271378097
    samples: 301
  rattler_fraction:
    mean: 0.4426578073089699
    stderr: 0.021300053732156505
    samples: 301
force_distribution:
  contacts:
    mean: 520
    stderr: 7.902116955661462
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 25.951367035953638
    stderr: 0.4742718457677921
    samples: 61
  mean_tangential_force:
    mean: 0.002597303603951851
    stderr: 4.7440051187785476e-05
    samples: 61
  outside_fraction:
    mean: 0.00382096067995983
    stderr: 0.00042125706934664363
    samples: 61
  tangential_outside_fraction:
    mean: 0.0015973806912868902
    stderr: 0.0002856841007729966
    samples: 61
  theta_second_moment:
    mean: 1.849112103140707
    stderr: 0.023583634013147035
    samples: 61
  theta_second_moment_run: 1.8711933257895037
  underflow_fraction:
    mean: 0.002100834893637572
    stderr: 0.00027032411822025185
    samples: 61
force_distribution_contact:
  contacts:
    mean: 520
    stderr: 7.902116955661462
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 25.97303603951852
    stderr: 0.4744005118778554
    samples: 61
  mean_tangential_force:
    mean: 0.002597303603951851
    stderr: 4.7440051187785476e-05
    samples: 61
  outside_fraction:
    mean: 0.0015973806912868902
    stderr: 0.0002856841007729966
    samples: 61
  tangential_outside_fraction:
    mean: 0.0015973806912868902
    stderr: 0.0002856841007729966
    samples: 61
  theta_second_moment:
    mean: 1.8461936337159777
    stderr: 0.023409788630780998
    samples: 61
  theta_second_moment_run: 1.8682997332221558
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 775.5245901639345
    stderr: 9.624585442205676
    samples: 61
  fraction_frictionless:
    mean: 0.3295973166259159
    stderr: 0.0033173239985961446
    samples: 61
  fraction_sliding:
    mean: 0.6704026833740842
    stderr: 0.003317323998596142
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 17.437704240724194
    stderr: 0.3955093839132322
    samples: 61
  mean_tangential_force:
    mean: 0.0017424030584799709
    stderr: 3.591780927630513e-05
    samples: 61
  outside_fraction:
    mean: 0.22667932351605297
    stderr: 0.0037823922094751467
    samples: 61
  tangential_outside_fraction:
    mean: 0.009433593952271849
    stderr: 0.0007320478028385862
    samples: 61
  theta_second_moment:
    mean: 2.97479325386858
    stderr: 0.054717487289958684
    samples: 61
  theta_second_moment_run: 2.991216002293921
  underflow_fraction:
    mean: 0.21693266856162097
    stderr: 0.0032253215837218093
    samples: 61
mobilization:
  contacts:
    mean: 520
    stderr: 7.902116955661462
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sliding_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sticking_fraction:
    mean: 0
    stderr: 0
    samples: 61
physics:
  box: 9.22089 x 9.22089 x 9.22089 (Lees-Edwards offset 6.73927e-05)
  contact_stiffness: 271070.3398405091
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 271070 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000109699 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 207 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.01131e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.49"
rheology:
  N1:
    mean: -1.6501465296828421
    stderr: 0.1481913376814625
    samples: 301
  N2:
    mean: -1.9563258702567594
    stderr: 0.14099103690449388
    samples: 301
  eta_s:
    mean: 10.444596157675468
    stderr: 0.11566337565792348
    samples: 301
  eta_s_contact:
    mean: 4.5002934724576455
    stderr: 0.09773892673721714
    samples: 301
  eta_s_kinetic:
    mean: 0.000534549338857039
    stderr: 1.9131737080261427e-05
    samples: 301
  eta_s_lubrication:
    mean: 3.718768135878966
    stderr: 0.03074431693398925
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.2250000000000043
    stderr: 2.4357527360858474e-15
    samples: 301
  max_overlap:
    mean: 0.0005699832924764939
    stderr: 2.4330126538085e-05
    samples: 301
  mean_overlap:
    mean: 9.555642198427328e-05
    stderr: 1.6558700824887192e-06
    samples: 301
  particle_pressure:
    mean: 6.751666832813775
    stderr: 0.1608956578811157
    samples: 301
  shear_stress:
    mean: 10.444596157675468
    stderr: 0.11566337565792348
    samples: 301
  stress_contact:
    xx:
      mean: -7.915611530396747
      stderr: 0.17317711136097666
      samples: 301
    xy:
      mean: 4.5002934724576455
      stderr: 0.09773892673721714
      samples: 301
    xz:
      mean: -0.05247121721119267
      stderr: 0.08276913040225256
      samples: 301
    yy:
      mean: -7.01215798100392
      stderr: 0.19309107726506208
      samples: 301
    yz:
      mean: 0.09684375480085382
      stderr: 0.06687956739214876
      samples: 301
    zz:
      mean: -5.265002482153298
      stderr: 0.13678035352811752
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.0018512091465147731
      stderr: 4.4341944265946604e-05
      samples: 301
    xy:
      mean: 0.000534549338857039
      stderr: 1.9131737080261427e-05
      samples: 301
    xz:
      mean: -7.4993149179894185e-06
      stderr: 2.563100336029536e-05
      samples: 301
    yy:
      mean: -0.0021519732693171894
      stderr: 4.234524161042746e-05
      samples: 301
    yz:
      mean: -2.3316233775964646e-05
      stderr: 1.6948240828883597e-05
      samples: 301
    zz:
      mean: -0.0011389255203895973
      stderr: 2.953649646673207e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5864104031446615
      stderr: 0.040073588566515196
      samples: 301
    xy:
      mean: 3.718768135878966
      stderr: 0.03074431693398925
      samples: 301
    xz:
      mean: 0.0028218523471748285
      stderr: 0.026370383588033817
      samples: 301
    yy:
      mean: 0.1605833412681544
      stderr: 0.042069534835478914
      samples: 301
    yz:
      mean: 0.03837554069515535
      stderr: 0.017598687008954016
      samples: 301
    zz:
      mean: 0.3687406649253696
      stderr: 0.05147796650794166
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
      mean: 1.2250000000000043
      stderr: 2.4357527360858474e-15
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
      mean: -8.50387314268792
      stderr: 0.19860774419949673
      samples: 301
    xy:
      mean: 10.444596157675468
      stderr: 0.11566337565792348
      samples: 301
    xz:
      mean: -0.04965686417893583
      stderr: 0.07862381636787685
      samples: 301
    yy:
      mean: -6.8537266130050805
      stderr: 0.14679302205650666
      samples: 301
    yz:
      mean: 0.13519597926223312
      stderr: 0.05834594907457138
      samples: 301
    zz:
      mean: -4.897400742748322
      stderr: 0.1701111240402981
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0076.h5
  particle_steps_per_second: 3384423.4397322526
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 48.465566712

