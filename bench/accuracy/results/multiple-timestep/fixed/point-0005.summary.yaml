coordination:
  Z:
    mean: 5.319774086378735
    stderr: 0.015833256453193226
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.693326434653157
    stderr: 0.014791099788900551
    samples: 301
  Z_s0_s0:
    mean: 2.9888713396147644
    stderr: 0.01012283515837889
    samples: 301
  Z_s0_s1:
    mean: 1.7044550950383972
    stderr: 0.010344605039099179
    samples: 301
  Z_s1:
    mean: 7.030817672435175
    stderr: 0.02969694829673001
    samples: 301
  Z_s1_s0:
    mean: 4.655451976000396
    stderr: 0.028254667494853006
    samples: 301
  Z_s1_s1:
    mean: 2.375365696434769
    stderr: 0.019374239595858034
    samples: 301
  Z_sliding:
    mean: 5.319720930232557
    stderr: 0.015825391548160518
    samples: 301
  Z_sticking:
    mean: 5.3156146179401995e-05
    stderr: 2.6444848826754043e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.081607973421922
    stderr: 0.011602155939350758
    samples: 301
  Z_without_rattlers:
    mean: 5.144153355492868
    stderr: 0.09058939050340158
    samples: 301
  contacts:
    mean: 1329.9435215946844
    stderr: 3.9583141132983055
    samples: 301
  rattler_fraction:
    mean: 0.22045182724252485
    stderr: 0.015144658615750803
    samples: 301
coordination_frictional:
  Z:
    mean: 5.319774086378735
    stderr: 0.015833256453193226
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.693326434653157
    stderr: 0.014791099788900551
    samples: 301
  Z_s0_s0:
    mean: 2.9888713396147644
    stderr: 0.01012283515837889
    samples: 301
  Z_s0_s1:
    mean: 1.7044550950383972
    stderr: 0.010344605039099179
    samples: 301
  Z_s1:
    mean: 7.030817672435175
    stderr: 0.02969694829673001
    samples: 301
  Z_s1_s0:
    mean: 4.655451976000396
    stderr: 0.028254667494853006
    samples: 301
  Z_s1_s1:
    mean: 2.375365696434769
    stderr: 0.019374239595858034
    samples: 301
  Z_sliding:
    mean: 5.319720930232557
    stderr: 0.015825391548160518
    samples: 301
  Z_sticking:
    mean: 5.3156146179401995e-05
    stderr: 2.6444848826754043e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.081607973421922
    stderr: 0.011602155939350758
    samples: 301
  Z_without_rattlers:
    mean: 5.480039496448267
    stderr: 0.014059513121367875
    samples: 301
  contacts:
    mean: 1329.9435215946844
    stderr: 3.9583141132983055
    samples: 301
  rattler_fraction:
    mean: 0.034478405315614656
    stderr: 0.000858799863040335
    samples: 301
force_distribution:
  contacts:
    mean: 1328.2622950819673
    stderr: 5.485395495071124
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
    mean: 7070.168756438867
    stderr: 476.61575437845363
    samples: 61
  mean_tangential_force:
    mean: 0.7071341306823364
    stderr: 0.047654880539610395
    samples: 61
  outside_fraction:
    mean: 0.0006993296797789283
    stderr: 9.444436958094277e-05
    samples: 61
  tangential_outside_fraction:
    mean: 8.791631425635765e-05
    stderr: 5.494290618478827e-05
    samples: 61
  theta_second_moment:
    mean: 1.5963219510770712
    stderr: 0.005658635316402402
    samples: 61
  theta_second_moment_run: 2.014972093095825
  underflow_fraction:
    mean: 0.0006114133655225708
    stderr: 8.416442475315419e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1328.2622950819673
    stderr: 5.485395495071124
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
    mean: 7071.341306823359
    stderr: 476.5488053961035
    samples: 61
  mean_tangential_force:
    mean: 0.7071341306823364
    stderr: 0.047654880539610395
    samples: 61
  outside_fraction:
    mean: 8.791631425635765e-05
    stderr: 5.494290618478827e-05
    samples: 61
  tangential_outside_fraction:
    mean: 8.791631425635765e-05
    stderr: 5.494290618478827e-05
    samples: 61
  theta_second_moment:
    mean: 1.5961359859274789
    stderr: 0.005650993107816352
    samples: 61
  theta_second_moment_run: 2.0145656204827134
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1518.5573770491803
    stderr: 3.021826302466006
    samples: 61
  fraction_frictionless:
    mean: 0.12547448949623655
    stderr: 0.0023042428474512114
    samples: 61
  fraction_sliding:
    mean: 0.8745255105037633
    stderr: 0.002304242847451211
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 6237.619896613826
    stderr: 433.9983805365819
    samples: 61
  mean_tangential_force:
    mean: 0.6237187407447631
    stderr: 0.043389998919782964
    samples: 61
  outside_fraction:
    mean: 0.07333921654514709
    stderr: 0.0015187415096043972
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003034313182721074
    stderr: 6.817377956326904e-05
    samples: 61
  theta_second_moment:
    mean: 1.8263607959285586
    stderr: 0.009089061082075238
    samples: 61
  theta_second_moment_run: 2.303354247479991
  underflow_fraction:
    mean: 0.073035785226875
    stderr: 0.001508646048711535
    samples: 61
