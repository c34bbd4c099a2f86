coordination:
  Z:
    mean: 5.319215946843856
    stderr: 0.026197610384114674
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.684802933754518
    stderr: 0.03977834947500006
    samples: 301
  Z_s0_s0:
    mean: 2.95156400341303
    stderr: 0.02629393209848826
    samples: 301
  Z_s0_s1:
    mean: 1.733238930341485
    stderr: 0.017278332061958578
    samples: 301
  Z_s1:
    mean: 7.052015669162491
    stderr: 0.03491080561997159
    samples: 301
  Z_s1_s0:
    mean: 4.7340705112312165
    stderr: 0.0471930562289319
    samples: 301
  Z_s1_s1:
    mean: 2.3179451579312715
    stderr: 0.027807185020693046
    samples: 301
  Z_sliding:
    mean: 5.319176079734222
    stderr: 0.026186787739663438
    samples: 301
  Z_sticking:
    mean: 3.9867109634551495e-05
    stderr: 2.294043388921205e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.064385382059799
    stderr: 0.013170107856759903
    samples: 301
  Z_without_rattlers:
    mean: 5.168710640668159
    stderr: 0.12097670609959352
    samples: 301
  contacts:
    mean: 1329.8039867109635
    stderr: 6.549402596028677
    samples: 301
  rattler_fraction:
    mean: 0.210139534883721
    stderr: 0.02060604988012502
    samples: 301
coordination_frictional:
  Z:
    mean: 5.319215946843856
    stderr: 0.026197610384114674
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.684802933754518
    stderr: 0.03977834947500006
    samples: 301
  Z_s0_s0:
    mean: 2.95156400341303
    stderr: 0.02629393209848826
    samples: 301
  Z_s0_s1:
    mean: 1.733238930341485
    stderr: 0.017278332061958578
    samples: 301
  Z_s1:
    mean: 7.052015669162491
    stderr: 0.03491080561997159
    samples: 301
  Z_s1_s0:
    mean: 4.7340705112312165
    stderr: 0.0471930562289319
    samples: 301
  Z_s1_s1:
    mean: 2.3179451579312715
    stderr: 0.027807185020693046
    samples: 301
  Z_sliding:
    mean: 5.319176079734222
    stderr: 0.026186787739663438
    samples: 301
  Z_sticking:
    mean: 3.9867109634551495e-05
    stderr: 2.294043388921205e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.064385382059799
    stderr: 0.013170107856759903
    samples: 301
  Z_without_rattlers:
    mean: 5.4835826077443715
    stderr: 0.023275063780140392
    samples: 301
  contacts:
    mean: 1329.8039867109635
    stderr: 6.549402596028677
    samples: 301
  rattler_fraction:
    mean: 0.03544850498338874
    stderr: 0.001027591182597555
    samples: 301
force_distribution:
  contacts:
    mean: 1327.377049180328
    stderr: 6.733770996137553
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999880601291895
    stderr: 1.1939870810597546e-05
    samples: 61
  fraction_sticking:
    mean: 1.193987081059783e-05
    stderr: 1.1939870810597819e-05
    samples: 61
  mean_normal_force:
    mean: 6055.238180571577
    stderr: 597.3437964722425
    samples: 61
  mean_tangential_force:
    mean: 0.6055271608141769
    stderr: 0.05973103595128594
    samples: 61
  outside_fraction:
    mean: 0.0004346305450197932
    stderr: 8.63311219096512e-05
    samples: 61
  tangential_outside_fraction:
    mean: 7.401558913927086e-05
    stderr: 3.4083372767995066e-05
    samples: 61
  theta_second_moment:
    mean: 1.5925267445104303
    stderr: 0.006239900572830966
    samples: 61
  theta_second_moment_run: 2.143290358265574
  underflow_fraction:
    mean: 0.0003606149558805224
    stderr: 7.886707369727429e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1327.377049180328
    stderr: 6.733770996137553
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999880601291895
    stderr: 1.1939870810597546e-05
    samples: 61
  fraction_sticking:
    mean: 1.193987081059783e-05
    stderr: 1.1939870810597819e-05
    samples: 61
  mean_normal_force:
    mean: 6055.290244050207
    stderr: 597.3169696310586
    samples: 61
  mean_tangential_force:
    mean: 0.6055271608141769
    stderr: 0.05973103595128594
    samples: 61
  outside_fraction:
    mean: 7.401558913927086e-05
    stderr: 3.4083372767995066e-05
    samples: 61
  tangential_outside_fraction:
    mean: 7.401558913927086e-05
    stderr: 3.4083372767995066e-05
    samples: 61
  theta_second_moment:
    mean: 1.5924804370250822
    stderr: 0.006232510634384147
    samples: 61
  theta_second_moment_run: 2.143186805142565
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1515.1967213114754
    stderr: 4.175695072592265
    samples: 61
  fraction_frictionless:
    mean: 0.12414327316111576
    stderr: 0.0025440383356463946
    samples: 61
  fraction_sliding:
    mean: 0.8758460609686025
    stderr: 0.0025390849399186417
    samples: 61
  fraction_sticking:
    mean: 1.0665870281685635e-05
    stderr: 1.066587028168564e-05
    samples: 61
  mean_normal_force:
    mean: 5355.428596259976
    stderr: 545.9152186429595
    samples: 61
  mean_tangential_force:
    mean: 0.5355033709144212
    stderr: 0.054579653133139755
    samples: 61
  outside_fraction:
    mean: 0.07514057226867875
    stderr: 0.001598300063800547
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003356319108009124
    stderr: 7.216197670253721e-05
    samples: 61
  theta_second_moment:
    mean: 1.819951166676261
    stderr: 0.01083760808979394
    samples: 61
  theta_second_moment_run: 2.446858883763921
  underflow_fraction:
    mean: 0.07479410529996444
    stderr: 0.0015867524632495783
    samples: 61
