coordination:
  Z:
    mean: 2.8138338870431863
    stderr: 0.023764412854627843
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.4520904816368043
    stderr: 0.022581217525403735
    samples: 301
  Z_s0_s0:
    mean: 1.5470834921845218
    stderr: 0.01641505035402572
    samples: 301
  Z_s0_s1:
    mean: 0.905006989452281
    stderr: 0.010340582363078896
    samples: 301
  Z_s1:
    mean: 3.801879307780036
    stderr: 0.03390263427561339
    samples: 301
  Z_s1_s0:
    mean: 2.4718847622353346
    stderr: 0.028243680185722958
    samples: 301
  Z_s1_s1:
    mean: 1.3299945455447026
    stderr: 0.0350586744485119
    samples: 301
  Z_sliding:
    mean: 2.609594684385383
    stderr: 0.02085629255986315
    samples: 301
  Z_sticking:
    mean: 0.2042392026578073
    stderr: 0.008079767960122225
    samples: 301
  Z_within_gap_min:
    mean: 3.8629102990033224
    stderr: 0.019230624389791888
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 703.4584717607974
    stderr: 5.94110321365697
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.8138338870431863
    stderr: 0.023764412854627843
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.4520904816368043
    stderr: 0.022581217525403735
    samples: 301
  Z_s0_s0:
    mean: 1.5470834921845218
    stderr: 0.01641505035402572
    samples: 301
  Z_s0_s1:
    mean: 0.905006989452281
    stderr: 0.010340582363078896
    samples: 301
  Z_s1:
    mean: 3.801879307780036
    stderr: 0.03390263427561339
    samples: 301
  Z_s1_s0:
    mean: 2.4718847622353346
    stderr: 0.028243680185722958
    samples: 301
  Z_s1_s1:
    mean: 1.3299945455447026
    stderr: 0.0350586744485119
    samples: 301
  Z_sliding:
    mean: 2.609594684385383
    stderr: 0.02085629255986315
    samples: 301
  Z_sticking:
    mean: 0.2042392026578073
    stderr: 0.008079767960122225
    samples: 301
  Z_within_gap_min:
    mean: 3.8629102990033224
    stderr: 0.019230624389791888
    samples: 301
  Z_without_rattlers:
    mean: 3.283726209267048
    stderr: 0.0191758461822814
    samples: 301
  contacts:
    mean: 703.4584717607974
    stderr: 5.94110321365697
    samples: 301
  rattler_fraction:
    mean: 0.23136877076411963
    stderr: 0.00531495820248007
    samples: 301
force_distribution:
  contacts:
    mean: 703.0655737704918
    stderr: 5.452700357446743
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9284738947089759
    stderr: 0.0021064312920365115
    samples: 61
  fraction_sticking:
    mean: 0.07152610529102446
    stderr: 0.002106431292036511
    samples: 61
  mean_normal_force:
    mean: 63.016984452949096
    stderr: 2.0146754391342787
    samples: 61
  mean_tangential_force:
    mean: 5.968156855103514
    stderr: 0.18207412093579003
    samples: 61
  outside_fraction:
    mean: 0.0038685953934804902
    stderr: 0.0004367082729837874
    samples: 61
  tangential_outside_fraction:
    mean: 0.0022093508651626916
    stderr: 0.00035946431576571787
    samples: 61
  theta_second_moment:
    mean: 1.9065849060178077
    stderr: 0.01999778884399092
    samples: 61
  theta_second_moment_run: 1.9661460014767955
  underflow_fraction:
    mean: 0.0012549262646659337
    stderr: 0.0001778266412516802
    samples: 61
force_distribution_contact:
  contacts:
    mean: 703.0655737704918
    stderr: 5.452700357446743
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9284738947089759
    stderr: 0.0021064312920365115
    samples: 61
  fraction_sticking:
    mean: 0.07152610529102446
    stderr: 0.002106431292036511
    samples: 61
  mean_normal_force:
    mean: 63.01364715728416
    stderr: 2.0051333682551173
    samples: 61
  mean_tangential_force:
    mean: 5.968156855103514
    stderr: 0.18207412093579003
    samples: 61
  outside_fraction:
    mean: 0.0026367445970993464
    stderr: 0.0003935918180419199
    samples: 61
  tangential_outside_fraction:
    mean: 0.0022093508651626916
    stderr: 0.00035946431576571787
    samples: 61
  theta_second_moment:
    mean: 1.904833217907217
    stderr: 0.01983736838590327
    samples: 61
  theta_second_moment_run: 1.9646927064622524
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 965.3934426229508
    stderr: 3.9266979303610277
    samples: 61
  fraction_frictionless:
    mean: 0.2719956166417083
    stderr: 0.003965325776499569
    samples: 61
  fraction_sliding:
    mean: 0.6758481806026944
    stderr: 0.0029355000047007183
    samples: 61
  fraction_sticking:
    mean: 0.052156202755597666
    stderr: 0.0016934418411490046
    samples: 61
  mean_normal_force:
    mean: 45.98212611591971
    stderr: 1.62268021029656
    samples: 61
  mean_tangential_force:
    mean: 4.355325962243731
    stderr: 0.14691529386953409
    samples: 61
  outside_fraction:
    mean: 0.18945960573773266
    stderr: 0.0032931471923886876
    samples: 61
  tangential_outside_fraction:
    mean: 0.0076485089027397415
    stderr: 0.0005270322359945447
    samples: 61
  theta_second_moment:
    mean: 2.7022639701049918
    stderr: 0.0377540149396011
    samples: 61
  theta_second_moment_run: 2.770764666040526
  underflow_fraction:
    mean: 0.18070980298829017
    stderr: 0.0029855151622991795
    samples: 61
