coordination:
  Z:
    mean: 3.8293554817275752
    stderr: 0.018547499546772032
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.3677722709365865
    stderr: 0.018382203028419433
    samples: 301
  Z_s0_s0:
    mean: 2.149447197865041
    stderr: 0.015526902288346545
    samples: 301
  Z_s0_s1:
    mean: 1.2183250730715462
    stderr: 0.0069913411720529265
    samples: 301
  Z_s1:
    mean: 5.090097684335793
    stderr: 0.029667330744174925
    samples: 301
  Z_s1_s0:
    mean: 3.327664005553627
    stderr: 0.019095752753517683
    samples: 301
  Z_s1_s1:
    mean: 1.7624336787821682
    stderr: 0.02097608279506466
    samples: 301
  Z_sliding:
    mean: 2.4691694352159463
    stderr: 0.010045279997530562
    samples: 301
  Z_sticking:
    mean: 1.3601860465116273
    stderr: 0.018916042767860318
    samples: 301
  Z_within_gap_min:
    mean: 4.6892757475083
    stderr: 0.012729446071170374
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 957.3388704318937
    stderr: 4.636874886693012
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.8293554817275752
    stderr: 0.018547499546772032
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.3677722709365865
    stderr: 0.018382203028419433
    samples: 301
  Z_s0_s0:
    mean: 2.149447197865041
    stderr: 0.015526902288346545
    samples: 301
  Z_s0_s1:
    mean: 1.2183250730715462
    stderr: 0.0069913411720529265
    samples: 301
  Z_s1:
    mean: 5.090097684335793
    stderr: 0.029667330744174925
    samples: 301
  Z_s1_s0:
    mean: 3.327664005553627
    stderr: 0.019095752753517683
    samples: 301
  Z_s1_s1:
    mean: 1.7624336787821682
    stderr: 0.02097608279506466
    samples: 301
  Z_sliding:
    mean: 2.4691694352159463
    stderr: 0.010045279997530562
    samples: 301
  Z_sticking:
    mean: 1.3601860465116273
    stderr: 0.018916042767860318
    samples: 301
  Z_within_gap_min:
    mean: 4.6892757475083
    stderr: 0.012729446071170374
    samples: 301
  Z_without_rattlers:
    mean: 4.131845458581862
    stderr: 0.015952705662847497
    samples: 301
  contacts:
    mean: 957.3388704318937
    stderr: 4.636874886693012
    samples: 301
  rattler_fraction:
    mean: 0.1001328903654484
    stderr: 0.0020099124328663213
    samples: 301
force_distribution:
  contacts:
    mean: 957.1639344262295
    stderr: 5.084217128398728
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.6459018666156101
    stderr: 0.0040077536667951445
    samples: 61
  fraction_sticking:
    mean: 0.3540981333843899
    stderr: 0.004007753666795144
    samples: 61
  mean_normal_force:
    mean: 490.20072834236396
    stderr: 30.196961671140695
    samples: 61
  mean_tangential_force:
    mean: 74.85231665652684
    stderr: 4.389407611512429
    samples: 61
  outside_fraction:
    mean: 0.0027752194221640743
    stderr: 0.0004583544748124244
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012753037572103285
    stderr: 0.0001867585635049641
    samples: 61
  theta_second_moment:
    mean: 1.9288080290513323
    stderr: 0.021730840472717373
    samples: 61
  theta_second_moment_run: 2.0668353009613294
  underflow_fraction:
    mean: 0.0005293132202246221
    stderr: 0.00010589642970699936
    samples: 61
force_distribution_contact:
  contacts:
    mean: 957.1639344262295
    stderr: 5.084217128398728
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.6459018666156101
    stderr: 0.0040077536667951445
    samples: 61
  fraction_sticking:
    mean: 0.3540981333843899
    stderr: 0.004007753666795144
    samples: 61
  mean_normal_force:
    mean: 490.2454463239024
    stderr: 30.200180007283294
    samples: 61
  mean_tangential_force:
    mean: 74.85231665652684
    stderr: 4.389407611512429
    samples: 61
  outside_fraction:
    mean: 0.00226241520760204
    stderr: 0.0004456891802336035
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012753037572103285
    stderr: 0.0001867585635049641
    samples: 61
  theta_second_moment:
    mean: 1.9285589581675515
    stderr: 0.021603206685070018
    samples: 61
  theta_second_moment_run: 2.0665751633881273
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1171.8360655737704
    stderr: 3.847098682709204
    samples: 61
  fraction_frictionless:
    mean: 0.18331384771692513
    stderr: 0.0024813956686659923
    samples: 61
  fraction_sliding:
    mean: 0.5272237737254194
    stderr: 0.0028975728574917523
    samples: 61
  fraction_sticking:
    mean: 0.28946237855765583
    stderr: 0.003751391447227946
    samples: 61
  mean_normal_force:
    mean: 401.5901192436176
    stderr: 21.598758517506923
    samples: 61
  mean_tangential_force:
    mean: 61.33598026627848
    stderr: 3.7097679642496497
    samples: 61
  outside_fraction:
    mean: 0.12375618330871599
    stderr: 0.0022682322329896213
    samples: 61
  tangential_outside_fraction:
    mean: 0.004075616313615836
    stderr: 0.0004508699749822801
    samples: 61
  theta_second_moment:
    mean: 2.373459372925144
    stderr: 0.03241075771229696
    samples: 61
  theta_second_moment_run: 2.5369151116571116
  underflow_fraction:
    mean: 0.11850523808361264
    stderr: 0.0020041740104400785
    samples: 61