mobilization:
  contacts:
    mean: 1328.2622950819673
    stderr: 5.485395495071124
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
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact, lubrication (touching pairs) on 5 substeps of 4.26757e-06 (at most 4.54652e-06) per step of 2.13378e-05; drag, lubrication (pairs apart) once per step"
  neighbour_list: Verlet list, skin 0.15, built 1321 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00994516 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of the terms on the substeps: contact, the touching pairs of the lubrication)"
  substeps: 5
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.635"
rheology:
  N1:
    mean: 22.45426404341419
    stderr: 42.00693460410072
    samples: 301
  N2:
    mean: -170.84261270909684
    stderr: 77.35583114604725
    samples: 301
  eta_s:
    mean: 1245.7487947167112
    stderr: 98.28676608272384
    samples: 301
  eta_s_contact:
    mean: 1235.0909249417618
    stderr: 98.17697448638127
    samples: 301
  eta_s_kinetic:
    mean: -0.013059363305160955
    stderr: 0.0012184252862986176
    samples: 301
  eta_s_lubrication:
    mean: 8.083429138253566
    stderr: 0.2548327530973209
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
    mean: 0.0007301397958428352
    stderr: 5.9479277988358675e-05
    samples: 301
  mean_overlap:
    mean: 0.00014660215341319362
    stderr: 1.174451537624987e-05
    samples: 301
  particle_pressure:
    mean: 6334.815192576332
    stderr: 536.0940266680052
    samples: 301
  shear_stress:
    mean: 1245.7487947167112
    stderr: 98.28676608272384
    samples: 301
  stress_contact:
    xx:
      mean: -6375.277665697064
      stderr: 545.3839329105731
      samples: 301
    xy:
      mean: 1235.0909249417618
      stderr: 98.17697448638127
      samples: 301
    xz:
      mean: -13.357461625594325
      stderr: 38.31736858644478
      samples: 301
    yy:
      mean: -6398.957101081788
      stderr: 546.2272961944486
      samples: 301
    yz:
      mean: 5.126966726441099
      stderr: 20.541525243363317
      samples: 301
    zz:
      mean: -6227.896542808157
      stderr: 518.0084565675077
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.11665435037480151
      stderr: 0.006155463058691179
      samples: 301
    xy:
      mean: -0.013059363305160955
      stderr: 0.0012184252862986176
      samples: 301
    xz:
      mean: 0.0008519762015100377
      stderr: 0.0005701402749089676
      samples: 301
    yy:
      mean: -0.11295862948768355
      stderr: 0.005277785397469402
      samples: 301
    yz:
      mean: 8.025678307510338e-05
      stderr: 0.0005829325431481354
      samples: 301
    zz:
      mean: -0.10630811948205587
      stderr: 0.007347744966785155
      samples: 301
  stress_lubrication:
    xx:
      mean: -1.398900736309384
      stderr: 0.40363000457860554
      samples: 301
    xy:
      mean: 8.083429138253566
      stderr: 0.2548327530973209
      samples: 301
    xz:
      mean: 0.07775988182637583
      stderr: 0.2431177540228741
      samples: 301
    yy:
      mean: -0.1774251158873921
      stderr: 0.39416514390453594
      samples: 301
    yz:
      mean: 0.18286427176711637
      stderr: 0.23939981708306793
      samples: 301
    zz:
      mean: -0.40202119043369855
      stderr: 0.43811571071693756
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
      mean: -6376.793220783747
      stderr: 545.342941899232
      samples: 301
    xy:
      mean: 1245.7487947167112
      stderr: 98.28676608272384
      samples: 301
    xz:
      mean: -13.27884976756644
      stderr: 38.30879367968622
      samples: 301
    yy:
      mean: -6399.2474848271595
      stderr: 546.3396109456011
      samples: 301
    yz:
      mean: 5.309911254991302
      stderr: 20.62115940003
      samples: 301
    zz:
      mean: -6228.40487211807
      stderr: 518.252377248925
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-fixed/point-0005.h5
  particle_steps_per_second: 396764.5406788172
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 413.413960127

