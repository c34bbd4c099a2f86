coordination:
  Z:
    mean: 2.7043960396039615
    stderr: 0.017002937390749106
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.3307093004382415
    stderr: 0.01900259551515717
    samples: 101
  Z_s0_s0:
    mean: 1.429854460855922
    stderr: 0.016486214928186783
    samples: 101
  Z_s0_s1:
    mean: 0.9008548395823194
    stderr: 0.005922563871938689
    samples: 101
  Z_s1:
    mean: 3.7250628047879424
    stderr: 0.02318760103709701
    samples: 101
  Z_s1_s0:
    mean: 2.460543815575588
    stderr: 0.016176555053205647
    samples: 101
  Z_s1_s1:
    mean: 1.2645189892123543
    stderr: 0.01629524984143133
    samples: 101
  Z_sliding:
    mean: 0.0318811881188119
    stderr: 0.0016762446415788251
    samples: 101
  Z_sticking:
    mean: 2.6725148514851482
    stderr: 0.016534179990562007
    samples: 101
  Z_within_gap_min:
    mean: 3.376316831683168
    stderr: 0.014068531537102098
    samples: 101
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 101
  contacts:
    mean: 676.0990099009902
    stderr: 4.250734347687277
    samples: 101
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 101
coordination_frictional:
  Z:
    mean: 2.7043960396039615
    stderr: 0.017002937390749106
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.3307093004382415
    stderr: 0.01900259551515717
    samples: 101
  Z_s0_s0:
    mean: 1.429854460855922
    stderr: 0.016486214928186783
    samples: 101
  Z_s0_s1:
    mean: 0.9008548395823194
    stderr: 0.005922563871938689
    samples: 101
  Z_s1:
    mean: 3.7250628047879424
    stderr: 0.02318760103709701
    samples: 101
  Z_s1_s0:
    mean: 2.460543815575588
    stderr: 0.016176555053205647
    samples: 101
  Z_s1_s1:
    mean: 1.2645189892123543
    stderr: 0.01629524984143133
    samples: 101
  Z_sliding:
    mean: 0.0318811881188119
    stderr: 0.0016762446415788251
    samples: 101
  Z_sticking:
    mean: 2.6725148514851482
    stderr: 0.016534179990562007
    samples: 101
  Z_within_gap_min:
    mean: 3.376316831683168
    stderr: 0.014068531537102098
    samples: 101
  Z_without_rattlers:
    mean: 3.226883822309794
    stderr: 0.014359027134664538
    samples: 101
  contacts:
    mean: 676.0990099009902
    stderr: 4.250734347687277
    samples: 101
  rattler_fraction:
    mean: 0.2251089108910891
    stderr: 0.0030817189614473386
    samples: 101
force_distribution:
  contacts:
    mean: 674.7619047619048
    stderr: 3.976062159321026
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.011903282050840323
    stderr: 0.0012001795774830375
    samples: 21
  fraction_sticking:
    mean: 0.9880967179491597
    stderr: 0.0012001795774830312
    samples: 21
  mean_normal_force:
    mean: 335.86367787009095
    stderr: 12.826230618074572
    samples: 21
  mean_tangential_force:
    mean: 146.96126890523618
    stderr: 5.309027372691444
    samples: 21
  outside_fraction:
    mean: 0.002343089524134801
    stderr: 0.0005511286633925903
    samples: 21
  tangential_outside_fraction:
    mean: 0.0004949763850120326
    stderr: 0.00018792538621237344
    samples: 21
  theta_second_moment:
    mean: 1.8200866155118003
    stderr: 0.021986441784966653
    samples: 21
  theta_second_moment_run: 1.8756479658682923
  underflow_fraction:
    mean: 0.000982922163409375
    stderr: 0.0003059716312648349
    samples: 21
