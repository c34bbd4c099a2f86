coordination:
  Z:
    mean: 3.1153222591362137
    stderr: 0.01697593887296542
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.6630993228400777
    stderr: 0.015576674115878176
    samples: 301
  Z_s0_s0:
    mean: 1.6234954523174112
    stderr: 0.01892447653978673
    samples: 301
  Z_s0_s1:
    mean: 1.0396038705226651
    stderr: 0.005986046784853151
    samples: 301
  Z_s1:
    mean: 4.350498338870429
    stderr: 0.025351666427797296
    samples: 301
  Z_s1_s0:
    mean: 2.8395150493380257
    stderr: 0.016349948681016815
    samples: 301
  Z_s1_s1:
    mean: 1.5109832895324047
    stderr: 0.027376774772116006
    samples: 301
  Z_sliding:
    mean: 0.2790033222591364
    stderr: 0.003977345191662095
    samples: 301
  Z_sticking:
    mean: 2.8363189368770767
    stderr: 0.019392933287082338
    samples: 301
  Z_within_gap_min:
    mean: 4.275136212624588
    stderr: 0.007442442676695498
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 778.8305647840532
    stderr: 4.243984718241353
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.1153222591362137
    stderr: 0.01697593887296542
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.6630993228400777
    stderr: 0.015576674115878176
    samples: 301
  Z_s0_s0:
    mean: 1.6234954523174112
    stderr: 0.01892447653978673
    samples: 301
  Z_s0_s1:
    mean: 1.0396038705226651
    stderr: 0.005986046784853151
    samples: 301
  Z_s1:
    mean: 4.350498338870429
    stderr: 0.025351666427797296
    samples: 301
  Z_s1_s0:
    mean: 2.8395150493380257
    stderr: 0.016349948681016815
    samples: 301
  Z_s1_s1:
    mean: 1.5109832895324047
    stderr: 0.027376774772116006
    samples: 301
  Z_sliding:
    mean: 0.2790033222591364
    stderr: 0.003977345191662095
    samples: 301
  Z_sticking:
    mean: 2.8363189368770767
    stderr: 0.019392933287082338
    samples: 301
  Z_within_gap_min:
    mean: 4.275136212624588
    stderr: 0.007442442676695498
    samples: 301
  Z_without_rattlers:
    mean: 3.706094381592064
    stderr: 0.013289909135396754
    samples: 301
  contacts:
    mean: 778.8305647840532
    stderr: 4.243984718241353
    samples: 301
  rattler_fraction:
    mean: 0.18500996677740875
    stderr: 0.0027283028777099053
    samples: 301
force_distribution:
  contacts:
    mean: 779.2459016393443
    stderr: 6.034991578613603
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.08972606012086079
    stderr: 0.002935181725591965
    samples: 61
  fraction_sticking:
    mean: 0.9102739398791394
    stderr: 0.0029351817255919644
    samples: 61
  mean_normal_force:
    mean: 8761.554435482327
    stderr: 1244.8857010076329
    samples: 61
  mean_tangential_force:
    mean: 2744.7757482500883
    stderr: 366.8932138073938
    samples: 61
  outside_fraction:
    mean: 0.0016254912889852864
    stderr: 0.0002508615879654163
    samples: 61
  tangential_outside_fraction:
    mean: 0.00020905833525099393
    stderr: 6.748421617905155e-05
    samples: 61
  theta_second_moment:
    mean: 1.667078322256448
    stderr: 0.009111101620242064
    samples: 61
  theta_second_moment_run: 3.615872480175243
  underflow_fraction:
    mean: 0.0012216313943227493
    stderr: 0.0001940917080453658
    samples: 61
force_distribution_contact:
  contacts:
    mean: 779.2459016393443
    stderr: 6.034991578613603
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.08972606012086079
    stderr: 0.002935181725591965
    samples: 61
  fraction_sticking:
    mean: 0.9102739398791394
    stderr: 0.0029351817255919644
    samples: 61
  mean_normal_force:
    mean: 8761.284721074942
    stderr: 1245.1293898953058
    samples: 61
  mean_tangential_force:
    mean: 2744.7757482500883
    stderr: 366.8932138073938
    samples: 61
  outside_fraction:
    mean: 0.00040385989466253704
    stderr: 0.00011874115746249928
    samples: 61
  tangential_outside_fraction:
    mean: 0.00020905833525099393
    stderr: 6.748421617905155e-05
    samples: 61
  theta_second_moment:
    mean: 1.66705932169537
    stderr: 0.009087909827143588
    samples: 61
  theta_second_moment_run: 3.616701017565125
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1068.8852459016393
    stderr: 2.483822154656227
    samples: 61
  fraction_frictionless:
    mean: 0.27115833237722653
    stderr: 0.00498480895156846
    samples: 61
  fraction_sliding:
    mean: 0.06485271989957893
    stderr: 0.0017539643430785408
    samples: 61
  fraction_sticking:
    mean: 0.6639889477231945
    stderr: 0.005984943906158463
    samples: 61
  mean_normal_force:
    mean: 6643.892786049723
    stderr: 1026.3360582264445
    samples: 61
  mean_tangential_force:
    mean: 2076.882929767568
    stderr: 302.73809254145675
    samples: 61
  outside_fraction:
    mean: 0.14970209665100268
    stderr: 0.003047628903316072
    samples: 61
  tangential_outside_fraction:
    mean: 0.0027074525479034548
    stderr: 0.00029230220075442104
    samples: 61
  theta_second_moment:
    mean: 2.2954304310792604
    stderr: 0.0223230028269939
    samples: 61
  theta_second_moment_run: 4.95999085370398
  underflow_fraction:
    mean: 0.14672206890911038
    stderr: 0.002914025127051303
    samples: 61
