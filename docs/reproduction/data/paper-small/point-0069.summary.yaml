coordination:
  Z:
    mean: 2.4146976744186066
    stderr: 0.02223714458700447
    samples: 301
  Z_frictionless:
    mean: 1.9153488372093004
    stderr: 0.022963237095572374
    samples: 301
  Z_s0:
    mean: 2.098732821378648
    stderr: 0.01825112108153663
    samples: 301
  Z_s0_s0:
    mean: 1.3297206034529694
    stderr: 0.012050222310322573
    samples: 301
  Z_s0_s1:
    mean: 0.7690122179256759
    stderr: 0.012023009884445181
    samples: 301
  Z_s1:
    mean: 3.2777061536172982
    stderr: 0.046932330694084305
    samples: 301
  Z_s1_s0:
    mean: 2.1004363564238613
    stderr: 0.03283896729632039
    samples: 301
  Z_s1_s1:
    mean: 1.1772697971934352
    stderr: 0.018977606953150393
    samples: 301
  Z_sliding:
    mean: 0.03841860465116265
    stderr: 0.006391889902499463
    samples: 301
  Z_sticking:
    mean: 0.4609302325581395
    stderr: 0.04081852982222468
    samples: 301
  Z_within_gap_min:
    mean: 3.4409302325581397
    stderr: 0.017345371441116468
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 603.6744186046511
    stderr: 5.559286146751131
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.4146976744186066
    stderr: 0.02223714458700447
    samples: 301
  Z_frictionless:
    mean: 1.9153488372093004
    stderr: 0.022963237095572374
    samples: 301
  Z_s0:
    mean: 2.098732821378648
    stderr: 0.01825112108153663
    samples: 301
  Z_s0_s0:
    mean: 1.3297206034529694
    stderr: 0.012050222310322573
    samples: 301
  Z_s0_s1:
    mean: 0.7690122179256759
    stderr: 0.012023009884445181
    samples: 301
  Z_s1:
    mean: 3.2777061536172982
    stderr: 0.046932330694084305
    samples: 301
  Z_s1_s0:
    mean: 2.1004363564238613
    stderr: 0.03283896729632039
    samples: 301
  Z_s1_s1:
    mean: 1.1772697971934352
    stderr: 0.018977606953150393
    samples: 301
  Z_sliding:
    mean: 0.03841860465116265
    stderr: 0.006391889902499463
    samples: 301
  Z_sticking:
    mean: 0.4609302325581395
    stderr: 0.04081852982222468
    samples: 301
  Z_within_gap_min:
    mean: 3.4409302325581397
    stderr: 0.017345371441116468
    samples: 301
  Z_without_rattlers:
    mean: 2.9935997335393263
    stderr: 0.02144010982122418
    samples: 301
  contacts:
    mean: 603.6744186046511
    stderr: 5.559286146751131
    samples: 301
  rattler_fraction:
    mean: 0.32935548172757473
    stderr: 0.00681877129157244
    samples: 301
force_distribution:
  contacts:
    mean: 601.5081967213115
    stderr: 6.266577150743032
    samples: 61
  fraction_frictionless:
    mean: 0.7986114480157956
    stderr: 0.017910759972777936
    samples: 61
  fraction_sliding:
    mean: 0.015570748886332935
    stderr: 0.0025702683685345346
    samples: 61
  fraction_sticking:
    mean: 0.18581780309787146
    stderr: 0.015421465659612688
    samples: 61
  mean_normal_force:
    mean: 69.07677127348445
    stderr: 3.5270189837993566
    samples: 61
  mean_tangential_force:
    mean: 10.139404341946754
    stderr: 1.2804568312998483
    samples: 61
  outside_fraction:
    mean: 0.010503728454639899
    stderr: 0.0007804319585795271
    samples: 61
  tangential_outside_fraction:
    mean: 0.05836955354023225
    stderr: 0.0031033809886206586
    samples: 61
  theta_second_moment:
    mean: 2.47557633445083
    stderr: 0.032894619279395125
    samples: 61
  theta_second_moment_run: 2.6966778719516924
  underflow_fraction:
    mean: 0.0014949986520308542
    stderr: 0.00021770827484950117
    samples: 61
force_distribution_contact:
  contacts:
    mean: 601.5081967213115
    stderr: 6.266577150743032
    samples: 61
  fraction_frictionless:
    mean: 0.7986114480157956
    stderr: 0.017910759972777936
    samples: 61
  fraction_sliding:
    mean: 0.015570748886332935
    stderr: 0.0025702683685345346
    samples: 61
  fraction_sticking:
    mean: 0.18581780309787146
    stderr: 0.015421465659612688
    samples: 61
  mean_normal_force:
    mean: 69.00721051362187
    stderr: 3.5230735880919317
    samples: 61
  mean_tangential_force:
    mean: 10.139404341946754
    stderr: 1.2804568312998483
    samples: 61
  outside_fraction:
    mean: 0.009031609805736817
    stderr: 0.0007469693849474649
    samples: 61
  tangential_outside_fraction:
    mean: 0.05836955354023225
    stderr: 0.0031033809886206586
    samples: 61
  theta_second_moment:
    mean: 2.4739360179284615
    stderr: 0.03319786914458014
    samples: 61
  theta_second_moment_run: 2.6967195505294566
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 858.7377049180328
    stderr: 4.186916569580787
    samples: 61
  fraction_frictionless:
    mean: 0.8577534513533359
    stderr: 0.013607065209084664
    samples: 61
  fraction_sliding:
    mean: 0.01107482289823587
    stderr: 0.0019063052225102716
    samples: 61
  fraction_sticking:
    mean: 0.13117172574842853
    stderr: 0.011761316796025198
    samples: 61
  mean_normal_force:
    mean: 48.682670917692384
    stderr: 3.979167227599089
    samples: 61
  mean_tangential_force:
    mean: 7.183550077432684
    stderr: 0.9535127702419308
    samples: 61
  outside_fraction:
    mean: 0.21399785273768718
    stderr: 0.004754354242640565
    samples: 61
  tangential_outside_fraction:
    mean: 0.06639934031812061
    stderr: 0.0017170672538281272
    samples: 61
  theta_second_moment:
    mean: 3.634726834310627
    stderr: 0.06009864968563395
    samples: 61
  theta_second_moment_run: 3.916822049580473
  underflow_fraction:
    mean: 0.19201208907134942
    stderr: 0.004116222922564938
    samples: 61