force_distribution_contact:
  contacts:
    mean: 674.7619047619048
    stderr: 3.976062159321026
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.011903282050840323
    stderr: 0.0012001795774830375
    samples: 21
  fraction_sticking:
    mean: 0.9880967179491597
    stderr: 0.0012001795774830312
    samples: 21
  mean_normal_force:
    mean: 335.8265166513088
    stderr: 12.86274446224841
    samples: 21
  mean_tangential_force:
    mean: 146.96126890523618
    stderr: 5.309027372691444
    samples: 21
  outside_fraction:
    mean: 0.001290139349520944
    stderr: 0.0003941024536858349
    samples: 21
  tangential_outside_fraction:
    mean: 0.0004949763850120326
    stderr: 0.00018792538621237344
    samples: 21
  theta_second_moment:
    mean: 1.819302198589773
    stderr: 0.02137832908937374
    samples: 21
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 21
force_distribution_within_gap_min:
  contacts:
    mean: 845.1428571428571
    stderr: 6.314256423655398
    samples: 21
  fraction_frictionless:
    mean: 0.20157885824654204
    stderr: 0.0033565970326129694
    samples: 21
  fraction_sliding:
    mean: 0.00951307926816681
    stderr: 0.0009648595415689736
    samples: 21
  fraction_sticking:
    mean: 0.7889080624852912
    stderr: 0.0032917760280947
    samples: 21
  mean_normal_force:
    mean: 268.7327093369961
    stderr: 11.04691297118724
    samples: 21
  mean_tangential_force:
    mean: 117.50303894290775
    stderr: 4.510089951776822
    samples: 21
  outside_fraction:
    mean: 0.12370112395014132
    stderr: 0.003615819921335805
    samples: 21
  tangential_outside_fraction:
    mean: 0.0031080300182930645
    stderr: 0.0005529403087734809
    samples: 21
  theta_second_moment:
    mean: 2.2892809881004546
    stderr: 0.03157167379283219
    samples: 21
  theta_second_moment_run: 2.3565067732213327
  underflow_fraction:
    mean: 0.12030345665898332
    stderr: 0.003496683525784705
    samples: 21
mobilization:
  contacts:
    mean: 674.7619047619048
    stderr: 3.976062159321026
    samples: 21
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 21
  mobilized_fraction:
    mean: 0.011903282050840323
    stderr: 0.0012001795774830375
    samples: 21
  sliding_fraction:
    mean: 0.011903282050840323
    stderr: 0.0012001795774830375
    samples: 21
  sticking_fraction:
    mean: 0.9880967179491597
    stderr: 0.0012001795774830312
    samples: 21
physics:
  box: 9.159 x 9.159 x 9.159 (Lees-Edwards offset 6.00401e-06)
  contact_stiffness: 1.0e+06
  contact_time: 8.03719e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 159 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.11084e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.5"
