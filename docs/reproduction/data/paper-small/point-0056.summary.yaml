coordination:
  Z:
    mean: 2.7100863787375427
    stderr: 0.02319613821049459
    samples: 301
  Z_frictionless:
    mean: 2.7100863787375427
    stderr: 0.023196138210494592
    samples: 301
  Z_s0:
    mean: 2.3724924205290185
    stderr: 0.021576572458175285
    samples: 301
  Z_s0_s0:
    mean: 1.5334676760525032
    stderr: 0.026938923632100598
    samples: 301
  Z_s0_s1:
    mean: 0.8390247444765175
    stderr: 0.008760768078936696
    samples: 301
  Z_s1:
    mean: 3.632171369068281
    stderr: 0.040640536917542706
    samples: 301
  Z_s1_s0:
    mean: 2.291664600585113
    stderr: 0.023928665051424134
    samples: 301
  Z_s1_s1:
    mean: 1.3405067684831664
    stderr: 0.0474837219035487
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.812863787375416
    stderr: 0.016950518151456574
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 677.5215946843854
    stderr: 5.7990345526236515
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.7100863787375427
    stderr: 0.02319613821049459
    samples: 301
  Z_frictionless:
    mean: 2.7100863787375427
    stderr: 0.023196138210494592
    samples: 301
  Z_s0:
    mean: 2.3724924205290185
    stderr: 0.021576572458175285
    samples: 301
  Z_s0_s0:
    mean: 1.5334676760525032
    stderr: 0.026938923632100598
    samples: 301
  Z_s0_s1:
    mean: 0.8390247444765175
    stderr: 0.008760768078936696
    samples: 301
  Z_s1:
    mean: 3.632171369068281
    stderr: 0.040640536917542706
    samples: 301
  Z_s1_s0:
    mean: 2.291664600585113
    stderr: 0.023928665051424134
    samples: 301
  Z_s1_s1:
    mean: 1.3405067684831664
    stderr: 0.0474837219035487
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.812863787375416
    stderr: 0.016950518151456574
    samples: 301
  Z_without_rattlers:
    mean: 3.213421176694082
    stderr: 0.02063270842958384
    samples: 301
  contacts:
    mean: 677.5215946843854
    stderr: 5.7990345526236515
    samples: 301
  rattler_fraction:
    mean: 0.2623322259136214
    stderr: 0.005624721742232254
    samples: 301
force_distribution:
  contacts:
    mean: 677.7213114754098
    stderr: 4.871095342433474
    samples: 61
  fraction_frictionless:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 46.78328343278968
    stderr: 0.9714503138013513
    samples: 61
  mean_tangential_force:
    mean: 0
    stderr: 0
    samples: 61
  outside_fraction:
    mean: 0.0027093720579805256
    stderr: 0.0003397510301381593
    samples: 61
  theta_second_moment:
    mean: 1.7895520385415984
    stderr: 0.01762033060787856
    samples: 61
  theta_second_moment_run: 1.8230827942297112
  underflow_fraction:
    mean: 0.0014065593367722394
    stderr: 0.00021467022827697675
    samples: 61
force_distribution_contact:
  contacts:
    mean: 677.7213114754098
    stderr: 4.871095342433474
    samples: 61
  fraction_frictionless:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 46.757049344167385
    stderr: 0.9733485045685143
    samples: 61
  mean_tangential_force:
    mean: 0
    stderr: 0
    samples: 61
  outside_fraction:
    mean: 0.0012578991797755445
    stderr: 0.00025400639772480007
    samples: 61
  theta_second_moment:
    mean: 1.7880071017360408
    stderr: 0.017662422543378076
    samples: 61
  theta_second_moment_run: 1.822046717051939
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 952.9344262295082
    stderr: 3.644878570503423
    samples: 61
  fraction_frictionless:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 33.30275639367999
    stderr: 0.8015269446196948
    samples: 61
  mean_tangential_force:
    mean: 0
    stderr: 0
    samples: 61
  outside_fraction:
    mean: 0.19471814530881634
    stderr: 0.0028327737943243197
    samples: 61
  theta_second_moment:
    mean: 2.6384710694523914
    stderr: 0.03283176945493117
    samples: 61
  theta_second_moment_run: 2.6736901911080664
  underflow_fraction:
    mean: 0.18836443779242742
    stderr: 0.0025905907094146666
    samples: 61