mobilization:
  contacts:
    mean: 957.1639344262295
    stderr: 5.084217128398728
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.6459018666156101
    stderr: 0.0040077536667951445
    samples: 61
  sliding_fraction:
    mean: 0.6459018666156101
    stderr: 0.0040077536667951445
    samples: 61
  sticking_fraction:
    mean: 0.3540981333843899
    stderr: 0.004007753666795144
    samples: 61
physics:
  box: 8.7169 x 8.7169 x 8.7169 (Lees-Edwards offset 4.16207e-05)
  contact_stiffness: 3556754.3241986306
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.55675e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000166704 d_s (1.66704 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 359 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.96257e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.58"
rheology:
  N1:
    mean: -0.04490127331809068
    stderr: 4.223336165837262
    samples: 301
  N2:
    mean: -49.906650035191625
    stderr: 5.507884577635396
    samples: 301
  eta_s:
    mean: 145.66026050007667
    stderr: 6.047522296803673
    samples: 301
  eta_s_contact:
    mean: 136.65046766639966
    stderr: 6.047893747074701
    samples: 301
  eta_s_kinetic:
    mean: 0.00047915304194812305
    stderr: 9.823104985446206e-05
    samples: 301
  eta_s_lubrication:
    mean: 6.5593136806350385
    stderr: 0.051550605890731814
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4499999999999926
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0008913678918800715
    stderr: 4.22025794775018e-05
    samples: 301
  mean_overlap:
    mean: 0.00013605106405761017
    stderr: 6.0481749127504e-06
    samples: 301
  particle_pressure:
    mean: 274.72106332257937
    stderr: 13.495591080831014
    samples: 301
  shear_stress:
    mean: 145.66026050007667
    stderr: 6.047522296803673
    samples: 301
  stress_contact:
    xx:
      mean: -290.5179167990503
      stderr: 14.878124580477909
      samples: 301
    xy:
      mean: 136.65046766639966
      stderr: 6.047893747074701
      samples: 301
    xz:
      mean: 1.112379422564491
      stderr: 2.9088154224902567
      samples: 301
    yy:
      mean: -291.60240838980036
      stderr: 13.827372456724678
      samples: 301
    yz:
      mean: -1.7271578076980065
      stderr: 3.784613568891743
      samples: 301
    zz:
      mean: -241.9587158800752
      stderr: 12.221191367600484
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.010637210842791204
      stderr: 0.0002898889566750454
      samples: 301
    xy:
      mean: 0.00047915304194812305
      stderr: 9.823104985446206e-05
      samples: 301
    xz:
      mean: -1.3689533196617408e-05
      stderr: 8.799466478058797e-05
      samples: 301
    yy:
      mean: -0.010332199655396463
      stderr: 0.0004596906829302676
      samples: 301
    yz:
      mean: 0.00025406480416031844
      stderr: 0.00011956740460054614
      samples: 301
    zz:
      mean: -0.007999498781589178
      stderr: 0.0002110028219155685
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.8579935066290116
      stderr: 0.10569122071197014
      samples: 301
    xy:
      mean: 6.5593136806350385
      stderr: 0.051550605890731814
      samples: 301
    xz:
      mean: -0.021703526833480376
      stderr: 0.05653241929160772
      samples: 301
    yy:
      mean: 0.2710943462519807
      stderr: 0.11440503991146911
      samples: 301
    yz:
      mean: 0.022546727187426268
      stderr: 0.05221500474640535
      samples: 301
    zz:
      mean: 0.5317191708444533
      stderr: 0.10002449617270964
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
      mean: 1.4499999999999926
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
      mean: -291.386547516522
      stderr: 14.937372329306676
      samples: 301
    xy:
      mean: 145.66026050007667
      stderr: 6.047522296803673
      samples: 301
    xz:
      mean: 1.0906622061978135
      stderr: 2.933607140968824
      samples: 301
    yy:
      mean: -291.34164624320374
      stderr: 13.841306075460583
      samples: 301
    yz:
      mean: -1.7043570157064185
      stderr: 3.7841375758958553
      samples: 301
    zz:
      mean: -241.43499620801208
      stderr: 12.258531555113795
      samples: 301
run:
  dt: 1.70465794745319e-05
  events: 301
  final_strain: 7.000004774716942
  output: results/point-0021.h5
  particle_steps_per_second: 2022374.0668931238
  particles: 500
  seed: 1
  status: complete
  steps: 405294
  wall_seconds: 100.202530935

