coordination:
  Z:
    mean: 2.7330897009966786
    stderr: 0.04089674215480409
    samples: 301
  Z_frictionless:
    mean: 2.2521063122923572
    stderr: 0.046990367445478326
    samples: 301
  Z_s0:
    mean: 2.385890383602925
    stderr: 0.03759292738506523
    samples: 301
  Z_s0_s0:
    mean: 1.537189332461921
    stderr: 0.031585563644863014
    samples: 301
  Z_s0_s1:
    mean: 0.848701051141005
    stderr: 0.015430462674226944
    samples: 301
  Z_s1:
    mean: 3.6814102246243867
    stderr: 0.07170152241885386
    samples: 301
  Z_s1_s0:
    mean: 2.3180939158030425
    stderr: 0.04214589058781384
    samples: 301
  Z_s1_s1:
    mean: 1.3633163088213416
    stderr: 0.013359152141249806
    samples: 301
  Z_sliding:
    mean: 0.030219269102989926
    stderr: 0.013863264559853459
    samples: 301
  Z_sticking:
    mean: 0.450764119601329
    stderr: 0.11138616644399252
    samples: 301
  Z_within_gap_min:
    mean: 3.8126644518272403
    stderr: 0.037531375831250005
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 683.2724252491695
    stderr: 10.224185538701027
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.7330897009966786
    stderr: 0.04089674215480409
    samples: 301
  Z_frictionless:
    mean: 2.2521063122923572
    stderr: 0.046990367445478326
    samples: 301
  Z_s0:
    mean: 2.385890383602925
    stderr: 0.03759292738506523
    samples: 301
  Z_s0_s0:
    mean: 1.537189332461921
    stderr: 0.031585563644863014
    samples: 301
  Z_s0_s1:
    mean: 0.848701051141005
    stderr: 0.015430462674226944
    samples: 301
  Z_s1:
    mean: 3.6814102246243867
    stderr: 0.07170152241885386
    samples: 301
  Z_s1_s0:
    mean: 2.3180939158030425
    stderr: 0.04214589058781384
    samples: 301
  Z_s1_s1:
    mean: 1.3633163088213416
    stderr: 0.013359152141249806
    samples: 301
  Z_sliding:
    mean: 0.030219269102989926
    stderr: 0.013863264559853459
    samples: 301
  Z_sticking:
    mean: 0.450764119601329
    stderr: 0.11138616644399252
    samples: 301
  Z_within_gap_min:
    mean: 3.8126644518272403
    stderr: 0.037531375831250005
    samples: 301
  Z_without_rattlers:
    mean: 3.2371680824459137
    stderr: 0.03412458936967425
    samples: 301
  contacts:
    mean: 683.2724252491695
    stderr: 10.224185538701027
    samples: 301
  rattler_fraction:
    mean: 0.2572823920265777
    stderr: 0.011207124005069536
    samples: 301
force_distribution:
  contacts:
    mean: 681.9180327868852
    stderr: 7.210055023657411
    samples: 61
  fraction_frictionless:
    mean: 0.8310581632972336
    stderr: 0.033506947692248365
    samples: 61
  fraction_sliding:
    mean: 0.01075411368975115
    stderr: 0.003074746420534444
    samples: 61
  fraction_sticking:
    mean: 0.15818772301301512
    stderr: 0.029524711689350742
    samples: 61
  mean_normal_force:
    mean: 95.23065786928542
    stderr: 10.51942813895563
    samples: 61
  mean_tangential_force:
    mean: 12.975368673005427
    stderr: 2.7945366849138327
    samples: 61
  outside_fraction:
    mean: 0.008696352160339631
    stderr: 0.0007055023491393706
    samples: 61
  tangential_outside_fraction:
    mean: 0.053376746840365634
    stderr: 0.0032164171293397005
    samples: 61
  theta_second_moment:
    mean: 2.2768319357262587
    stderr: 0.02812252174947828
    samples: 61
  theta_second_moment_run: 3.1261669128209353
  underflow_fraction:
    mean: 0.002294589886459372
    stderr: 0.0003020657022351605
    samples: 61
force_distribution_contact:
  contacts:
    mean: 681.9180327868852
    stderr: 7.210055023657411
    samples: 61
  fraction_frictionless:
    mean: 0.8310581632972336
    stderr: 0.033506947692248365
    samples: 61
  fraction_sliding:
    mean: 0.01075411368975115
    stderr: 0.003074746420534444
    samples: 61
  fraction_sticking:
    mean: 0.15818772301301512
    stderr: 0.029524711689350742
    samples: 61
  mean_normal_force:
    mean: 95.15182879848683
    stderr: 10.512654234457706
    samples: 61
  mean_tangential_force:
    mean: 12.975368673005427
    stderr: 2.7945366849138327
    samples: 61
  outside_fraction:
    mean: 0.006522618300887456
    stderr: 0.0006099564169119594
    samples: 61
  tangential_outside_fraction:
    mean: 0.053376746840365634
    stderr: 0.0032164171293397005
    samples: 61
  theta_second_moment:
    mean: 2.2764094188612973
    stderr: 0.02809488287814354
    samples: 61
  theta_second_moment_run: 3.124318894068093
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 953.7213114754098
    stderr: 4.479225503449309
    samples: 61
  fraction_frictionless:
    mean: 0.8760946329926492
    stderr: 0.025981524813592782
    samples: 61
  fraction_sliding:
    mean: 0.008077319755218677
    stderr: 0.002420056355580695
    samples: 61
  fraction_sticking:
    mean: 0.11582804725213243
    stderr: 0.022850531304711385
    samples: 61
  mean_normal_force:
    mean: 69.51185404356907
    stderr: 8.46495750230902
    samples: 61
  mean_tangential_force:
    mean: 9.638377171560329
    stderr: 2.2017208643154564
    samples: 61
  outside_fraction:
    mean: 0.20021391022190196
    stderr: 0.0051913498186399905
    samples: 61
  tangential_outside_fraction:
    mean: 0.05275405637706202
    stderr: 0.003143961040923547
    samples: 61
  theta_second_moment:
    mean: 3.2763277882661512
    stderr: 0.059213077890114645
    samples: 61
  theta_second_moment_run: 4.4140408020894455
  underflow_fraction:
    mean: 0.18158166829909522
    stderr: 0.004378763530979848
    samples: 61