mobilization:
  contacts:
    mean: 703.0655737704918
    stderr: 5.452700357446743
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9284738947089759
    stderr: 0.0021064312920365115
    samples: 61
  sliding_fraction:
    mean: 0.9284738947089759
    stderr: 0.0021064312920365115
    samples: 61
  sticking_fraction:
    mean: 0.07152610529102446
    stderr: 0.002106431292036511
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 6.52449e-05)
  contact_stiffness: 622693.0714461649
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 622693 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 2 changes over 10 windows of strain 0.1 until strain 1; the last window measured 9.75466e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 248 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.64998e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.54"
rheology:
  N1:
    mean: -1.6136492521377641
    stderr: 0.48023179298428875
    samples: 301
  N2:
    mean: -6.410381705597108
    stderr: 0.47300576296207064
    samples: 301
  eta_s:
    mean: 23.260580275839622
    stderr: 0.4130682299674206
    samples: 301
  eta_s_contact:
    mean: 15.619236209385262
    stderr: 0.41324972327584686
    samples: 301
  eta_s_kinetic:
    mean: 0.0007908295757755568
    stderr: 4.213892862227278e-05
    samples: 301
  eta_s_lubrication:
    mean: 5.290553236878597
    stderr: 0.035398684989479685
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3500000000000059
    stderr: 3.589530347915986e-15
    samples: 301
  max_overlap:
    mean: 0.0006551956650327036
    stderr: 2.366006941537965e-05
    samples: 301
  mean_overlap:
    mean: 0.00010145177549272042
    stderr: 2.3371937011141455e-06
    samples: 301
  particle_pressure:
    mean: 24.51603222121421
    stderr: 0.6924832350897179
    samples: 301
  shear_stress:
    mean: 23.260580275839622
    stderr: 0.4130682299674206
    samples: 301
  stress_contact:
    xx:
      mean: -27.0228093382877
      stderr: 0.879974109284724
      samples: 301
    xy:
      mean: 15.619236209385262
      stderr: 0.41324972327584686
      samples: 301
    xz:
      mean: -0.2519408837473705
      stderr: 0.18341217269352644
      samples: 301
    yy:
      mean: -26.366344349765484
      stderr: 0.7118963099495235
      samples: 301
    yz:
      mean: -0.029465658529489652
      stderr: 0.2149735914030977
      samples: 301
    zz:
      mean: -20.144526365722083
      stderr: 0.8433591033484379
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.0034495298371385492
      stderr: 0.00011365907829407499
      samples: 301
    xy:
      mean: 0.0007908295757755568
      stderr: 4.213892862227278e-05
      samples: 301
    xz:
      mean: 4.803165172357351e-05
      stderr: 4.4707833402331755e-05
      samples: 301
    yy:
      mean: -0.0036158155030490587
      stderr: 7.595184169404178e-05
      samples: 301
    yz:
      mean: -2.4811171458148013e-05
      stderr: 3.778848269186146e-05
      samples: 301
    zz:
      mean: -0.0023211153872896425
      stderr: 7.361628425584191e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7023334230469251
      stderr: 0.08755273517055058
      samples: 301
    xy:
      mean: 5.290553236878597
      stderr: 0.035398684989479685
      samples: 301
    xz:
      mean: -0.005513247542589982
      stderr: 0.03288364602343022
      samples: 301
    yy:
      mean: 0.2550171262345413
      stderr: 0.06724622910402432
      samples: 301
    yz:
      mean: 0.019655615002333857
      stderr: 0.029467380467401095
      samples: 301
    zz:
      mean: 0.4422861476724803
      stderr: 0.06751219818229402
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
      mean: 1.3500000000000059
      stderr: 3.589530347915986e-15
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
      mean: -27.728592291171772
      stderr: 0.910369458377269
      samples: 301
    xy:
      mean: 23.260580275839622
      stderr: 0.4130682299674206
      samples: 301
    xz:
      mean: -0.25740609963823724
      stderr: 0.2268518961425996
      samples: 301
    yy:
      mean: -26.114943039034014
      stderr: 0.7380162810997146
      samples: 301
    yz:
      mean: -0.009834854698613917
      stderr: 0.22370752133302899
      samples: 301
    zz:
      mean: -19.70456133343689
      stderr: 0.8687056677639676
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0010.h5
  particle_steps_per_second: 1526082.7471328534
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 107.483031512

