coordination:
  Z:
    mean: 4.614524916943521
    stderr: 0.02055388116036656
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.043915545631141
    stderr: 0.019923351334879685
    samples: 301
  Z_s0_s0:
    mean: 2.5386416861826704
    stderr: 0.015130919744365945
    samples: 301
  Z_s0_s1:
    mean: 1.505273859448469
    stderr: 0.008960910450556964
    samples: 301
  Z_s1:
    mean: 6.173054990826596
    stderr: 0.03200443024582328
    samples: 301
  Z_s1_s0:
    mean: 4.111419645956264
    stderr: 0.024475322573909317
    samples: 301
  Z_s1_s1:
    mean: 2.0616353448703317
    stderr: 0.024585589627938578
    samples: 301
  Z_sliding:
    mean: 4.614485049833888
    stderr: 0.02054896138449409
    samples: 301
  Z_sticking:
    mean: 3.9867109634551495e-05
    stderr: 2.294043388921205e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.594006644518275
    stderr: 0.012705834639812612
    samples: 301
  Z_without_rattlers:
    mean: 0.08435771654155479
    stderr: 0.07058562246022357
    samples: 301
  contacts:
    mean: 1153.6312292358805
    stderr: 5.138470290091642
    samples: 301
  rattler_fraction:
    mean: 0.9887375415282392
    stderr: 0.0094593653985408
    samples: 301
coordination_frictional:
  Z:
    mean: 4.614524916943521
    stderr: 0.02055388116036656
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.043915545631141
    stderr: 0.019923351334879685
    samples: 301
  Z_s0_s0:
    mean: 2.5386416861826704
    stderr: 0.015130919744365945
    samples: 301
  Z_s0_s1:
    mean: 1.505273859448469
    stderr: 0.008960910450556964
    samples: 301
  Z_s1:
    mean: 6.173054990826596
    stderr: 0.03200443024582328
    samples: 301
  Z_s1_s0:
    mean: 4.111419645956264
    stderr: 0.024475322573909317
    samples: 301
  Z_s1_s1:
    mean: 2.0616353448703317
    stderr: 0.024585589627938578
    samples: 301
  Z_sliding:
    mean: 4.614485049833888
    stderr: 0.02054896138449409
    samples: 301
  Z_sticking:
    mean: 3.9867109634551495e-05
    stderr: 2.294043388921205e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.594006644518275
    stderr: 0.012705834639812612
    samples: 301
  Z_without_rattlers:
    mean: 4.85316254476873
    stderr: 0.018644527777319477
    samples: 301
  contacts:
    mean: 1153.6312292358805
    stderr: 5.138470290091642
    samples: 301
  rattler_fraction:
    mean: 0.06257142857142861
    stderr: 0.0014354593840067086
    samples: 301
force_distribution:
  contacts:
    mean: 1153.8688524590164
    stderr: 5.845996033428456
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
    mean: 843.3808806779376
    stderr: 37.110122288752834
    samples: 61
  mean_tangential_force:
    mean: 0.08445823225807399
    stderr: 0.003713402902988973
    samples: 61
  outside_fraction:
    mean: 0.0010656130754678273
    stderr: 0.00013983099179565528
    samples: 61
  tangential_outside_fraction:
    mean: 0.00013460127467586342
    stderr: 7.24150234173993e-05
    samples: 61
  theta_second_moment:
    mean: 1.6391548166199161
    stderr: 0.007997631482267965
    samples: 61
  theta_second_moment_run: 1.826441552705602
  underflow_fraction:
    mean: 0.0009469587294135113
    stderr: 0.00011380410047154075
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1153.8688524590164
    stderr: 5.845996033428456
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
    mean: 844.5823225807393
    stderr: 37.134029029889724
    samples: 61
  mean_tangential_force:
    mean: 0.08445823225807399
    stderr: 0.003713402902988973
    samples: 61
  outside_fraction:
    mean: 0.00013460127467586342
    stderr: 7.24150234173993e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.00013460127467586342
    stderr: 7.24150234173993e-05
    samples: 61
  theta_second_moment:
    mean: 1.6390287331317976
    stderr: 0.007998415490923535
    samples: 61
  theta_second_moment_run: 1.8260006954493233
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1397.360655737705
    stderr: 3.2544238732733994
    samples: 61
  fraction_frictionless:
    mean: 0.1744864689449551
    stderr: 0.002731845175470602
    samples: 61
  fraction_sliding:
    mean: 0.8255135310550452
    stderr: 0.0027318451754706013
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 701.5205063313439
    stderr: 32.576556545010874
    samples: 61
  mean_tangential_force:
    mean: 0.07015153050998715
    stderr: 0.0032600695393254554
    samples: 61
  outside_fraction:
    mean: 0.10521475305323856
    stderr: 0.0021037362456919587
    samples: 61
  tangential_outside_fraction:
    mean: 0.0012165821229780896
    stderr: 0.0001837107816640469
    samples: 61
  theta_second_moment:
    mean: 1.9897843332573713
    stderr: 0.014054024514765178
    samples: 61
  theta_second_moment_run: 2.212582789964528
  underflow_fraction:
    mean: 0.10400982150903348
    stderr: 0.0020241216024208947
    samples: 61