rheology:
  N1:
    mean: -7.254159518473863
    stderr: 2.5423239245144433
    samples: 101
  N2:
    mean: -32.42125168367521
    stderr: 2.669922445974824
    samples: 101
  eta_s:
    mean: 81.46569523421974
    stderr: 3.0626057608843924
    samples: 101
  eta_s_contact:
    mean: 76.13275014725262
    stderr: 3.1242929498070837
    samples: 101
  eta_s_kinetic:
    mean: 8.294289618879662e-06
    stderr: 1.1306948315198456e-05
    samples: 101
  eta_s_lubrication:
    mean: 3.0829367926774958
    stderr: 0.08826681652965186
    samples: 101
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 101
  eta_s_stresslet:
    mean: 1.2499999999999998
    stderr: 9.930136612989092e-17
    samples: 101
  max_overlap:
    mean: 0.0020572768944926577
    stderr: 0.00011971948715490199
    samples: 101
  mean_overlap:
    mean: 0.0003379280007366091
    stderr: 1.5147718419987024e-05
    samples: 101
  particle_pressure:
    mean: 116.30187765254627
    stderr: 5.678213236629057
    samples: 101
  shear_stress:
    mean: 81.46569523421974
    stderr: 3.0626057608843924
    samples: 101
  stress_contact:
    xx:
      mean: -131.5170233826436
      stderr: 5.815183033499837
      samples: 101
    xy:
      mean: 76.13275014725262
      stderr: 3.1242929498070837
      samples: 101
    xz:
      mean: 2.2349695096629154
      stderr: 2.4466541899642618
      samples: 101
    yy:
      mean: -124.9282095561943
      stderr: 6.820238034870738
      samples: 101
    yz:
      mean: -2.8287369689002397
      stderr: 3.0995127669527656
      samples: 101
    zz:
      mean: -92.46579104623109
      stderr: 4.530217611047399
      samples: 101
  stress_kinetic:
    xx:
      mean: -0.0006350373691852203
      stderr: 2.42443513972272e-05
      samples: 101
    xy:
      mean: 8.294289618879662e-06
      stderr: 1.1306948315198456e-05
      samples: 101
    xz:
      mean: -2.2533208039937266e-05
      stderr: 4.614645723696585e-06
      samples: 101
    yy:
      mean: -0.0006622297155090865
      stderr: 2.8556092628577815e-05
      samples: 101
    yz:
      mean: 5.08385721003195e-06
      stderr: 5.159614310427796e-06
      samples: 101
    zz:
      mean: -0.00048171175389249147
      stderr: 2.9201426004467295e-05
      samples: 101
  stress_lubrication:
    xx:
      mean: -0.4274094727410572
      stderr: 0.13456031640344648
      samples: 101
    xy:
      mean: 3.0829367926774958
      stderr: 0.08826681652965186
      samples: 101
    xz:
      mean: -0.04169491893003655
      stderr: 0.09768221712130107
      samples: 101
    yy:
      mean: 0.2379634116297738
      stderr: 0.12751489414031839
      samples: 101
    yz:
      mean: -0.024200688834461657
      stderr: 0.07332784991001708
      samples: 101
    zz:
      mean: 0.19661606738017592
      stderr: 0.09019930795229437
      samples: 101
  stress_solvent:
    xx:
      mean: 0
      stderr: 0
      samples: 101
    xy:
      mean: 1
      stderr: 0
      samples: 101
    xz:
      mean: 0
      stderr: 0
      samples: 101
    yy:
      mean: 0
      stderr: 0
      samples: 101
    yz:
      mean: 0
      stderr: 0
      samples: 101
    zz:
      mean: 0
      stderr: 0
      samples: 101
  stress_stresslet:
    xx:
      mean: 0
      stderr: 0
      samples: 101
    xy:
      mean: 1.2499999999999998
      stderr: 9.930136612989092e-17
      samples: 101
    xz:
      mean: 0
      stderr: 0
      samples: 101
    yy:
      mean: 0
      stderr: 0
      samples: 101
    yz:
      mean: 0
      stderr: 0
      samples: 101
    zz:
      mean: 0
      stderr: 0
      samples: 101
  stress_total:
    xx:
      mean: -131.94506789275385
      stderr: 5.8126857557112315
      samples: 101
    xy:
      mean: 81.46569523421974
      stderr: 3.0626057608843924
      samples: 101
    xz:
      mean: 2.1932520575248375
      stderr: 2.544617016633236
      samples: 101
    yy:
      mean: -124.69090837428001
      stderr: 6.885192699060072
      samples: 101
    yz:
      mean: -2.852932573877491
      stderr: 3.135237199022764
      samples: 101
    zz:
      mean: -92.26965669060485
      stderr: 4.591357526009005
      samples: 101
run:
  dt: 1.3336151656835997e-06
  events: 101
  final_strain: 3.0000006555843997
  output: /work/runs/hs-work/inertia/point-0000.h5
  particle_steps_per_second: 1484636.5900310872
  particles: 500
  seed: 1
  status: complete
  steps: 2249525
  wall_seconds: 757.60122548

