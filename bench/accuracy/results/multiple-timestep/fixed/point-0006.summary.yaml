coordination:
  Z:
    mean: 5.272757475083055
    stderr: 0.020053942605976007
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.644872283644683
    stderr: 0.025396304316359895
    samples: 301
  Z_s0_s0:
    mean: 2.927436777227093
    stderr: 0.020057567827950495
    samples: 301
  Z_s0_s1:
    mean: 1.7174355064175886
    stderr: 0.010022556830873068
    samples: 301
  Z_s1:
    mean: 6.9877274755789225
    stderr: 0.03127626727513743
    samples: 301
  Z_s1_s0:
    mean: 4.690905935439084
    stderr: 0.02737504328432494
    samples: 301
  Z_s1_s1:
    mean: 2.296821540139833
    stderr: 0.031177393900707343
    samples: 301
  Z_sliding:
    mean: 5.27269102990033
    stderr: 0.020046411489231787
    samples: 301
  Z_sticking:
    mean: 6.64451827242525e-05
    stderr: 2.951642303248301e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.0628039867109615
    stderr: 0.009426356787815041
    samples: 301
  Z_without_rattlers:
    mean: 4.9413032714031235
    stderr: 0.1575350644967058
    samples: 301
  contacts:
    mean: 1318.189368770764
    stderr: 5.013485651494001
    samples: 301
  rattler_fraction:
    mean: 0.2520332225913622
    stderr: 0.024830496238992108
    samples: 301
coordination_frictional:
  Z:
    mean: 5.272757475083055
    stderr: 0.020053942605976007
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.644872283644683
    stderr: 0.025396304316359895
    samples: 301
  Z_s0_s0:
    mean: 2.927436777227093
    stderr: 0.020057567827950495
    samples: 301
  Z_s0_s1:
    mean: 1.7174355064175886
    stderr: 0.010022556830873068
    samples: 301
  Z_s1:
    mean: 6.9877274755789225
    stderr: 0.03127626727513743
    samples: 301
  Z_s1_s0:
    mean: 4.690905935439084
    stderr: 0.02737504328432494
    samples: 301
  Z_s1_s1:
    mean: 2.296821540139833
    stderr: 0.031177393900707343
    samples: 301
  Z_sliding:
    mean: 5.27269102990033
    stderr: 0.020046411489231787
    samples: 301
  Z_sticking:
    mean: 6.64451827242525e-05
    stderr: 2.951642303248301e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.0628039867109615
    stderr: 0.009426356787815041
    samples: 301
  Z_without_rattlers:
    mean: 5.448226008100475
    stderr: 0.01878017244171697
    samples: 301
  contacts:
    mean: 1318.189368770764
    stderr: 5.013485651494001
    samples: 301
  rattler_fraction:
    mean: 0.03823255813953492
    stderr: 0.0007725760430662668
    samples: 301
force_distribution:
  contacts:
    mean: 1318.4590163934427
    stderr: 6.505674819507893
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
    mean: 6857.816817870226
    stderr: 661.577492850909
    samples: 61
  mean_tangential_force:
    mean: 0.6860721519059435
    stderr: 0.06615079521870029
    samples: 61
  outside_fraction:
    mean: 0.0008394230022332372
    stderr: 9.837659021386245e-05
    samples: 61
  tangential_outside_fraction:
    mean: 8.752552643415828e-05
    stderr: 3.6124882326022e-05
    samples: 61
  theta_second_moment:
    mean: 1.5895635460675335
    stderr: 0.00565600303518342
    samples: 61
  theta_second_moment_run: 2.050629275695812
  underflow_fraction:
    mean: 0.0007518974757990789
    stderr: 8.384845510050028e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1318.4590163934427
    stderr: 6.505674819507893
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
    mean: 6860.721519059435
    stderr: 661.5079521870038
    samples: 61
  mean_tangential_force:
    mean: 0.6860721519059435
    stderr: 0.06615079521870029
    samples: 61
  outside_fraction:
    mean: 8.752552643415828e-05
    stderr: 3.6124882326022e-05
    samples: 61
  tangential_outside_fraction:
    mean: 8.752552643415828e-05
    stderr: 3.6124882326022e-05
    samples: 61
  theta_second_moment:
    mean: 1.5891686652798507
    stderr: 0.005645357049411893
    samples: 61
  theta_second_moment_run: 2.04982783988364
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1514.9016393442623
    stderr: 2.8016100872341667
    samples: 61
  fraction_frictionless:
    mean: 0.1298528676129079
    stderr: 0.0030798228299646507
    samples: 61
  fraction_sliding:
    mean: 0.8701471323870921
    stderr: 0.0030798228299646515
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 6031.670126390102
    stderr: 613.2615704326856
    samples: 61
  mean_tangential_force:
    mean: 0.6031504537267834
    stderr: 0.06131900181107653
    samples: 61
  outside_fraction:
    mean: 0.07453351677563419
    stderr: 0.0017480647284011718
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003592490572355753
    stderr: 9.18091503668845e-05
    samples: 61
  theta_second_moment:
    mean: 1.8275403998938395
    stderr: 0.009601845762251851
    samples: 61
  theta_second_moment_run: 2.3550010616028736
  underflow_fraction:
    mean: 0.07417426771839863
    stderr: 0.00173041090269327
    samples: 61
