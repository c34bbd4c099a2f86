coordination:
  Z:
    mean: 5.186671096345512
    stderr: 0.022663351689737737
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.571319644899515
    stderr: 0.022381234157305516
    samples: 301
  Z_s0_s0:
    mean: 2.8990614164079678
    stderr: 0.01681401636425557
    samples: 301
  Z_s0_s1:
    mean: 1.6722582284915504
    stderr: 0.01156405114464796
    samples: 301
  Z_s1:
    mean: 6.867407150295035
    stderr: 0.029817865378612897
    samples: 301
  Z_s1_s0:
    mean: 4.567511280805276
    stderr: 0.031585393424934
    samples: 301
  Z_s1_s1:
    mean: 2.2998958694897595
    stderr: 0.011152236534382834
    samples: 301
  Z_sliding:
    mean: 5.186644518272422
    stderr: 0.022667464309832783
    samples: 301
  Z_sticking:
    mean: 2.6578073089700997e-05
    stderr: 1.8762187007351052e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.932970099667775
    stderr: 0.013563266698536972
    samples: 301
  Z_without_rattlers:
    mean: 4.333310349332199
    stderr: 0.2203989995778503
    samples: 301
  contacts:
    mean: 1296.6677740863788
    stderr: 5.665837922434446
    samples: 301
  rattler_fraction:
    mean: 0.3617873754152823
    stderr: 0.034198044992216105
    samples: 301
coordination_frictional:
  Z:
    mean: 5.186671096345512
    stderr: 0.022663351689737737
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.571319644899515
    stderr: 0.022381234157305516
    samples: 301
  Z_s0_s0:
    mean: 2.8990614164079678
    stderr: 0.01681401636425557
    samples: 301
  Z_s0_s1:
    mean: 1.6722582284915504
    stderr: 0.01156405114464796
    samples: 301
  Z_s1:
    mean: 6.867407150295035
    stderr: 0.029817865378612897
    samples: 301
  Z_s1_s0:
    mean: 4.567511280805276
    stderr: 0.031585393424934
    samples: 301
  Z_s1_s1:
    mean: 2.2998958694897595
    stderr: 0.011152236534382834
    samples: 301
  Z_sliding:
    mean: 5.186644518272422
    stderr: 0.022667464309832783
    samples: 301
  Z_sticking:
    mean: 2.6578073089700997e-05
    stderr: 1.8762187007351052e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.932970099667775
    stderr: 0.013563266698536972
    samples: 301
  Z_without_rattlers:
    mean: 5.355270598009539
    stderr: 0.020876611798239193
    samples: 301
  contacts:
    mean: 1296.6677740863788
    stderr: 5.665837922434446
    samples: 301
  rattler_fraction:
    mean: 0.03818604651162795
    stderr: 0.0010617207789787094
    samples: 301
force_distribution:
  contacts:
    mean: 1294.72131147541
    stderr: 4.455004624110066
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
    mean: 2358.1004173377823
    stderr: 101.93933618368172
    samples: 61
  mean_tangential_force:
    mean: 0.23582764985322108
    stderr: 0.010194054259688546
    samples: 61
  outside_fraction:
    mean: 0.0004697984230180054
    stderr: 7.349548327884049e-05
    samples: 61
  tangential_outside_fraction:
    mean: 7.690272944150942e-05
    stderr: 3.4461047690741595e-05
    samples: 61
  theta_second_moment:
    mean: 1.5981436403623455
    stderr: 0.006768674789004722
    samples: 61
  theta_second_moment_run: 1.7650136661935092
  underflow_fraction:
    mean: 0.00039289569357649597
    stderr: 6.435146282689707e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1294.72131147541
    stderr: 4.455004624110066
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
    mean: 2358.27649853221
    stderr: 101.94054259688542
    samples: 61
  mean_tangential_force:
    mean: 0.23582764985322108
    stderr: 0.010194054259688546
    samples: 61
  outside_fraction:
    mean: 7.690272944150942e-05
    stderr: 3.4461047690741595e-05
    samples: 61
  tangential_outside_fraction:
    mean: 7.690272944150942e-05
    stderr: 3.4461047690741595e-05
    samples: 61
  theta_second_moment:
    mean: 1.5981774491228438
    stderr: 0.006757601244587294
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1482
    stderr: 2.693343342512376
    samples: 61
  fraction_frictionless:
    mean: 0.12645265123051094
    stderr: 0.002030558196434408
    samples: 61
  fraction_sliding:
    mean: 0.873547348769489
    stderr: 0.002030558196434408
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 2067.9901997819975
    stderr: 93.24480043923779
    samples: 61
  mean_tangential_force:
    mean: 0.2068661073405498
    stderr: 0.009317498820459352
    samples: 61
  outside_fraction:
    mean: 0.08018706877526041
    stderr: 0.0016191106731415733
    samples: 61
  tangential_outside_fraction:
    mean: 0.00027570284790386063
    stderr: 7.701399953766584e-05
    samples: 61
  theta_second_moment:
    mean: 1.8338061138763615
    stderr: 0.01042301111023971
    samples: 61
  theta_second_moment_run: 2.022998616197175
  underflow_fraction:
    mean: 0.07991136592735656
    stderr: 0.0016086486589107856
    samples: 61
