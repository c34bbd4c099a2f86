coordination:
  Z:
    mean: 2.3698073089700986
    stderr: 0.020326940114907984
    samples: 301
  Z_frictionless:
    mean: 2.3695149501661126
    stderr: 0.020328216402667697
    samples: 301
  Z_s0:
    mean: 2.075958099595155
    stderr: 0.01734375722849782
    samples: 301
  Z_s0_s0:
    mean: 1.3406677196231145
    stderr: 0.011691951417212285
    samples: 301
  Z_s0_s1:
    mean: 0.7352903799720419
    stderr: 0.01109177841551698
    samples: 301
  Z_s1:
    mean: 3.172410373382257
    stderr: 0.03879968491828908
    samples: 301
  Z_s1_s0:
    mean: 2.008330440819161
    stderr: 0.030295454478203136
    samples: 301
  Z_s1_s1:
    mean: 1.1640799325630982
    stderr: 0.018265802242105524
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0.00029235880398671097
    stderr: 0.00014813817537412302
    samples: 301
  Z_within_gap_min:
    mean: 3.470485049833887
    stderr: 0.01851531753819812
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 592.4518272425249
    stderr: 5.081735028726997
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.3698073089700986
    stderr: 0.020326940114907984
    samples: 301
  Z_frictionless:
    mean: 2.3695149501661126
    stderr: 0.020328216402667697
    samples: 301
  Z_s0:
    mean: 2.075958099595155
    stderr: 0.01734375722849782
    samples: 301
  Z_s0_s0:
    mean: 1.3406677196231145
    stderr: 0.011691951417212285
    samples: 301
  Z_s0_s1:
    mean: 0.7352903799720419
    stderr: 0.01109177841551698
    samples: 301
  Z_s1:
    mean: 3.172410373382257
    stderr: 0.03879968491828908
    samples: 301
  Z_s1_s0:
    mean: 2.008330440819161
    stderr: 0.030295454478203136
    samples: 301
  Z_s1_s1:
    mean: 1.1640799325630982
    stderr: 0.018265802242105524
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0.00029235880398671097
    stderr: 0.00014813817537412302
    samples: 301
  Z_within_gap_min:
    mean: 3.470485049833887
    stderr: 0.01851531753819812
    samples: 301
  Z_without_rattlers:
    mean: 2.9335280807877018
    stderr: 0.014963577965141556
    samples: 301
  contacts:
    mean: 592.4518272425249
    stderr: 5.081735028726997
    samples: 301
  rattler_fraction:
    mean: 0.351548172757475
    stderr: 0.007804792944924381
    samples: 301
force_distribution:
  contacts:
    mean: 592.8852459016393
    stderr: 7.789872136582294
    samples: 61
  fraction_frictionless:
    mean: 0.9998636156622244
    stderr: 8.845608875496218e-05
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0.0001363843377755001
    stderr: 8.845608875496186e-05
    samples: 61
  mean_normal_force:
    mean: 34.24847039758809
    stderr: 0.6407503347236304
    samples: 61
  mean_tangential_force:
    mean: 0.003066099496443141
    stderr: 0.0021791350110801416
    samples: 61
  outside_fraction:
    mean: 0.0035111008749519643
    stderr: 0.0003796106066055247
    samples: 61
  tangential_outside_fraction:
    mean: 0.0027731482014351685
    stderr: 0.0010568179105291248
    samples: 3
  theta_second_moment:
    mean: 1.8584621095481189
    stderr: 0.012610780776150972
    samples: 61
  theta_second_moment_run: 1.8828831776991044
  underflow_fraction:
    mean: 0.0018163897514763998
    stderr: 0.0002311134193925922
    samples: 61
force_distribution_contact:
  contacts:
    mean: 592.8852459016393
    stderr: 7.789872136582294
    samples: 61
  fraction_frictionless:
    mean: 0.9998636156622244
    stderr: 8.845608875496218e-05
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0.0001363843377755001
    stderr: 8.845608875496186e-05
    samples: 61
  mean_normal_force:
    mean: 34.252410926732
    stderr: 0.640853458127413
    samples: 61
  mean_tangential_force:
    mean: 0.003066099496443141
    stderr: 0.0021791350110801416
    samples: 61
  outside_fraction:
    mean: 0.001691762590665491
    stderr: 0.0002688855876052628
    samples: 61
  tangential_outside_fraction:
    mean: 0.0027731482014351685
    stderr: 0.0010568179105291248
    samples: 3
  theta_second_moment:
    mean: 1.8552289835006268
    stderr: 0.01266109849930635
    samples: 61
  theta_second_moment_run: 1.8795968854225222
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 867.0983606557377
    stderr: 7.2237051395814005
    samples: 61
  fraction_frictionless:
    mean: 0.9999070481738638
    stderr: 6.060946183621366e-05
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 9.295182613631638e-05
    stderr: 6.0609461836214334e-05
    samples: 61
  mean_normal_force:
    mean: 23.431115866282628
    stderr: 0.49547407080914724
    samples: 61
  mean_tangential_force:
    mean: 0.0020976578229131284
    stderr: 0.0014979944964204454
    samples: 61
  outside_fraction:
    mean: 0.21669206832104276
    stderr: 0.003953265723502961
    samples: 61
  tangential_outside_fraction:
    mean: 0.0018900204647717663
    stderr: 0.0007366077214337348
    samples: 3
  theta_second_moment:
    mean: 2.896549084462666
    stderr: 0.03830840425151479
    samples: 61
  theta_second_moment_run: 2.916165746391448
  underflow_fraction:
    mean: 0.20714843637515315
    stderr: 0.0035823581194736093
    samples: 61
