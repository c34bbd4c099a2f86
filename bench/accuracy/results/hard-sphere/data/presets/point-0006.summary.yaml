coordination:
  Z:
    mean: 3.2389102990033254
    stderr: 0.09741335203714234
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.774930559337726
    stderr: 0.0837386117049798
    samples: 301
  Z_s0_s0:
    mean: 1.6916834595065635
    stderr: 0.05686261406663133
    samples: 301
  Z_s0_s1:
    mean: 1.0832470998311634
    stderr: 0.04155274578222781
    samples: 301
  Z_s1:
    mean: 4.506198244657117
    stderr: 0.13869557188726583
    samples: 301
  Z_s1_s0:
    mean: 2.958719690583629
    stderr: 0.11349481310668241
    samples: 301
  Z_s1_s1:
    mean: 1.5474785540734861
    stderr: 0.06371799615289443
    samples: 301
  Z_sliding:
    mean: 0.018378737541528196
    stderr: 0.0005339103861225609
    samples: 301
  Z_sticking:
    mean: 3.2205315614617924
    stderr: 0.0974364592974794
    samples: 301
  Z_within_gap_min:
    mean: 4.075694352159468
    stderr: 0.038802576144892846
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 809.7275747508305
    stderr: 24.35333800928559
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.2389102990033254
    stderr: 0.09741335203714234
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.774930559337726
    stderr: 0.0837386117049798
    samples: 301
  Z_s0_s0:
    mean: 1.6916834595065635
    stderr: 0.05686261406663133
    samples: 301
  Z_s0_s1:
    mean: 1.0832470998311634
    stderr: 0.04155274578222781
    samples: 301
  Z_s1:
    mean: 4.506198244657117
    stderr: 0.13869557188726583
    samples: 301
  Z_s1_s0:
    mean: 2.958719690583629
    stderr: 0.11349481310668241
    samples: 301
  Z_s1_s1:
    mean: 1.5474785540734861
    stderr: 0.06371799615289443
    samples: 301
  Z_sliding:
    mean: 0.018378737541528196
    stderr: 0.0005339103861225609
    samples: 301
  Z_sticking:
    mean: 3.2205315614617924
    stderr: 0.0974364592974794
    samples: 301
  Z_within_gap_min:
    mean: 4.075694352159468
    stderr: 0.038802576144892846
    samples: 301
  Z_without_rattlers:
    mean: 3.7556117918213445
    stderr: 0.0714153773773404
    samples: 301
  contacts:
    mean: 809.7275747508305
    stderr: 24.35333800928559
    samples: 301
  rattler_fraction:
    mean: 0.16404651162790704
    stderr: 0.01267518528245733
    samples: 301
force_distribution:
  contacts:
    mean: 810.4262295081967
    stderr: 23.084535181532697
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.005901653468031501
    stderr: 0.00037103469866699325
    samples: 61
  fraction_sticking:
    mean: 0.9940983465319685
    stderr: 0.0003710346986669935
    samples: 61
  mean_normal_force:
    mean: 2353.913873860999
    stderr: 598.4494961806164
    samples: 61
  mean_tangential_force:
    mean: 931.0640982147345
    stderr: 235.64036876492239
    samples: 61
  outside_fraction:
    mean: 0.005915344329710756
    stderr: 0.00044518965617957213
    samples: 61
  tangential_outside_fraction:
    mean: 0.000307134174470409
    stderr: 9.180384191539923e-05
    samples: 61
  theta_second_moment:
    mean: 1.6914519989331085
    stderr: 0.01038638206924645
    samples: 61
  theta_second_moment_run: 2.84196876444831
  underflow_fraction:
    mean: 0.005530566505510727
    stderr: 0.00038884370629106826
    samples: 61
force_distribution_contact:
  contacts:
    mean: 810.4262295081967
    stderr: 23.084535181532697
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.005901653468031501
    stderr: 0.00037103469866699325
    samples: 61
  fraction_sticking:
    mean: 0.9940983465319685
    stderr: 0.0003710346986669935
    samples: 61
  mean_normal_force:
    mean: 2354.1251908042186
    stderr: 599.1193906236055
    samples: 61
  mean_tangential_force:
    mean: 931.0640982147345
    stderr: 235.64036876492239
    samples: 61
  outside_fraction:
    mean: 0.0003636249950091256
    stderr: 0.00010689607356936296
    samples: 61
  tangential_outside_fraction:
    mean: 0.000307134174470409
    stderr: 9.180384191539923e-05
    samples: 61
  theta_second_moment:
    mean: 1.6900859388898803
    stderr: 0.010417413798267133
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1020.2950819672132
    stderr: 9.944059336712765
    samples: 61
  fraction_frictionless:
    mean: 0.20715105258558428
    stderr: 0.015086990821291535
    samples: 61
  fraction_sliding:
    mean: 0.0046395963410608265
    stderr: 0.00028253605823821574
    samples: 61
  fraction_sticking:
    mean: 0.7882093510733548
    stderr: 0.0152704299642466
    samples: 61
  mean_normal_force:
    mean: 1966.3363149426818
    stderr: 537.3886733373598
    samples: 61
  mean_tangential_force:
    mean: 777.9702217304571
    stderr: 211.6938408490589
    samples: 61
  outside_fraction:
    mean: 0.11800261959342077
    stderr: 0.009413451317428085
    samples: 61
  tangential_outside_fraction:
    mean: 0.001759185203847449
    stderr: 0.00027243138831655513
    samples: 61
  theta_second_moment:
    mean: 2.1522164720442616
    stderr: 0.0557969293673656
    samples: 61
  theta_second_moment_run: 3.581018907418613
  underflow_fraction:
    mean: 0.1159547067784056
    stderr: 0.009034046088918397
    samples: 61