mobilization:
  contacts:
    mean: 779.2459016393443
    stderr: 6.034991578613603
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.08972606012086079
    stderr: 0.002935181725591965
    samples: 61
  sliding_fraction:
    mean: 0.08972606012086079
    stderr: 0.002935181725591965
    samples: 61
  sticking_fraction:
    mean: 0.9102739398791394
    stderr: 0.0029351817255919644
    samples: 61
physics:
  box: 8.76758 x 8.76758 x 8.76758 (Lees-Edwards offset 2.50014e-05)
  contact_stiffness: 93189214.16419081
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 9.31892e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 9 changes over 10 windows of strain 0.1 until strain 1; the last window measured 4.81326e-05 d_s (0.481326 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 659 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.22867e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.57"
rheology:
  N1:
    mean: -36.25845154976563
    stderr: 48.2458740110261
    samples: 301
  N2:
    mean: -542.6333428330005
    stderr: 60.894270864757985
    samples: 301
  eta_s:
    mean: 1591.264853145287
    stderr: 189.74429600415152
    samples: 301
  eta_s_contact:
    mean: 1583.7182871608743
    stderr: 189.81513346267627
    samples: 301
  eta_s_kinetic:
    mean: -0.008741824106374921
    stderr: 0.000860151778499854
    samples: 301
  eta_s_lubrication:
    mean: 5.130307808517682
    stderr: 0.15230003733660308
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4250000000000074
    stderr: 4.6151104473205536e-15
    samples: 301
  max_overlap:
    mean: 0.00045227341114310946
    stderr: 3.856835763680474e-05
    samples: 301
  mean_overlap:
    mean: 8.456727432838795e-05
    stderr: 1.0611265011655275e-05
    samples: 301
  particle_pressure:
    mean: 3692.2478226883177
    stderr: 511.39290869792836
    samples: 301
  shear_stress:
    mean: 1591.264853145287
    stderr: 189.74429600415152
    samples: 301
  stress_contact:
    xx:
      mean: -3896.721714373921
      stderr: 538.8690027952279
      samples: 301
    xy:
      mean: 1583.7182871608743
      stderr: 189.81513346267627
      samples: 301
    xz:
      mean: -30.977231878554182
      stderr: 41.325282843814385
      samples: 301
    yy:
      mean: -3861.3608800930433
      stderr: 525.615366454368
      samples: 301
    yz:
      mean: 33.59119508354827
      stderr: 33.800149738780824
      samples: 301
    zz:
      mean: -3318.7398732813513
      stderr: 471.4248857045392
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.05375751380427918
      stderr: 0.004348154542371791
      samples: 301
    xy:
      mean: -0.008741824106374921
      stderr: 0.000860151778499854
      samples: 301
    xz:
      mean: 0.00046838729333601364
      stderr: 0.0003645237924056703
      samples: 301
    yy:
      mean: -0.05214654363760708
      stderr: 0.004439813417911416
      samples: 301
    yz:
      mean: -8.766670558022924e-05
      stderr: 0.0003071920374461526
      samples: 301
    zz:
      mean: -0.047182462784883104
      stderr: 0.004513913701189663
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5224327780993555
      stderr: 0.23692812835726249
      samples: 301
    xy:
      mean: 5.130307808517682
      stderr: 0.15230003733660308
      samples: 301
    xz:
      mean: -0.1285919015871778
      stderr: 0.1416781264041623
      samples: 301
    yy:
      mean: 0.37357352062316873
      stderr: 0.2496255686762311
      samples: 301
    yz:
      mean: 0.2093350363208295
      stderr: 0.13538134316762138
      samples: 301
    zz:
      mean: 0.3809454610769642
      stderr: 0.24036300790478735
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
      mean: 1.4250000000000074
      stderr: 4.6151104473205536e-15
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
      mean: -3897.2979046658234
      stderr: 538.845864987829
      samples: 301
    xy:
      mean: 1591.264853145287
      stderr: 189.74429600415152
      samples: 301
    xz:
      mean: -31.105355392847994
      stderr: 41.31918686765642
      samples: 301
    yy:
      mean: -3861.039453116058
      stderr: 525.6761797889907
      samples: 301
    yz:
      mean: 33.800442453163576
      stderr: 33.806878035934105
      samples: 301
    zz:
      mean: -3318.4061102830583
      stderr: 471.40895206184825
      samples: 301
run:
  dt: 3.3302846601348578e-06
  events: 301
  final_strain: 7.000002851569671
  output: results/point-0040.h5
  particle_steps_per_second: 1490270.3187448808
  particles: 500
  seed: 1
  status: complete
  steps: 2072304
  wall_seconds: 695.277888157