mobilization:
  contacts:
    mean: 681.9180327868852
    stderr: 7.210055023657411
    samples: 61
  frictional_fraction:
    mean: 0.1689418367027663
    stderr: 0.033506947692248365
    samples: 61
  mobilized_fraction:
    mean: 0.01075411368975115
    stderr: 0.003074746420534444
    samples: 61
  sliding_fraction:
    mean: 0.01075411368975115
    stderr: 0.003074746420534444
    samples: 61
  sticking_fraction:
    mean: 0.15818772301301512
    stderr: 0.029524711689350742
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 6.52449e-05)
  contact_stiffness: 579423.9401055896
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 579424 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00013234 d_s (1.3234 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 267 times so far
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
    mean: -2.925241416234628
    stderr: 1.8700117284942224
    samples: 301
  N2:
    mean: -9.42701411541237
    stderr: 1.302033074974184
    samples: 301
  eta_s:
    mean: 30.645698727501156
    stderr: 4.0077297673554995
    samples: 301
  eta_s_contact:
    mean: 23.11103936038406
    stderr: 4.035168273336108
    samples: 301
  eta_s_kinetic:
    mean: 0.0007645206163668419
    stderr: 5.376231568143682e-05
    samples: 301
  eta_s_lubrication:
    mean: 5.183894846500734
    stderr: 0.04929768771071081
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
    mean: 0.0011897219742068998
    stderr: 0.00016417636302522052
    samples: 301
  mean_overlap:
    mean: 0.00016340703234528575
    stderr: 2.891371736942341e-05
    samples: 301
  particle_pressure:
    mean: 36.87746283485364
    stderr: 7.544172073139043
    samples: 301
  shear_stress:
    mean: 30.645698727501156
    stderr: 4.0077297673554995
    samples: 301
  stress_contact:
    xx:
      mean: -41.21927017239571
      stderr: 8.4238156334478
      samples: 301
    xy:
      mean: 23.11103936038406
      stderr: 4.035168273336108
      samples: 301
    xz:
      mean: -0.21364474383250387
      stderr: 0.4247352839339695
      samples: 301
    yy:
      mean: -39.343157416752696
      stderr: 7.262349734979258
      samples: 301
    yz:
      mean: 0.10116483441537935
      stderr: 0.3653855244783398
      samples: 301
    zz:
      mean: -30.060248489584037
      stderr: 6.998319474736771
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.004850201883687746
      stderr: 0.0003310479080825864
      samples: 301
    xy:
      mean: 0.0007645206163668419
      stderr: 5.376231568143682e-05
      samples: 301
    xz:
      mean: 9.638549139005859e-06
      stderr: 4.428979146919751e-05
      samples: 301
    yy:
      mean: -0.004665608487713476
      stderr: 0.00027021054297331665
      samples: 301
    yz:
      mean: 3.43038575362182e-05
      stderr: 6.454829414877498e-05
      samples: 301
    zz:
      mean: -0.003413595075255682
      stderr: 0.0003188263148170114
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7458414432014141
      stderr: 0.07622632513129947
      samples: 301
    xy:
      mean: 5.183894846500734
      stderr: 0.04929768771071081
      samples: 301
    xz:
      mean: -0.014918397102764339
      stderr: 0.03616728959001382
      samples: 301
    yy:
      mean: 0.3031026239941742
      stderr: 0.09683873128125149
      samples: 301
    yz:
      mean: -0.021957172091635384
      stderr: 0.03411315264872882
      samples: 301
    zz:
      mean: 0.44595579882542796
      stderr: 0.07394322146966194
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
      mean: -41.96996181748084
      stderr: 8.457930140671499
      samples: 301
    xy:
      mean: 30.645698727501156
      stderr: 4.0077297673554995
      samples: 301
    xz:
      mean: -0.22855350238612895
      stderr: 0.4229900992577234
      samples: 301
    yy:
      mean: -39.04472040124623
      stderr: 7.282721831566821
      samples: 301
    yz:
      mean: 0.07924196618128036
      stderr: 0.3637996948323253
      samples: 301
    zz:
      mean: -29.617706285833858
      stderr: 6.992161306940344
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0067.h5
  particle_steps_per_second: 2190571.8443223736
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 74.879078002