mobilization:
  contacts:
    mean: 810.4262295081967
    stderr: 23.084535181532697
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.005901653468031501
    stderr: 0.00037103469866699325
    samples: 61
  sliding_fraction:
    mean: 0.005901653468031501
    stderr: 0.00037103469866699325
    samples: 61
  sticking_fraction:
    mean: 0.9940983465319685
    stderr: 0.0003710346986669935
    samples: 61
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 0.000152463)
  contact_stiffness: 1613107.973345828
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.61311e+06 holds the mean overlap at 0.001 d_s (within 25%), set from 100000 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000449348 d_s (0.449348 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.00101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.44444e-05 (viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 821 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.84329e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.22222e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.22222e-05 (viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: 1.2411007861682442
    stderr: 16.180191066040646
    samples: 301
  N2:
    mean: -178.7279820678217
    stderr: 46.92137811800827
    samples: 301
  eta_s:
    mean: 517.372893680895
    stderr: 148.76788805961309
    samples: 301
  eta_s_contact:
    mean: 512.6517521860314
    stderr: 148.70500967876677
    samples: 301
  eta_s_kinetic:
    mean: -0.008910672788652015
    stderr: 0.0022183955576649543
    samples: 301
  eta_s_lubrication:
    mean: 2.3550521676522735
    stderr: 0.13433218694961052
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3750000000000002
    stderr: 0
    samples: 301
  max_overlap:
    mean: 0.007674744943871756
    stderr: 0.0020362963790046154
    samples: 301
  mean_overlap:
    mean: 0.001473660747764733
    stderr: 0.00041085679761584417
    samples: 301
  particle_pressure:
    mean: 1158.3128735097036
    stderr: 362.9278130268673
    samples: 301
  shear_stress:
    mean: 517.372893680895
    stderr: 148.76788805961309
    samples: 301
  stress_contact:
    xx:
      mean: -1216.2642182101574
      stderr: 381.19825747050527
      samples: 301
    xy:
      mean: 512.6517521860314
      stderr: 148.70500967876677
      samples: 301
    xz:
      mean: 2.6571084817295563
      stderr: 5.742682337552329
      samples: 301
    yy:
      mean: -1218.4009322522415
      stderr: 376.532262094653
      samples: 301
    yz:
      mean: 3.289539382391462
      stderr: 5.218151939420842
      samples: 301
    zz:
      mean: -1039.8713129078321
      stderr: 330.8854037030524
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.06336098440865731
      stderr: 0.013072311206204047
      samples: 301
    xy:
      mean: -0.008910672788652015
      stderr: 0.0022183955576649543
      samples: 301
    xz:
      mean: -0.00024221066544427263
      stderr: 0.0005185440588080314
      samples: 301
    yy:
      mean: -0.06075199140549385
      stderr: 0.012714384998492518
      samples: 301
    yz:
      mean: 6.744625314125873e-05
      stderr: 0.00039886011536539314
      samples: 301
    zz:
      mean: -0.057968761825987536
      stderr: 0.012861632176611265
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7338878136329036
      stderr: 0.2365231618709892
      samples: 301
    xy:
      mean: 2.3550521676522735
      stderr: 0.13433218694961052
      samples: 301
    xz:
      mean: 0.032149340744479095
      stderr: 0.10522416315380766
      samples: 301
    yy:
      mean: 0.159116449280763
      stderr: 0.24349516619132364
      samples: 301
    yz:
      mean: -0.06371460736192622
      stderr: 0.12485751442923233
      samples: 301
    zz:
      mean: 0.35469594311347924
      stderr: 0.25210782431622547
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
      mean: 1.3750000000000002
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
  stress_total:
    xx:
      mean: -1217.0614670081989
      stderr: 381.3775505511978
      samples: 301
    xy:
      mean: 517.372893680895
      stderr: 148.76788805961309
      samples: 301
    xz:
      mean: 2.6890156118085917
      stderr: 5.714342064882721
      samples: 301
    yy:
      mean: -1218.302567794367
      stderr: 376.6671214236261
      samples: 301
    yz:
      mean: 3.225892221282675
      stderr: 5.207619535843508
      samples: 301
    zz:
      mean: -1039.5745857265442
      stderr: 330.8988115518365
      samples: 301
run:
  dt: 2.222222222222222e-05
  events: 301
  final_strain: 7.000017183596626
  output: /work/runs/hs-work/presets/point-0006.h5
  particle_steps_per_second: 4278028.938890865
  particles: 500
  seed: 1
  status: complete
  steps: 316925
  wall_seconds: 37.04100703

