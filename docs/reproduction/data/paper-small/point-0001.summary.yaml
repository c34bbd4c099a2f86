coordination:
  Z:
    mean: 2.8398538205980035
    stderr: 0.037761287873926186
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.4996641432020783
    stderr: 0.03623814745991498
    samples: 301
  Z_s0_s0:
    mean: 1.614981028629521
    stderr: 0.031179367810371228
    samples: 301
  Z_s0_s1:
    mean: 0.8846831145725541
    stderr: 0.02343004093259138
    samples: 301
  Z_s1:
    mean: 3.769028611097337
    stderr: 0.0747451406926959
    samples: 301
  Z_s1_s0:
    mean: 2.416373283086231
    stderr: 0.06399548493528687
    samples: 301
  Z_s1_s1:
    mean: 1.3526553280111064
    stderr: 0.03182721966738928
    samples: 301
  Z_sliding:
    mean: 2.8398538205980035
    stderr: 0.03776128787392619
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.956890365448507
    stderr: 0.030409630916282963
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 709.9634551495017
    stderr: 9.44032196848155
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.8398538205980035
    stderr: 0.037761287873926186
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.4996641432020783
    stderr: 0.03623814745991498
    samples: 301
  Z_s0_s0:
    mean: 1.614981028629521
    stderr: 0.031179367810371228
    samples: 301
  Z_s0_s1:
    mean: 0.8846831145725541
    stderr: 0.02343004093259138
    samples: 301
  Z_s1:
    mean: 3.769028611097337
    stderr: 0.0747451406926959
    samples: 301
  Z_s1_s0:
    mean: 2.416373283086231
    stderr: 0.06399548493528687
    samples: 301
  Z_s1_s1:
    mean: 1.3526553280111064
    stderr: 0.03182721966738928
    samples: 301
  Z_sliding:
    mean: 2.8398538205980035
    stderr: 0.03776128787392619
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.956890365448507
    stderr: 0.030409630916282963
    samples: 301
  Z_without_rattlers:
    mean: 3.291655647934608
    stderr: 0.03885954066705353
    samples: 301
  contacts:
    mean: 709.9634551495017
    stderr: 9.44032196848155
    samples: 301
  rattler_fraction:
    mean: 0.22907641196013284
    stderr: 0.008198548286045961
    samples: 301
force_distribution:
  contacts:
    mean: 710.2950819672132
    stderr: 7.716159577698279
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
    mean: 51.61458169464232
    stderr: 0.8321356509154207
    samples: 61
  mean_tangential_force:
    mean: 0.005159573310539408
    stderr: 8.378864541699303e-05
    samples: 61
  outside_fraction:
    mean: 0.0032310666376870107
    stderr: 0.0007247120367051126
    samples: 61
  tangential_outside_fraction:
    mean: 0.0015605621708255782
    stderr: 0.0006196024667599182
    samples: 61
  theta_second_moment:
    mean: 1.8262992162347096
    stderr: 0.03167309637761316
    samples: 61
  theta_second_moment_run: 1.849756600468796
  underflow_fraction:
    mean: 0.001670504466861432
    stderr: 0.00018645885050336974
    samples: 61
force_distribution_contact:
  contacts:
    mean: 710.2950819672132
    stderr: 7.716159577698279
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
    mean: 51.59573310539409
    stderr: 0.8378864541699306
    samples: 61
  mean_tangential_force:
    mean: 0.005159573310539408
    stderr: 8.378864541699303e-05
    samples: 61
  outside_fraction:
    mean: 0.0015605621708255782
    stderr: 0.0006196024667599182
    samples: 61
  tangential_outside_fraction:
    mean: 0.0015605621708255782
    stderr: 0.0006196024667599182
    samples: 61
  theta_second_moment:
    mean: 1.8249679180288714
    stderr: 0.031486721778146265
    samples: 61
  theta_second_moment_run: 1.8484196873577097
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 988.9508196721312
    stderr: 6.179287492904435
    samples: 61
  fraction_frictionless:
    mean: 0.2819624042164172
    stderr: 0.00397736036414336
    samples: 61
  fraction_sliding:
    mean: 0.7180375957835828
    stderr: 0.003977360364143362
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 37.10521836218878
    stderr: 0.70351525455607
    samples: 61
  mean_tangential_force:
    mean: 0.003709241557738743
    stderr: 6.986595488479519e-05
    samples: 61
  outside_fraction:
    mean: 0.19239378227663056
    stderr: 0.003639217045186676
    samples: 61
  tangential_outside_fraction:
    mean: 0.006986533245700826
    stderr: 0.0008762943972841318
    samples: 61
  theta_second_moment:
    mean: 2.6536267272226306
    stderr: 0.06447001806722338
    samples: 61
  theta_second_moment_run: 2.677298629101808
  underflow_fraction:
    mean: 0.18535463770592117
    stderr: 0.003109896937420967
    samples: 61
