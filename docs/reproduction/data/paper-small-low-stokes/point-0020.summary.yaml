coordination:
  Z:
    mean: 2.5859337748344395
    stderr: 0.011616960196674596
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.2413418738464888
    stderr: 0.01178442954503511
    samples: 151
  Z_s0_s0:
    mean: 1.402887851481923
    stderr: 0.012545693344541366
    samples: 151
  Z_s0_s1:
    mean: 0.8384540223645641
    stderr: 0.006395149975286851
    samples: 151
  Z_s1:
    mean: 3.527132549174656
    stderr: 0.018631596999386706
    samples: 151
  Z_s1_s0:
    mean: 2.2901057625778387
    stderr: 0.017467349932499893
    samples: 151
  Z_s1_s1:
    mean: 1.2370267865968168
    stderr: 0.01901864099315581
    samples: 151
  Z_sliding:
    mean: 0.3734834437086093
    stderr: 0.006725444923849673
    samples: 151
  Z_sticking:
    mean: 2.212450331125827
    stderr: 0.01377500366809698
    samples: 151
  Z_within_gap_min:
    mean: 3.3923178807947005
    stderr: 0.010355759482107658
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 646.4834437086092
    stderr: 2.9042400491686426
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 2.5859337748344395
    stderr: 0.011616960196674596
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.2413418738464888
    stderr: 0.01178442954503511
    samples: 151
  Z_s0_s0:
    mean: 1.402887851481923
    stderr: 0.012545693344541366
    samples: 151
  Z_s0_s1:
    mean: 0.8384540223645641
    stderr: 0.006395149975286851
    samples: 151
  Z_s1:
    mean: 3.527132549174656
    stderr: 0.018631596999386706
    samples: 151
  Z_s1_s0:
    mean: 2.2901057625778387
    stderr: 0.017467349932499893
    samples: 151
  Z_s1_s1:
    mean: 1.2370267865968168
    stderr: 0.01901864099315581
    samples: 151
  Z_sliding:
    mean: 0.3734834437086093
    stderr: 0.006725444923849673
    samples: 151
  Z_sticking:
    mean: 2.212450331125827
    stderr: 0.01377500366809698
    samples: 151
  Z_within_gap_min:
    mean: 3.3923178807947005
    stderr: 0.010355759482107658
    samples: 151
  Z_without_rattlers:
    mean: 3.116445405121746
    stderr: 0.009297352650357107
    samples: 151
  contacts:
    mean: 646.4834437086092
    stderr: 2.9042400491686426
    samples: 151
  rattler_fraction:
    mean: 0.25438410596026506
    stderr: 0.003242283916421222
    samples: 151
force_distribution:
  contacts:
    mean: 647.9354838709677
    stderr: 3.732143286866276
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.14190174182499524
    stderr: 0.00627196847346115
    samples: 31
  fraction_sticking:
    mean: 0.8580982581750047
    stderr: 0.006271968473461153
    samples: 31
  mean_normal_force:
    mean: 215.48995113811338
    stderr: 10.828812675728615
    samples: 31
  mean_tangential_force:
    mean: 79.41647083412442
    stderr: 3.166006726263867
    samples: 31
  outside_fraction:
    mean: 0.0014059730118225276
    stderr: 0.00026501257668525686
    samples: 31
  tangential_outside_fraction:
    mean: 0.0005998784171693149
    stderr: 0.00041350578870289715
    samples: 31
  theta_second_moment:
    mean: 1.7998590762771092
    stderr: 0.03250530264710905
    samples: 31
  theta_second_moment_run: 1.9139416665247424
  underflow_fraction:
    mean: 0.000650021499441249
    stderr: 0.0001737738463032765
    samples: 31
force_distribution_contact:
  contacts:
    mean: 647.9354838709677
    stderr: 3.732143286866276
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.14190174182499524
    stderr: 0.00627196847346115
    samples: 31
  fraction_sticking:
    mean: 0.8580982581750047
    stderr: 0.006271968473461153
    samples: 31
  mean_normal_force:
    mean: 215.5630490384347
    stderr: 10.833343299247083
    samples: 31
  mean_tangential_force:
    mean: 79.41647083412442
    stderr: 3.166006726263867
    samples: 31
  outside_fraction:
    mean: 0.0007559515123812786
    stderr: 0.0003130316766029052
    samples: 31
  tangential_outside_fraction:
    mean: 0.0005998784171693149
    stderr: 0.00041350578870289715
    samples: 31
  theta_second_moment:
    mean: 1.7997489601037548
    stderr: 0.03246272291656358
    samples: 31
  theta_second_moment_run: 1.9136457118930867
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 847.741935483871
    stderr: 3.456011667995874
    samples: 31
  fraction_frictionless:
    mean: 0.23576710560199235
    stderr: 0.0023874884442587146
    samples: 31
  fraction_sliding:
    mean: 0.1083199750537783
    stderr: 0.004669068481832277
    samples: 31
  fraction_sticking:
    mean: 0.655912919344229
    stderr: 0.006205187151718897
    samples: 31
  mean_normal_force:
    mean: 165.13813054994355
    stderr: 8.711809823151306
    samples: 31
  mean_tangential_force:
    mean: 60.777226785044085
    stderr: 2.5071649934003273
    samples: 31
  outside_fraction:
    mean: 0.15052568918871728
    stderr: 0.003077496556692856
    samples: 31
  tangential_outside_fraction:
    mean: 0.003520947566339406
    stderr: 0.0005618862745955403
    samples: 31
  theta_second_moment:
    mean: 2.3694785210337583
    stderr: 0.04762099288965045
    samples: 31
  theta_second_moment_run: 2.5143080097868964
  underflow_fraction:
    mean: 0.1461617800813716
    stderr: 0.002804426170004548
    samples: 31
