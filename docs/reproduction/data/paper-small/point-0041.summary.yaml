coordination:
  Z:
    mean: 2.9701528239202646
    stderr: 0.02112852859161929
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5138972096654135
    stderr: 0.018736618770682535
    samples: 301
  Z_s0_s0:
    mean: 1.5262059074487588
    stderr: 0.014066242600791659
    samples: 301
  Z_s0_s1:
    mean: 0.9876913022166546
    stderr: 0.008616678344544213
    samples: 301
  Z_s1:
    mean: 4.216343531511874
    stderr: 0.039871520528735035
    samples: 301
  Z_s1_s0:
    mean: 2.697724004561907
    stderr: 0.023535106523158086
    samples: 301
  Z_s1_s1:
    mean: 1.5186195269499667
    stderr: 0.02751147566736403
    samples: 301
  Z_sliding:
    mean: 0.28259136212624586
    stderr: 0.005884063501844132
    samples: 301
  Z_sticking:
    mean: 2.6875614617940213
    stderr: 0.02542478929166217
    samples: 301
  Z_within_gap_min:
    mean: 4.382803986710964
    stderr: 0.009968997105627042
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 742.5382059800664
    stderr: 5.282132147904822
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.9701528239202646
    stderr: 0.02112852859161929
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5138972096654135
    stderr: 0.018736618770682535
    samples: 301
  Z_s0_s0:
    mean: 1.5262059074487588
    stderr: 0.014066242600791659
    samples: 301
  Z_s0_s1:
    mean: 0.9876913022166546
    stderr: 0.008616678344544213
    samples: 301
  Z_s1:
    mean: 4.216343531511874
    stderr: 0.039871520528735035
    samples: 301
  Z_s1_s0:
    mean: 2.697724004561907
    stderr: 0.023535106523158086
    samples: 301
  Z_s1_s1:
    mean: 1.5186195269499667
    stderr: 0.02751147566736403
    samples: 301
  Z_sliding:
    mean: 0.28259136212624586
    stderr: 0.005884063501844132
    samples: 301
  Z_sticking:
    mean: 2.6875614617940213
    stderr: 0.02542478929166217
    samples: 301
  Z_within_gap_min:
    mean: 4.382803986710964
    stderr: 0.009968997105627042
    samples: 301
  Z_without_rattlers:
    mean: 3.6646392623277366
    stderr: 0.01682678996576846
    samples: 301
  contacts:
    mean: 742.5382059800664
    stderr: 5.282132147904822
    samples: 301
  rattler_fraction:
    mean: 0.21577408637873743
    stderr: 0.0031097748175779043
    samples: 301
force_distribution:
  contacts:
    mean: 746.4262295081967
    stderr: 7.861661103704779
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.09729521327372459
    stderr: 0.0037011428919433275
    samples: 61
  fraction_sticking:
    mean: 0.9027047867262754
    stderr: 0.0037011428919433284
    samples: 61
  mean_normal_force:
    mean: 23459.212354530835
    stderr: 8795.995221469324
    samples: 61
  mean_tangential_force:
    mean: 7218.021534723806
    stderr: 2714.7408206493383
    samples: 61
  outside_fraction:
    mean: 0.002529227464610053
    stderr: 0.00026181286440384396
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004891766792563529
    stderr: 0.00017032822012408468
    samples: 61
  theta_second_moment:
    mean: 1.6469619157084079
    stderr: 0.013435653085071272
    samples: 61
  theta_second_moment_run: 15.637043981217147
  underflow_fraction:
    mean: 0.002138096630301537
    stderr: 0.0002318921547933394
    samples: 61
force_distribution_contact:
  contacts:
    mean: 746.4262295081967
    stderr: 7.861661103704779
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.09729521327372459
    stderr: 0.0037011428919433275
    samples: 61
  fraction_sticking:
    mean: 0.9027047867262754
    stderr: 0.0037011428919433284
    samples: 61
  mean_normal_force:
    mean: 23459.52956430654
    stderr: 8795.988470590437
    samples: 61
  mean_tangential_force:
    mean: 7218.021534723806
    stderr: 2714.7408206493383
    samples: 61
  outside_fraction:
    mean: 0.00039113083430851643
    stderr: 0.0001660679372620422
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004891766792563529
    stderr: 0.00017032822012408468
    samples: 61
  theta_second_moment:
    mean: 1.646796376842615
    stderr: 0.013419159555684927
    samples: 61
  theta_second_moment_run: 15.636688726324232
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1096.4262295081967
    stderr: 2.1862035132411384
    samples: 61
  fraction_frictionless:
    mean: 0.31950782450372756
    stderr: 0.006524851149576163
    samples: 61
  fraction_sliding:
    mean: 0.06513915346476791
    stderr: 0.002000980858893413
    samples: 61
  fraction_sticking:
    mean: 0.6153530220315044
    stderr: 0.007924341506459799
    samples: 61
  mean_normal_force:
    mean: 18179.593581543308
    stderr: 7575.845543240427
    samples: 61
  mean_tangential_force:
    mean: 5587.812576409711
    stderr: 2340.0606530030614
    samples: 61
  outside_fraction:
    mean: 0.17454024670320956
    stderr: 0.00398528832768687
    samples: 61
  tangential_outside_fraction:
    mean: 0.0032549268718787493
    stderr: 0.0004530578064893281
    samples: 61
  theta_second_moment:
    mean: 2.4327630029044536
    stderr: 0.0285204073099917
    samples: 61
  theta_second_moment_run: 22.969678817506974
  underflow_fraction:
    mean: 0.17028981576153085
    stderr: 0.0038231221599932842
    samples: 61