mobilization:
  contacts:
    mean: 1294.72131147541
    stderr: 4.455004624110066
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
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 6.48508e-06)
  contact_stiffness: 1.0e+07
  contact_time: 5.08316e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.01"
  drag_time: 0.000555556 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 1.06689e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 886 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00997097 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.01"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "5.08316e-06"
  timestep_changes: 0 changes
  timestep_limit: 5.08316e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.63"
rheology:
  N1:
    mean: 12.946156519084662
    stderr: 13.951529311502636
    samples: 301
  N2:
    mean: -101.42746641670347
    stderr: 38.04933417114177
    samples: 301
  eta_s:
    mean: 476.93557738135286
    stderr: 24.332264123224597
    samples: 301
  eta_s_contact:
    mean: 465.1907343900223
    stderr: 24.33754066395468
    samples: 301
  eta_s_kinetic:
    mean: -0.0012997364455072484
    stderr: 0.00015854480222508743
    samples: 301
  eta_s_lubrication:
    mean: 9.1711427277758
    stderr: 0.16474047262660446
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5749999999999922
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.001219887977336823
    stderr: 6.786943098814251e-05
    samples: 301
  mean_overlap:
    mean: 0.00024335607656504393
    stderr: 1.3976602441720638e-05
    samples: 301
  particle_pressure:
    mean: 2024.2553527967882
    stderr: 126.25084422932707
    samples: 301
  shear_stress:
    mean: 476.93557738135286
    stderr: 24.332264123224597
    samples: 301
  stress_contact:
    xx:
      mean: -2048.598551070546
      stderr: 130.56448216524
      samples: 301
    xy:
      mean: 465.1907343900223
      stderr: 24.33754066395468
      samples: 301
    xz:
      mean: 15.141854466434882
      stderr: 7.389867130657008
      samples: 301
    yy:
      mean: -2062.6714427824363
      stderr: 127.9701359125936
      samples: 301
    yz:
      mean: -9.550917891112505
      stderr: 7.246725997857128
      samples: 301
    zz:
      mean: -1961.488309957966
      stderr: 121.39980692986863
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.014192013286505807
      stderr: 0.0006744668075791726
      samples: 301
    xy:
      mean: -0.0012997364455072484
      stderr: 0.00015854480222508743
      samples: 301
    xz:
      mean: -1.7074548390006453e-05
      stderr: 8.215650751791421e-05
      samples: 301
    yy:
      mean: -0.013639957886264749
      stderr: 0.0006837435198771633
      samples: 301
    yz:
      mean: -7.978116656412335e-05
      stderr: 7.764516213057864e-05
      samples: 301
    zz:
      mean: -0.012955642422377803
      stderr: 0.0007423757121940015
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.8209941724680504
      stderr: 0.248653446833042
      samples: 301
    xy:
      mean: 9.1711427277758
      stderr: 0.16474047262660446
      samples: 301
    xz:
      mean: 0.051754274586329876
      stderr: 0.13769566583032053
      samples: 301
    yy:
      mean: 0.3051889649385624
      stderr: 0.25104131982875816
      samples: 301
    yz:
      mean: -0.16239792270884745
      stderr: 0.13232562601643702
      samples: 301
    zz:
      mean: 0.5488382417056227
      stderr: 0.23161818202591722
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
      mean: 1.5749999999999922
      stderr: 4.3587154224694115e-15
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
      mean: -2049.433737256299
      stderr: 130.48443243565973
      samples: 301
    xy:
      mean: 476.93557738135286
      stderr: 24.332264123224597
      samples: 301
    xz:
      mean: 15.193591666472827
      stderr: 7.395835374152057
      samples: 301
    yy:
      mean: -2062.379893775385
      stderr: 127.91006721140928
      samples: 301
    yz:
      mean: -9.713395594987936
      stderr: 7.23570936356375
      samples: 301
    zz:
      mean: -1960.9524273586826
      stderr: 121.30782524530468
      samples: 301
run:
  dt: 5.083164752420469e-06
  events: 301
  final_strain: 7.000000764734465
  output: /work/runs/hs-work/knobs/point-0003.h5
  particle_steps_per_second: 1552288.2609470487
  particles: 500
  seed: 1
  status: complete
  steps: 1377095
  wall_seconds: 443.569353272