mobilization:
  contacts:
    mean: 592.8852459016393
    stderr: 7.789872136582294
    samples: 61
  frictional_fraction:
    mean: 0.0001363843377755001
    stderr: 8.845608875496186e-05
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
    mean: 0.0001363843377755001
    stderr: 8.845608875496186e-05
    samples: 61
physics:
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 6.60709e-05)
  contact_stiffness: 358755.8274789375
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 358756 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.48951e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 218 times so far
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
    mean: -1.5259315844520491
    stderr: 0.2313872263049481
    samples: 301
  N2:
    mean: -2.7868746424670805
    stderr: 0.23476898221781994
    samples: 301
  eta_s:
    mean: 13.669890476492983
    stderr: 0.3354442505212026
    samples: 301
  eta_s_contact:
    mean: 6.728200146932329
    stderr: 0.31886412559306504
    samples: 301
  eta_s_kinetic:
    mean: 0.0005106349560044454
    stderr: 1.6176210612613367e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.641179694604647
    stderr: 0.035669204133650594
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
    mean: 0.0005901498811995247
    stderr: 2.4966774219732956e-05
    samples: 301
  mean_overlap:
    mean: 9.553466381930558e-05
    stderr: 3.384709391402886e-06
    samples: 301
  particle_pressure:
    mean: 10.799808916422217
    stderr: 0.41027477663530754
    samples: 301
  shear_stress:
    mean: 13.669890476492983
    stderr: 0.3354442505212026
    samples: 301
  stress_contact:
    xx:
      mean: -12.084371922473288
      stderr: 0.4284850827795006
      samples: 301
    xy:
      mean: 6.728200146932329
      stderr: 0.31886412559306504
      samples: 301
    xz:
      mean: -0.08652243789048818
      stderr: 0.1951390267953744
      samples: 301
    yy:
      mean: -11.408186953660358
      stderr: 0.5450267025828862
      samples: 301
    yz:
      mean: -0.19309394891127427
      stderr: 0.09248518617492124
      samples: 301
    zz:
      mean: -8.840467692024443
      stderr: 0.34196580999417625
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.0022660675072033775
      stderr: 8.731735324171705e-05
      samples: 301
    xy:
      mean: 0.0005106349560044454
      stderr: 1.6176210612613367e-05
      samples: 301
    xz:
      mean: -2.505717698382015e-05
      stderr: 2.7875270837816716e-05
      samples: 301
    yy:
      mean: -0.0024755497809612315
      stderr: 9.151620569244114e-05
      samples: 301
    yz:
      mean: -1.2708219054769398e-05
      stderr: 1.8889585204988064e-05
      samples: 301
    zz:
      mean: -0.0015877221754670295
      stderr: 6.187253900916744e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6594168635654524
      stderr: 0.060012982449890756
      samples: 301
    xy:
      mean: 4.641179694604647
      stderr: 0.035669204133650594
      samples: 301
    xz:
      mean: 0.009473422973037578
      stderr: 0.0312169717342859
      samples: 301
    yy:
      mean: 0.1905392343474297
      stderr: 0.047906523893138674
      samples: 301
    yz:
      mean: 0.003417270119901831
      stderr: 0.04831296933928136
      samples: 301
    zz:
      mean: 0.40880678757310746
      stderr: 0.061129247027177966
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
      mean: -12.746054853545933
      stderr: 0.4622860663362035
      samples: 301
    xy:
      mean: 13.669890476492983
      stderr: 0.3354442505212026
      samples: 301
    xz:
      mean: -0.07707407209443444
      stderr: 0.13127788782684843
      samples: 301
    yy:
      mean: -11.220123269093879
      stderr: 0.578846187549641
      samples: 301
    yz:
      mean: -0.1896893870104269
      stderr: 0.1257099938563475
      samples: 301
    zz:
      mean: -8.433248626626805
      stderr: 0.3577669617822686
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0060.h5
  particle_steps_per_second: 1571488.6406838845
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 104.377464624