mobilization:
  contacts:
    mean: 746.4262295081967
    stderr: 7.861661103704779
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.09729521327372459
    stderr: 0.0037011428919433275
    samples: 61
  sliding_fraction:
    mean: 0.09729521327372459
    stderr: 0.0037011428919433275
    samples: 61
  sticking_fraction:
    mean: 0.9027047867262754
    stderr: 0.0037011428919433284
    samples: 61
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 9.77565e-06)
  contact_stiffness: 238795301.74125215
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 2.38795e+08 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 3.4955e-05 d_s (0.34955 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 695 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.00098e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: -26.80478615115265
    stderr: 64.60326747072695
    samples: 301
  N2:
    mean: -1582.6483822852754
    stderr: 704.1066150732677
    samples: 301
  eta_s:
    mean: 3837.0066803588866
    stderr: 1385.29771291989
    samples: 301
  eta_s_contact:
    mean: 3828.8799363261883
    stderr: 1385.309468639575
    samples: 301
  eta_s_kinetic:
    mean: -0.01104095815746148
    stderr: 0.0012372464451755713
    samples: 301
  eta_s_lubrication:
    mean: 5.700284990855306
    stderr: 0.19178947127402018
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4374999999999998
    stderr: 3.8459253727671276e-16
    samples: 301
  max_overlap:
    mean: 0.0004032877629490635
    stderr: 0.00012197609898215908
    samples: 301
  mean_overlap:
    mean: 7.725544853021277e-05
    stderr: 2.4515028704530213e-05
    samples: 301
  particle_pressure:
    mean: 9047.293368908315
    stderr: 3259.9127170878332
    samples: 301
  shear_stress:
    mean: 3837.0066803588866
    stderr: 1385.29771291989
    samples: 301
  stress_contact:
    xx:
      mean: -9591.60500427598
      stderr: 3497.269083136548
      samples: 301
    xy:
      mean: 3828.8799363261883
      stderr: 1385.309468639575
      samples: 301
    xz:
      mean: 95.32301932266608
      stderr: 54.06554039056446
      samples: 301
    yy:
      mean: -9565.968746284425
      stderr: 3490.6230150636225
      samples: 301
    yz:
      mean: 31.072768221848804
      stderr: 28.687213919695296
      samples: 301
    zz:
      mean: -7983.575771257606
      stderr: 2792.6168013386837
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.06540768304814557
      stderr: 0.004844684466849122
      samples: 301
    xy:
      mean: -0.01104095815746148
      stderr: 0.0012372464451755713
      samples: 301
    xz:
      mean: -0.00010522676909888805
      stderr: 0.0004020314402606902
      samples: 301
    yy:
      mean: -0.06502108105018282
      stderr: 0.0051570912534805525
      samples: 301
    yz:
      mean: -0.0002536329754466763
      stderr: 0.0008495421194557282
      samples: 301
    zz:
      mean: -0.062482523303596105
      stderr: 0.005790538458070254
      samples: 301
  stress_lubrication:
    xx:
      mean: -1.042275145146571
      stderr: 0.29716233682912857
      samples: 301
    xy:
      mean: 5.700284990855306
      stderr: 0.19178947127402018
      samples: 301
    xz:
      mean: -0.03416017102296832
      stderr: 0.21709516815426017
      samples: 301
    yy:
      mean: 0.1258664124483043
      stderr: 0.3333552687409546
      samples: 301
    yz:
      mean: -0.0017773185282076102
      stderr: 0.19996250442015806
      samples: 301
    zz:
      mean: 0.3787351131586354
      stderr: 0.3025724911954828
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
      mean: 1.4374999999999998
      stderr: 3.8459253727671276e-16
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
      mean: -9592.71268710417
      stderr: 3497.315138393214
      samples: 301
    xy:
      mean: 3837.0066803588866
      stderr: 1385.29771291989
      samples: 301
    xz:
      mean: 95.28875392487396
      stderr: 54.07221937287348
      samples: 301
    yy:
      mean: -9565.907900953029
      stderr: 3490.7449560453797
      samples: 301
    yz:
      mean: 31.070737270345145
      stderr: 28.630792380562717
      samples: 301
    zz:
      mean: -7983.259518667751
      stderr: 2792.6145909497977
      samples: 301
run:
  dt: 2.0804213056520186e-06
  events: 301
  final_strain: 7.000001118240678
  output: results/point-0041.h5
  particle_steps_per_second: 1452736.3391300987
  particles: 500
  seed: 1
  status: complete
  steps: 3226584
  wall_seconds: 1110.51947731