mobilization:
  contacts:
    mean: 1318.4590163934427
    stderr: 6.505674819507893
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
  box: 8.4576 x 8.4576 x 8.4576 (Lees-Edwards offset 6.1814e-05)
  contact_damping: "damping ratio 0.172814, restitution 0.576255 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 5.0e+07
  contact_time: 4.54652e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact on 5 substeps of 4.26757e-06 (at most 4.54652e-06) per step of 2.13378e-05; drag, lubrication once per step"
  neighbour_list: Verlet list, skin 0.15, built 1260 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00994516 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of the terms on the substeps: contact)"
  substeps: 5
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.635"
rheology:
  N1:
    mean: -9.634410324662177
    stderr: 34.25377392830989
    samples: 301
  N2:
    mean: -218.54823788014028
    stderr: 38.289321208833314
    samples: 301
  eta_s:
    mean: 1149.850799417968
    stderr: 69.2825441518541
    samples: 301
  eta_s_contact:
    mean: 1140.0148494340815
    stderr: 69.33313674693443
    samples: 301
  eta_s_kinetic:
    mean: -0.012093621424690497
    stderr: 0.0009764452654552223
    samples: 301
  eta_s_lubrication:
    mean: 7.260543605311058
    stderr: 0.23794000031921125
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5874999999999917
    stderr: 4.4869129348949825e-15
    samples: 301
  max_overlap:
    mean: 0.0006754382571779804
    stderr: 4.5870369228633073e-05
    samples: 301
  mean_overlap:
    mean: 0.00013604736530712877
    stderr: 9.72392228944622e-06
    samples: 301
  particle_pressure:
    mean: 5837.394723011658
    stderr: 447.071152982194
    samples: 301
  shear_stress:
    mean: 1149.850799417968
    stderr: 69.2825441518541
    samples: 301
  stress_contact:
    xx:
      mean: -5915.818078981777
      stderr: 456.6602012837739
      samples: 301
    xy:
      mean: 1140.0148494340815
      stderr: 69.33313674693443
      samples: 301
    xz:
      mean: -20.470235181765435
      stderr: 20.028239211088923
      samples: 301
    yy:
      mean: -5907.410920431581
      stderr: 437.7996708422378
      samples: 301
    yz:
      mean: -25.561828302678816
      stderr: 15.424827445199723
      samples: 301
    zz:
      mean: -5688.08323772575
      stderr: 447.89217849151544
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.1079164155424342
      stderr: 0.005618442443679592
      samples: 301
    xy:
      mean: -0.012093621424690497
      stderr: 0.0009764452654552223
      samples: 301
    xz:
      mean: 0.0010281345679276895
      stderr: 0.0005840973154660241
      samples: 301
    yy:
      mean: -0.10406903284108726
      stderr: 0.005685754836444397
      samples: 301
    yz:
      mean: 0.00019375283753896892
      stderr: 0.0006237949842274
      samples: 301
    zz:
      mean: -0.10060574200491121
      stderr: 0.0049596857416006595
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7410804574916302
      stderr: 0.38938962592869597
      samples: 301
    xy:
      mean: 7.260543605311058
      stderr: 0.23794000031921125
      samples: 301
    xz:
      mean: -0.2777816182639882
      stderr: 0.2324682656318799
      samples: 301
    yy:
      mean: 0.4823239342696859
      stderr: 0.37853323115080906
      samples: 301
    yz:
      mean: 0.20073152885434903
      stderr: 0.23536561708202872
      samples: 301
    zz:
      mean: -0.3005841822525582
      stderr: 0.37411144489474885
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
      mean: 1.5874999999999917
      stderr: 4.4869129348949825e-15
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
      mean: -5916.667075854814
      stderr: 456.73183913340625
      samples: 301
    xy:
      mean: 1149.850799417968
      stderr: 69.2825441518541
      samples: 301
    xz:
      mean: -20.74698866546149
      stderr: 20.069831313343894
      samples: 301
    yy:
      mean: -5907.032665530151
      stderr: 437.825568046211
      samples: 301
    yz:
      mean: -25.360903020986907
      stderr: 15.35557307059034
      samples: 301
    zz:
      mean: -5688.484427650007
      stderr: 447.8586871082856
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-fixed/point-0006.h5
  particle_steps_per_second: 475973.7802830565
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 344.615621269