mobilization:
  contacts:
    mean: 647.9354838709677
    stderr: 3.732143286866276
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.14190174182499524
    stderr: 0.00627196847346115
    samples: 31
  sliding_fraction:
    mean: 0.14190174182499524
    stderr: 0.00627196847346115
    samples: 31
  sticking_fraction:
    mean: 0.8580982581750047
    stderr: 0.006271968473461153
    samples: 31
physics:
  box: 9.159 x 9.159 x 9.159 (Lees-Edwards offset 1.20769e-05)
  contact_stiffness: 1502348.9515778993
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.50235e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000256664 d_s (2.56664 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 6.55721e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 178 times so far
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
    mean: -3.706832562039298
    stderr: 1.7210444320476745
    samples: 151
  N2:
    mean: -20.87734895580379
    stderr: 1.2353672586007134
    samples: 151
  eta_s:
    mean: 53.96547007409408
    stderr: 1.353666751864667
    samples: 151
  eta_s_contact:
    mean: 48.382051073757154
    stderr: 1.3616074177296908
    samples: 151
  eta_s_kinetic:
    mean: 3.8137655367610825e-05
    stderr: 1.6092878664968988e-05
    samples: 151
  eta_s_lubrication:
    mean: 3.333380862681558
    stderr: 0.06366261927413325
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.2499999999999998
    stderr: 1.2819751242557092e-16
    samples: 151
  max_overlap:
    mean: 0.0007833807700205972
    stderr: 3.627375988575265e-05
    samples: 151
  mean_overlap:
    mean: 0.0001394289052487484
    stderr: 3.899617893521576e-06
    samples: 151
  particle_pressure:
    mean: 69.0491890522283
    stderr: 2.2380638736351
    samples: 151
  shear_stress:
    mean: 53.96547007409408
    stderr: 1.353666751864667
    samples: 151
  stress_contact:
    xx:
      mean: -77.83773331346069
      stderr: 2.5839252105597055
      samples: 151
    xy:
      mean: 48.382051073757154
      stderr: 1.3616074177296908
      samples: 151
    xz:
      mean: 0.15295724572807987
      stderr: 0.6499791316590023
      samples: 151
    yy:
      mean: -74.99787839007367
      stderr: 2.3856675036775323
      samples: 151
    yz:
      mean: -0.9931514462547514
      stderr: 0.6260881100480256
      samples: 151
    zz:
      mean: -54.15497528998496
      stderr: 1.832842786212736
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0004426278950376047
      stderr: 1.1632813178762116e-05
      samples: 151
    xy:
      mean: 3.8137655367610825e-05
      stderr: 1.6092878664968988e-05
      samples: 151
    xz:
      mean: -2.2776954580378823e-06
      stderr: 7.608329378989948e-06
      samples: 151
    yy:
      mean: -0.0004416526931998075
      stderr: 1.2562989846610034e-05
      samples: 151
    yz:
      mean: 6.920826500618021e-06
      stderr: 7.00424203191666e-06
      samples: 151
    zz:
      mean: -0.00032644544930351645
      stderr: 1.046505583018524e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.6413511375000921
      stderr: 0.08985662883990962
      samples: 151
    xy:
      mean: 3.333380862681558
      stderr: 0.06366261927413325
      samples: 151
    xz:
      mean: 0.013318259756686344
      stderr: 0.04160756575380194
      samples: 151
    yy:
      mean: 0.2256255259503323
      stderr: 0.10672816376655896
      samples: 151
    yz:
      mean: 0.04935369972706623
      stderr: 0.059798006426282864
      samples: 151
    zz:
      mean: 0.2599561744215631
      stderr: 0.07052818138283766
      samples: 151
  stress_solvent:
    xx:
      mean: 0
      stderr: 0
      samples: 151
    xy:
      mean: 1
      stderr: 0
      samples: 151
    xz:
      mean: 0
      stderr: 0
      samples: 151
    yy:
      mean: 0
      stderr: 0
      samples: 151
    yz:
      mean: 0
      stderr: 0
      samples: 151
    zz:
      mean: 0
      stderr: 0
      samples: 151
  stress_stresslet:
    xx:
      mean: 0
      stderr: 0
      samples: 151
    xy:
      mean: 1.2499999999999998
      stderr: 1.2819751242557092e-16
      samples: 151
    xz:
      mean: 0
      stderr: 0
      samples: 151
    yy:
      mean: 0
      stderr: 0
      samples: 151
    yz:
      mean: 0
      stderr: 0
      samples: 151
    zz:
      mean: 0
      stderr: 0
      samples: 151
  stress_total:
    xx:
      mean: -78.47952707885581
      stderr: 2.6132070558124116
      samples: 151
    xy:
      mean: 53.96547007409408
      stderr: 1.353666751864667
      samples: 151
    xz:
      mean: 0.1662732277893082
      stderr: 0.6491071197037792
      samples: 151
    yy:
      mean: -74.77269451681643
      stderr: 2.4226400084091435
      samples: 151
    yz:
      mean: -0.9437908257011832
      stderr: 0.611631844796044
      samples: 151
    zz:
      mean: -53.895345561012675
      stderr: 1.8681111299542994
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0020.h5
  particle_steps_per_second: 3280294.4139159243
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 457.179542677