mobilization:
  contacts:
    mean: 710.2950819672132
    stderr: 7.716159577698279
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
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 6.48471e-05)
  contact_stiffness: 478633.09511927166
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 478633 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00012238 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 243 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.84329e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: -2.7335863123934487
    stderr: 0.35160239481681277
    samples: 301
  N2:
    mean: -3.8941826310041243
    stderr: 0.2822687305170149
    samples: 301
  eta_s:
    mean: 19.55880797527412
    stderr: 0.31018297829778246
    samples: 301
  eta_s_contact:
    mean: 11.531751288936503
    stderr: 0.29752547410210056
    samples: 301
  eta_s_kinetic:
    mean: 0.0005432242619308392
    stderr: 3.6847941765287026e-05
    samples: 301
  eta_s_lubrication:
    mean: 5.651513462075688
    stderr: 0.03762000090561107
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
    mean: 0.0006757381903154682
    stderr: 1.612016293306617e-05
    samples: 301
  mean_overlap:
    mean: 0.00010802369399290412
    stderr: 3.0108435416290925e-06
    samples: 301
  particle_pressure:
    mean: 20.584466998836756
    stderr: 0.8501388915144424
    samples: 301
  shear_stress:
    mean: 19.55880797527412
    stderr: 0.31018297829778246
    samples: 301
  stress_contact:
    xx:
      mean: -22.96006378660469
      stderr: 0.9218836352444661
      samples: 301
    xy:
      mean: 11.531751288936503
      stderr: 0.29752547410210056
      samples: 301
    xz:
      mean: 0.1931696616788224
      stderr: 0.25148531018551534
      samples: 301
    yy:
      mean: -21.213640581196554
      stderr: 0.7462819399311725
      samples: 301
    yz:
      mean: -0.016361293695946848
      stderr: 0.1687909823405148
      samples: 301
    zz:
      mean: -17.56909090915072
      stderr: 0.8128098513110912
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.003223931290232735
      stderr: 9.069002937678518e-05
      samples: 301
    xy:
      mean: 0.0005432242619308392
      stderr: 3.6847941765287026e-05
      samples: 301
    xz:
      mean: -4.915845433945429e-05
      stderr: 2.1628558466201608e-05
      samples: 301
    yy:
      mean: -0.0034871813038890574
      stderr: 0.00010770652116905132
      samples: 301
    yz:
      mean: -2.0087717273254296e-05
      stderr: 4.004637517351815e-05
      samples: 301
    zz:
      mean: -0.0022772340679612715
      stderr: 5.560637560194434e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7416310328721968
      stderr: 0.059252274890464376
      samples: 301
    xy:
      mean: 5.651513462075688
      stderr: 0.03762000090561107
      samples: 301
    xz:
      mean: 0.04734791192691056
      stderr: 0.03375216027803037
      samples: 301
    yy:
      mean: 0.24579532412677552
      stderr: 0.07342147353836942
      samples: 301
    yz:
      mean: -0.003932261516060426
      stderr: 0.04245000395385941
      samples: 301
    zz:
      mean: 0.4942183358491472
      stderr: 0.06355314536498362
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
      mean: -23.704918750767128
      stderr: 0.9686161462189635
      samples: 301
    xy:
      mean: 19.55880797527412
      stderr: 0.31018297829778246
      samples: 301
    xz:
      mean: 0.2404684151513933
      stderr: 0.2741088345398712
      samples: 301
    yy:
      mean: -20.97133243837365
      stderr: 0.7751864778511831
      samples: 301
    yz:
      mean: -0.02031364292928046
      stderr: 0.18596531172101388
      samples: 301
    zz:
      mean: -17.07714980736953
      stderr: 0.8228165168466209
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0001.h5
  particle_steps_per_second: 1388051.141759207
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 118.171438404