mobilization:
  contacts:
    mean: 601.5081967213115
    stderr: 6.266577150743032
    samples: 61
  frictional_fraction:
    mean: 0.20138855198420444
    stderr: 0.01791075997277793
    samples: 61
  mobilized_fraction:
    mean: 0.015570748886332935
    stderr: 0.0025702683685345346
    samples: 61
  sliding_fraction:
    mean: 0.015570748886332935
    stderr: 0.0025702683685345346
    samples: 61
  sticking_fraction:
    mean: 0.18581780309787146
    stderr: 0.015421465659612688
    samples: 61
physics:
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 6.60709e-05)
  contact_stiffness: 542607.8838243459
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 542608 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 9.83323e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 258 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.31809e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.52"
rheology:
  N1:
    mean: -2.5658311215493756
    stderr: 0.6925627556226003
    samples: 301
  N2:
    mean: -7.816962656363273
    stderr: 0.5413004774306494
    samples: 301
  eta_s:
    mean: 23.000116985182597
    stderr: 1.5966022323451463
    samples: 301
  eta_s_contact:
    mean: 16.18505694856375
    stderr: 1.6018858975889676
    samples: 301
  eta_s_kinetic:
    mean: 0.0008037977971092742
    stderr: 5.211925086315736e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.514256238821756
    stderr: 0.03054727189579446
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.300000000000007
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0010142968227334508
    stderr: 6.224806062606487e-05
    samples: 301
  mean_overlap:
    mean: 0.000128191218608928
    stderr: 8.794857068600673e-06
    samples: 301
  particle_pressure:
    mean: 22.635900761628918
    stderr: 1.829634689099418
    samples: 301
  shear_stress:
    mean: 23.000116985182597
    stderr: 1.5966022323451463
    samples: 301
  stress_contact:
    xx:
      mean: -26.321329611718454
      stderr: 2.040458960357093
      samples: 301
    xy:
      mean: 16.18505694856375
      stderr: 1.6018858975889676
      samples: 301
    xz:
      mean: -0.04430689121374439
      stderr: 0.5514096234341416
      samples: 301
    yy:
      mean: -24.61419121568249
      stderr: 2.28840839995048
      samples: 301
    yz:
      mean: -0.07029650171604931
      stderr: 0.627858395265539
      samples: 301
    zz:
      mean: -17.04094794798005
      stderr: 1.6460342373236792
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.003975043431435002
      stderr: 0.00028186790954118585
      samples: 301
    xy:
      mean: 0.0008037977971092742
      stderr: 5.211925086315736e-05
      samples: 301
    xz:
      mean: 2.992707951767621e-05
      stderr: 3.4146289580701196e-05
      samples: 301
    yy:
      mean: -0.004000664290309984
      stderr: 0.0001244776051799046
      samples: 301
    yz:
      mean: 4.261813389418792e-05
      stderr: 3.726103395183641e-05
      samples: 301
    zz:
      mean: -0.002831147588429438
      stderr: 0.00021771198570549568
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6268044062996971
      stderr: 0.06082535779675579
      samples: 301
    xy:
      mean: 4.514256238821756
      stderr: 0.03054727189579446
      samples: 301
    xz:
      mean: -0.024195642231063515
      stderr: 0.02965540815138115
      samples: 301
    yy:
      mean: 0.23191394007256583
      stderr: 0.08579376136811273
      samples: 301
    yz:
      mean: 0.023516590302749486
      stderr: 0.03088601695237317
      samples: 301
    zz:
      mean: 0.4744638120315227
      stderr: 0.07126749150311382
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
      mean: 1.300000000000007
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
      mean: -26.9521090614496
      stderr: 2.0594601747129833
      samples: 301
    xy:
      mean: 23.000116985182597
      stderr: 1.5966022323451463
      samples: 301
    xz:
      mean: -0.06847260636528989
      stderr: 0.5910669633686433
      samples: 301
    yy:
      mean: -24.38627793990022
      stderr: 1.8427176947861064
      samples: 301
    yz:
      mean: -0.046737293279405734
      stderr: 0.655022385440977
      samples: 301
    zz:
      mean: -16.56931528353695
      stderr: 1.672287622371729
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0069.h5
  particle_steps_per_second: 2105677.354816222
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 77.897974077