mobilization:
  contacts:
    mean: 1327.377049180328
    stderr: 6.733770996137553
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999880601291895
    stderr: 1.1939870810597546e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999880601291895
    stderr: 1.1939870810597546e-05
    samples: 61
  sticking_fraction:
    mean: 1.193987081059783e-05
    stderr: 1.1939870810597819e-05
    samples: 61
physics:
  box: 8.4576 x 8.4576 x 8.4576 (Lees-Edwards offset 5.86234e-06)
  contact_damping: "damping ratio 0.172814, restitution 0.576255 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 5.0e+07
  contact_time: 4.54652e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 1297 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00994516 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "4.54652e-06"
  timestep_changes: 0 changes
  timestep_limit: 4.54652e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.635"
rheology:
  N1:
    mean: -21.058904850961227
    stderr: 67.80539320389448
    samples: 301
  N2:
    mean: -170.61016891115952
    stderr: 70.37597402966739
    samples: 301
  eta_s:
    mean: 1091.988860413789
    stderr: 92.72327840336898
    samples: 301
  eta_s_contact:
    mean: 1079.87555592769
    stderr: 92.6194351468743
    samples: 301
  eta_s_kinetic:
    mean: -0.011977184957450884
    stderr: 0.0006939716501435912
    samples: 301
  eta_s_lubrication:
    mean: 9.537781671057932
    stderr: 0.21287189380413882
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
    mean: 0.0006593433069026367
    stderr: 6.550386837939275e-05
    samples: 301
  mean_overlap:
    mean: 0.00012977023639090576
    stderr: 1.287189791953347e-05
    samples: 301
  particle_pressure:
    mean: 5624.316329115418
    stderr: 593.7300315735324
    samples: 301
  shear_stress:
    mean: 1091.988860413789
    stderr: 92.72327840336898
    samples: 301
  stress_contact:
    xx:
      mean: -5694.465018071325
      stderr: 590.0697665554849
      samples: 301
    xy:
      mean: 1079.87555592769
      stderr: 92.6194351468743
      samples: 301
    xz:
      mean: 22.49876405510066
      stderr: 14.380916733188297
      samples: 301
    yy:
      mean: -5673.636880396583
      stderr: 618.0436699108117
      samples: 301
    yz:
      mean: -11.386507589105182
      stderr: 26.771152963387763
      samples: 301
    zz:
      mean: -5503.862239149774
      stderr: 575.0969310131619
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.11412859673379436
      stderr: 0.009543089041320578
      samples: 301
    xy:
      mean: -0.011977184957450884
      stderr: 0.0006939716501435912
      samples: 301
    xz:
      mean: 0.00011497514696356978
      stderr: 0.0006477773536126599
      samples: 301
    yy:
      mean: -0.11268684753487684
      stderr: 0.008937760974200628
      samples: 301
    yz:
      mean: 0.0006880193185754172
      stderr: 0.0006422516315584803
      samples: 301
    zz:
      mean: -0.10600921359478159
      stderr: 0.008710689062561732
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6465086517189552
      stderr: 0.35214156039183264
      samples: 301
    xy:
      mean: 9.537781671057932
      stderr: 0.21287189380413882
      samples: 301
    xz:
      mean: -0.10002910113588286
      stderr: 0.2122386619532339
      samples: 301
    yy:
      mean: -0.4171832247014193
      stderr: 0.3611034601168426
      samples: 301
    yz:
      mean: -0.031109570178555788
      stderr: 0.2203687954489309
      samples: 301
    zz:
      mean: 0.4116668057126667
      stderr: 0.38579185836152663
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
      mean: -5695.22565531978
      stderr: 590.0406012782823
      samples: 301
    xy:
      mean: 1091.988860413789
      stderr: 92.72327840336898
      samples: 301
    xz:
      mean: 22.39884992911174
      stderr: 14.385996520754752
      samples: 301
    yy:
      mean: -5674.166750468813
      stderr: 618.2425425865919
      samples: 301
    yz:
      mean: -11.416929139965177
      stderr: 26.674937597375777
      samples: 301
    zz:
      mean: -5503.5565815576565
      stderr: 575.1020066809906
      samples: 301
run:
  dt: 4.546520770897222e-06
  events: 301
  final_strain: 7.000000693183429
  output: build/multiple-timestep-fixed/point-0001.h5
  particle_steps_per_second: 931669.7878024816
  particles: 500
  seed: 1
  status: complete
  steps: 1539639
  wall_seconds: 826.27934283

