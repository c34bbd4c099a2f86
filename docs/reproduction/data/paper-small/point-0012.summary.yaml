coordination:
  Z:
    mean: 3.9359601328903673
    stderr: 0.042677410446460985
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.462801590327322
    stderr: 0.04243511447790791
    samples: 301
  Z_s0_s0:
    mean: 2.209919575912714
    stderr: 0.03610767481165802
    samples: 301
  Z_s0_s1:
    mean: 1.252882014414612
    stderr: 0.018056826533355698
    samples: 301
  Z_s1:
    mean: 5.2283185401894166
    stderr: 0.049480109049290705
    samples: 301
  Z_s1_s0:
    mean: 3.4220508751921455
    stderr: 0.0493193918746882
    samples: 301
  Z_s1_s1:
    mean: 1.8062676649972735
    stderr: 0.031555471439425775
    samples: 301
  Z_sliding:
    mean: 3.294059800664453
    stderr: 0.018966807933683136
    samples: 301
  Z_sticking:
    mean: 0.6419003322259134
    stderr: 0.025610587564827512
    samples: 301
  Z_within_gap_min:
    mean: 4.865794019933556
    stderr: 0.03116369433599263
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 983.9900332225914
    stderr: 10.669352611615226
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.9359601328903673
    stderr: 0.042677410446460985
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.462801590327322
    stderr: 0.04243511447790791
    samples: 301
  Z_s0_s0:
    mean: 2.209919575912714
    stderr: 0.03610767481165802
    samples: 301
  Z_s0_s1:
    mean: 1.252882014414612
    stderr: 0.018056826533355698
    samples: 301
  Z_s1:
    mean: 5.2283185401894166
    stderr: 0.049480109049290705
    samples: 301
  Z_s1_s0:
    mean: 3.4220508751921455
    stderr: 0.0493193918746882
    samples: 301
  Z_s1_s1:
    mean: 1.8062676649972735
    stderr: 0.031555471439425775
    samples: 301
  Z_sliding:
    mean: 3.294059800664453
    stderr: 0.018966807933683136
    samples: 301
  Z_sticking:
    mean: 0.6419003322259134
    stderr: 0.025610587564827512
    samples: 301
  Z_within_gap_min:
    mean: 4.865794019933556
    stderr: 0.03116369433599263
    samples: 301
  Z_without_rattlers:
    mean: 4.228434576692136
    stderr: 0.03565680820344462
    samples: 301
  contacts:
    mean: 983.9900332225914
    stderr: 10.669352611615226
    samples: 301
  rattler_fraction:
    mean: 0.09596677740863777
    stderr: 0.0038855599264423367
    samples: 301
force_distribution:
  contacts:
    mean: 986.4918032786885
    stderr: 12.596440962329673
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.8359351126740099
    stderr: 0.003983360842699681
    samples: 61
  fraction_sticking:
    mean: 0.16406488732599006
    stderr: 0.003983360842699682
    samples: 61
  mean_normal_force:
    mean: 309.8189342187057
    stderr: 19.42784105606686
    samples: 61
  mean_tangential_force:
    mean: 27.602199109631414
    stderr: 1.664403299668624
    samples: 61
  outside_fraction:
    mean: 0.002309944689778561
    stderr: 0.0003009560670530257
    samples: 61
  tangential_outside_fraction:
    mean: 0.001292920325437158
    stderr: 0.00024269010393188276
    samples: 61
  theta_second_moment:
    mean: 1.8472605064777474
    stderr: 0.017155637103260797
    samples: 61
  theta_second_moment_run: 1.9697525342407223
  underflow_fraction:
    mean: 0.0007071678363012849
    stderr: 0.00012468055165100543
    samples: 61
force_distribution_contact:
  contacts:
    mean: 986.4918032786885
    stderr: 12.596440962329673
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.8359351126740099
    stderr: 0.003983360842699681
    samples: 61
  fraction_sticking:
    mean: 0.16406488732599006
    stderr: 0.003983360842699682
    samples: 61
  mean_normal_force:
    mean: 309.8491476661268
    stderr: 19.432684575036863
    samples: 61
  mean_tangential_force:
    mean: 27.602199109631414
    stderr: 1.664403299668624
    samples: 61
  outside_fraction:
    mean: 0.001602776853477276
    stderr: 0.00028084552979702016
    samples: 61
  tangential_outside_fraction:
    mean: 0.001292920325437158
    stderr: 0.00024269010393188276
    samples: 61
  theta_second_moment:
    mean: 1.8467762018310072
    stderr: 0.017040064128723227
    samples: 61
  theta_second_moment_run: 1.9692904515017355
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1216.1639344262296
    stderr: 8.819684748071298
    samples: 61
  fraction_frictionless:
    mean: 0.18915631640474942
    stderr: 0.003002177188499323
    samples: 61
  fraction_sliding:
    mean: 0.6775785943070566
    stderr: 0.002646302115004637
    samples: 61
  fraction_sticking:
    mean: 0.13326508928819397
    stderr: 0.0036189898748723985
    samples: 61
  mean_normal_force:
    mean: 252.48174702516297
    stderr: 16.980276468089023
    samples: 61
  mean_tangential_force:
    mean: 22.4812151143927
    stderr: 1.457893050280482
    samples: 61
  outside_fraction:
    mean: 0.1241352812294557
    stderr: 0.002580868365329258
    samples: 61
  tangential_outside_fraction:
    mean: 0.0033189101057022525
    stderr: 0.0003483244398096315
    samples: 61
  theta_second_moment:
    mean: 2.294026622469919
    stderr: 0.02862539902243866
    samples: 61
  theta_second_moment_run: 2.4363498085328446
  underflow_fraction:
    mean: 0.11980522620215689
    stderr: 0.0023131516700952096
    samples: 61