mobilization:
  contacts:
    mean: 677.7213114754098
    stderr: 4.871095342433474
    samples: 61
  frictional_fraction:
    mean: 0
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0
    stderr: 0
    samples: 61
  sliding_fraction:
    mean: 0
    stderr: 0
    samples: 61
  sticking_fraction:
    mean: 0
    stderr: 0
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 6.52449e-05)
  contact_stiffness: 421953.93475293065
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 421954 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000112793 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 234 times so far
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
    mean: -2.9336581094451173
    stderr: 0.4697903157398127
    samples: 301
  N2:
    mean: -3.085023383342236
    stderr: 0.305289557003555
    samples: 301
  eta_s:
    mean: 17.572143894348958
    stderr: 0.30381505829289346
    samples: 301
  eta_s_contact:
    mean: 9.973253769924876
    stderr: 0.29432099650982124
    samples: 301
  eta_s_kinetic:
    mean: 0.0004956927561264914
    stderr: 2.9759231980010695e-05
    samples: 301
  eta_s_lubrication:
    mean: 5.248394431667932
    stderr: 0.03318234093663462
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
    mean: 0.0006671977546781645
    stderr: 2.415817807868264e-05
    samples: 301
  mean_overlap:
    mean: 0.0001109573533535896
    stderr: 2.448581799943036e-06
    samples: 301
  particle_pressure:
    mean: 17.46917251545981
    stderr: 0.5273763818665731
    samples: 301
  shear_stress:
    mean: 17.572143894348958
    stderr: 0.30381505829289346
    samples: 301
  stress_contact:
    xx:
      mean: -19.770097019182014
      stderr: 0.6096055453095648
      samples: 301
    xy:
      mean: 9.973253769924876
      stderr: 0.29432099650982124
      samples: 301
    xz:
      mean: 0.05903517109292655
      stderr: 0.21060369035827337
      samples: 301
    yy:
      mean: -17.759456173827072
      stderr: 0.5385600799086281
      samples: 301
    yz:
      mean: 0.08905348684333934
      stderr: 0.13186449588829968
      samples: 301
    zz:
      mean: -14.880000745896998
      stderr: 0.4521700130800262
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.002916714257696265
      stderr: 5.715984247423144e-05
      samples: 301
    xy:
      mean: 0.0004956927561264914
      stderr: 2.9759231980010695e-05
      samples: 301
    xz:
      mean: 2.464031943797663e-05
      stderr: 2.6752892118880065e-05
      samples: 301
    yy:
      mean: -0.0031322548780835326
      stderr: 8.452343101376381e-05
      samples: 301
    yz:
      mean: -4.679230700819137e-05
      stderr: 3.311745072727325e-05
      samples: 301
    zz:
      mean: -0.0020281453745719545
      stderr: 5.7290305739507085e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6802719827642641
      stderr: 0.07385502179328537
      samples: 301
    xy:
      mean: 5.248394431667932
      stderr: 0.03318234093663462
      samples: 301
    xz:
      mean: -0.02843069401737271
      stderr: 0.04259750334980717
      samples: 301
    yy:
      mean: 0.24296082194630161
      stderr: 0.08036032989744239
      samples: 301
    yz:
      mean: 0.010152757900555084
      stderr: 0.03825304911981611
      samples: 301
    zz:
      mean: 0.4474246678549431
      stderr: 0.06516222707291551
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
      mean: -20.45328571620398
      stderr: 0.7581127032914552
      samples: 301
    xy:
      mean: 17.572143894348958
      stderr: 0.30381505829289346
      samples: 301
    xz:
      mean: 0.030629117394991683
      stderr: 0.3394422046220807
      samples: 301
    yy:
      mean: -17.51962760675886
      stderr: 0.5636911365546211
      samples: 301
    yz:
      mean: 0.09915945243688636
      stderr: 0.1538898298999738
      samples: 301
    zz:
      mean: -14.434604223416626
      stderr: 0.46442126146053014
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0056.h5
  particle_steps_per_second: 1557220.4148426692
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 105.333836133