mobilization:
  contacts:
    mean: 1153.8688524590164
    stderr: 5.845996033428456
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
  box: 8.52526 x 8.52526 x 8.52526 (Lees-Edwards offset 6.23086e-05)
  contact_damping: "damping ratio 0.407327, restitution 0.24631 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 9.0e+06
  contact_time: 0.000107163 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact, lubrication (touching pairs) on 2 substeps of 1.06689e-05 (at most 1.07163e-05) per step of 2.13378e-05; drag, lubrication (pairs apart) once per step"
  neighbour_list: Verlet list, skin 0.15, built 576 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.70801e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of the terms on the substeps: contact, the touching pairs of the lubrication)"
  substeps: 2
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.62"
rheology:
  N1:
    mean: 5.5161215918564706
    stderr: 5.103849411795844
    samples: 301
  N2:
    mean: -45.604939743743465
    stderr: 5.449170412756459
    samples: 301
  eta_s:
    mean: 190.49949912412086
    stderr: 5.866799337918824
    samples: 301
  eta_s_contact:
    mean: 180.1325001568961
    stderr: 5.908090910779516
    samples: 301
  eta_s_kinetic:
    mean: -0.0013272433141024126
    stderr: 0.0001468743861587054
    samples: 301
  eta_s_lubrication:
    mean: 7.818326210538703
    stderr: 0.10948170565950462
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5500000000000076
    stderr: 4.6151104473205536e-15
    samples: 301
  max_overlap:
    mean: 0.0004920616166233363
    stderr: 1.8931244952049105e-05
    samples: 301
  mean_overlap:
    mean: 9.293419131925329e-05
    stderr: 3.4794752140171405e-06
    samples: 301
  particle_pressure:
    mean: 610.6663554816272
    stderr: 25.467934181673105
    samples: 301
  shear_stress:
    mean: 190.49949912412086
    stderr: 5.866799337918824
    samples: 301
  stress_contact:
    xx:
      mean: -621.0649254475766
      stderr: 26.332582466974028
      samples: 301
    xy:
      mean: 180.1325001568961
      stderr: 5.908090910779516
      samples: 301
    xz:
      mean: 0.618103363869448
      stderr: 1.6337135884439997
      samples: 301
    yy:
      mean: -627.4509250055085
      stderr: 25.787748879297492
      samples: 301
    yz:
      mean: 3.353920165962069
      stderr: 2.324683767275172
      samples: 301
    zz:
      mean: -582.1131059533843
      stderr: 24.75132678246236
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.02474576716751327
      stderr: 0.000656072863814685
      samples: 301
    xy:
      mean: -0.0013272433141024126
      stderr: 0.0001468743861587054
      samples: 301
    xz:
      mean: 2.502218960836764e-05
      stderr: 0.0002048825938951064
      samples: 301
    yy:
      mean: -0.024308572746794904
      stderr: 0.0007486142951010215
      samples: 301
    yz:
      mean: -4.1368267513433424e-05
      stderr: 0.00018382110915460644
      samples: 301
    zz:
      mean: -0.021197203012092727
      stderr: 0.0006234904572471785
      samples: 301
  stress_lubrication:
    xx:
      mean: -1.1009164535598022
      stderr: 0.17078218019149655
      samples: 301
    xy:
      mean: 7.818326210538703
      stderr: 0.10948170565950462
      samples: 301
    xz:
      mean: -0.0162494838520068
      stderr: 0.08575492630192236
      samples: 301
    yy:
      mean: -0.23147568190535833
      stderr: 0.16825861132789519
      samples: 301
    yz:
      mean: 0.10490562967130908
      stderr: 0.08443716977279545
      samples: 301
    zz:
      mean: 0.03253363998013135
      stderr: 0.18555424890960398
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
      mean: 1.5500000000000076
      stderr: 4.6151104473205536e-15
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
      mean: -622.1905876683037
      stderr: 26.329302853340735
      samples: 301
    xy:
      mean: 190.49949912412086
      stderr: 5.866799337918824
      samples: 301
    xz:
      mean: 0.6018789022070492
      stderr: 1.6422707370694307
      samples: 301
    yy:
      mean: -627.7067092601601
      stderr: 25.780455260061103
      samples: 301
    yz:
      mean: 3.458784427365868
      stderr: 1.787253378908857
      samples: 301
    zz:
      mean: -582.1017695164167
      stderr: 24.751081129999772
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-fixed/point-0003.h5
  particle_steps_per_second: 890422.8920559171
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 184.213592736