mobilization:
  contacts:
    mean: 986.4918032786885
    stderr: 12.596440962329673
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.8359351126740099
    stderr: 0.003983360842699681
    samples: 61
  sliding_fraction:
    mean: 0.8359351126740099
    stderr: 0.003983360842699681
    samples: 61
  sticking_fraction:
    mean: 0.16406488732599006
    stderr: 0.003983360842699682
    samples: 61
physics:
  box: 8.66738 x 8.66738 x 8.66738 (Lees-Edwards offset 1.01225e-05)
  contact_stiffness: 2479627.2731731194
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.47963e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000105981 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 358 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.96673e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.59"
rheology:
  N1:
    mean: -6.614545977602481
    stderr: 3.62068702947527
    samples: 301
  N2:
    mean: -26.612914981114656
    stderr: 3.0266100657028905
    samples: 301
  eta_s:
    mean: 95.68892279693807
    stderr: 5.38457428794573
    samples: 301
  eta_s_contact:
    mean: 86.05889858529702
    stderr: 5.3699922136477705
    samples: 301
  eta_s_kinetic:
    mean: 0.0006424858532592859
    stderr: 7.352051951067553e-05
    samples: 301
  eta_s_lubrication:
    mean: 7.154381725787746
    stderr: 0.05258123975657907
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4750000000000072
    stderr: 4.4869129348949825e-15
    samples: 301
  max_overlap:
    mean: 0.0007886207106545639
    stderr: 5.50744534768155e-05
    samples: 301
  mean_overlap:
    mean: 0.00012305366091711948
    stderr: 7.584629864210222e-06
    samples: 301
  particle_pressure:
    mean: 181.28287540925135
    stderr: 12.95986251681443
    samples: 301
  shear_stress:
    mean: 95.68892279693807
    stderr: 5.38457428794573
    samples: 301
  stress_contact:
    xx:
      mean: -193.66416836843055
      stderr: 13.436860834261724
      samples: 301
    xy:
      mean: 86.05889858529702
      stderr: 5.3699922136477705
      samples: 301
    xz:
      mean: -0.1734380564658701
      stderr: 1.081520230399277
      samples: 301
    yy:
      mean: -188.21490462710244
      stderr: 13.86724735178391
      samples: 301
    yz:
      mean: 1.9535757710561932
      stderr: 0.9084659762294859
      samples: 301
    zz:
      mean: -161.83170620770167
      stderr: 11.766018584749382
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.009764818175132308
      stderr: 0.0004402371459663943
      samples: 301
    xy:
      mean: 0.0006424858532592859
      stderr: 7.352051951067553e-05
      samples: 301
    xz:
      mean: 9.621554589571497e-05
      stderr: 9.464073054803499e-05
      samples: 301
    yy:
      mean: -0.009342162728098425
      stderr: 0.0003877219746351308
      samples: 301
    yz:
      mean: 9.520187371939836e-06
      stderr: 8.310208085067043e-05
      samples: 301
    zz:
      mean: -0.007137959469070357
      stderr: 0.0003591625703646445
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.8896112014189085
      stderr: 0.12330344498850769
      samples: 301
    xy:
      mean: 7.154381725787746
      stderr: 0.05258123975657907
      samples: 301
    xz:
      mean: -0.05714278735438515
      stderr: 0.05258776656679557
      samples: 301
    yy:
      mean: 0.27524837940836844
      stderr: 0.1047201899014224
      samples: 301
    yz:
      mean: 0.03767893806045727
      stderr: 0.05777917386999638
      samples: 301
    zz:
      mean: 0.5027607378632293
      stderr: 0.09149676098661035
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
      mean: 1.4750000000000072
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
      mean: -194.5635443880245
      stderr: 13.48779916462478
      samples: 301
    xy:
      mean: 95.68892279693807
      stderr: 5.38457428794573
      samples: 301
    xz:
      mean: -0.23048462827435803
      stderr: 1.1111953525180744
      samples: 301
    yy:
      mean: -187.94899841042204
      stderr: 13.905500589144719
      samples: 301
    yz:
      mean: 1.9912642293040215
      stderr: 0.9226069354577465
      samples: 301
    zz:
      mean: -161.33608342930756
      stderr: 11.790291078177967
      samples: 301
run:
  dt: 2.0416015156201163e-05
  events: 301
  final_strain: 7.000001167880268
  output: results/point-0012.h5
  particle_steps_per_second: 1680034.233073906
  particles: 500
  seed: 1
  status: complete
  steps: 341810
  wall_seconds: 101.727093791

