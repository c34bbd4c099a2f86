coordination:
  Z:
    mean: 5.342657665332084
    stderr: 0.00950907668719455
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.7166708638842385
    stderr: 0.010065183648708316
    samples: 301
  Z_s0_s0:
    mean: 3.00388888350784
    stderr: 0.017425237064666022
    samples: 301
  Z_s0_s1:
    mean: 1.7127819803763933
    stderr: 0.005367627850044928
    samples: 301
  Z_s1:
    mean: 7.0603654485049825
    stderr: 0.01394461720509482
    samples: 301
  Z_s1_s0:
    mean: 4.699873754152825
    stderr: 0.014728770820523266
    samples: 301
  Z_s1_s1:
    mean: 2.360491694352158
    stderr: 0.02101811897817528
    samples: 301
  Z_sliding:
    mean: 5.342629269954851
    stderr: 0.009507510435429033
    samples: 301
  Z_sticking:
    mean: 2.8395377232586533e-05
    stderr: 9.921465624195029e-06
    samples: 301
  Z_within_gap_min:
    mean: 6.084973166368519
    stderr: 0.00528619859068362
    samples: 301
  Z_without_rattlers:
    mean: 5.461353691934422
    stderr: 0.02956507391311955
    samples: 301
  contacts:
    mean: 5000.72757475083
    stderr: 8.900495779214078
    samples: 301
  rattler_fraction:
    mean: 0.15829712922736164
    stderr: 0.006100204540127918
    samples: 301
coordination_frictional:
  Z:
    mean: 5.342657665332084
    stderr: 0.00950907668719455
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.7166708638842385
    stderr: 0.010065183648708316
    samples: 301
  Z_s0_s0:
    mean: 3.00388888350784
    stderr: 0.017425237064666022
    samples: 301
  Z_s0_s1:
    mean: 1.7127819803763933
    stderr: 0.005367627850044928
    samples: 301
  Z_s1:
    mean: 7.0603654485049825
    stderr: 0.01394461720509482
    samples: 301
  Z_s1_s0:
    mean: 4.699873754152825
    stderr: 0.014728770820523266
    samples: 301
  Z_s1_s1:
    mean: 2.360491694352158
    stderr: 0.02101811897817528
    samples: 301
  Z_sliding:
    mean: 5.342629269954851
    stderr: 0.009507510435429033
    samples: 301
  Z_sticking:
    mean: 2.8395377232586533e-05
    stderr: 9.921465624195029e-06
    samples: 301
  Z_within_gap_min:
    mean: 6.084973166368519
    stderr: 0.00528619859068362
    samples: 301
  Z_without_rattlers:
    mean: 5.508767961890743
    stderr: 0.008793288463029259
    samples: 301
  contacts:
    mean: 5000.72757475083
    stderr: 8.900495779214078
    samples: 301
  rattler_fraction:
    mean: 0.03525818496748726
    stderr: 0.0005098155173778895
    samples: 301
force_distribution:
  contacts:
    mean: 5008.163934426229
    stderr: 13.164979062088369
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999933445362899
    stderr: 4.666833507876001e-06
    samples: 61
  fraction_sticking:
    mean: 6.655463710291449e-06
    stderr: 4.666833507875828e-06
    samples: 61
  mean_normal_force:
    mean: 6866.435824914174
    stderr: 328.2244178798992
    samples: 61
  mean_tangential_force:
    mean: 0.686636654595771
    stderr: 0.03281595206503209
    samples: 61
  outside_fraction:
    mean: 0.00022848412024710675
    stderr: 2.313898102354527e-05
    samples: 61
  tangential_outside_fraction:
    mean: 6.864826202031584e-05
    stderr: 1.392574589150927e-05
    samples: 61
  theta_second_moment:
    mean: 1.5892784530974469
    stderr: 0.004197112757176157
    samples: 61
  theta_second_moment_run: 1.7416122561100964
  underflow_fraction:
    mean: 0.00015983585822679098
    stderr: 2.2578805766451577e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 5008.163934426229
    stderr: 13.164979062088369
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999933445362899
    stderr: 4.666833507876001e-06
    samples: 61
  fraction_sticking:
    mean: 6.655463710291449e-06
    stderr: 4.666833507875828e-06
    samples: 61
  mean_normal_force:
    mean: 6866.398564353749
    stderr: 328.15611407415054
    samples: 61
  mean_tangential_force:
    mean: 0.686636654595771
    stderr: 0.03281595206503209
    samples: 61
  outside_fraction:
    mean: 6.864826202031584e-05
    stderr: 1.392574589150927e-05
    samples: 61
  tangential_outside_fraction:
    mean: 6.864826202031584e-05
    stderr: 1.392574589150927e-05
    samples: 61
  theta_second_moment:
    mean: 1.5892808084894707
    stderr: 0.004206190420172261
    samples: 61
  theta_second_moment_run: 1.7415780147008844
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 5698.672131147541
    stderr: 7.188310511776656
    samples: 61
  fraction_frictionless:
    mean: 0.12120959181582582
    stderr: 0.001212114963606054
    samples: 61
  fraction_sliding:
    mean: 0.8787846377653126
    stderr: 0.0012129295384062184
    samples: 61
  fraction_sticking:
    mean: 5.770418861609503e-06
    stderr: 4.046197409545873e-06
    samples: 61
  mean_normal_force:
    mean: 6048.81941031646
    stderr: 297.8549976834843
    samples: 61
  mean_tangential_force:
    mean: 0.6048576688721287
    stderr: 0.029779031634757838
    samples: 61
  outside_fraction:
    mean: 0.07255786688097152
    stderr: 0.0008639840015878398
    samples: 61
  tangential_outside_fraction:
    mean: 0.00026792309605613287
    stderr: 3.417926010538218e-05
    samples: 61
  theta_second_moment:
    mean: 1.8092363352576302
    stderr: 0.005492566563574285
    samples: 61
  theta_second_moment_run: 1.9822242600398308
  underflow_fraction:
    mean: 0.0722899437849154
    stderr: 0.000853439169066777
    samples: 61
mobilization:
  contacts:
    mean: 5008.163934426229
    stderr: 13.164979062088369
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999933445362899
    stderr: 4.666833507876001e-06
    samples: 61
  sliding_fraction:
    mean: 0.9999933445362899
    stderr: 4.666833507876001e-06
    samples: 61
  sticking_fraction:
    mean: 6.655463710291449e-06
    stderr: 4.666833507875828e-06
    samples: 61
physics:
  box: 13.1281 x 13.1281 x 13.1281 (Lees-Edwards offset 3.93382e-05)
  contact_stiffness: 67181331.71123397
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 6.71813e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 6.71846e-05 d_s (0.671846 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 1628 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00994816 of a diameter
  particles: 1872 (1372 of d = 1, 500 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.635"
rheology:
  N1:
    mean: 45.43778554345009
    stderr: 22.070939579357525
    samples: 301
  N2:
    mean: -188.95818768346095
    stderr: 15.213996108942696
    samples: 301
  eta_s:
    mean: 1115.812565472917
    stderr: 37.51345677409258
    samples: 301
  eta_s_contact:
    mean: 1103.784869147345
    stderr: 37.51306790874001
    samples: 301
  eta_s_kinetic:
    mean: -0.01238098626040805
    stderr: 0.0005055729538941147
    samples: 301
  eta_s_lubrication:
    mean: 9.45257731183287
    stderr: 0.11459014823844535
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5874999999999917
    stderr: 5.640690546725121e-15
    samples: 301
  max_overlap:
    mean: 0.0005582231658368867
    stderr: 2.024308197779829e-05
    samples: 301
  mean_overlap:
    mean: 9.794814150970463e-05
    stderr: 3.627293805566544e-06
    samples: 301
  particle_pressure:
    mean: 5656.794733393476
    stderr: 220.3360249438548
    samples: 301
  shear_stress:
    mean: 1115.812565472917
    stderr: 37.51345677409258
    samples: 301
  stress_contact:
    xx:
      mean: -5688.717014287847
      stderr: 216.6697518436641
      samples: 301
    xy:
      mean: 1103.784869147345
      stderr: 37.51306790874001
      samples: 301
    xz:
      mean: 14.727650409221143
      stderr: 7.946600282459712
      samples: 301
    yy:
      mean: -5734.906915266538
      stderr: 224.790505775352
      samples: 301
    yz:
      mean: -5.170165762045485
      stderr: 10.83216254699118
      samples: 301
    zz:
      mean: -5546.0609432165775
      stderr: 220.02333062763373
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.11777449575530374
      stderr: 0.003541873708900588
      samples: 301
    xy:
      mean: -0.01238098626040805
      stderr: 0.0005055729538941147
      samples: 301
    xz:
      mean: -0.0006313776660193072
      stderr: 0.00031290186433476276
      samples: 301
    yy:
      mean: -0.11737450833831599
      stderr: 0.0029186989731973404
      samples: 301
    yz:
      mean: 5.12167473968462e-06
      stderr: 0.0003780333121496938
      samples: 301
    zz:
      mean: -0.1108983552014676
      stderr: 0.003375090978000483
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6541501420648557
      stderr: 0.18242295763928515
      samples: 301
    xy:
      mean: 9.45257731183287
      stderr: 0.11459014823844535
      samples: 301
    xz:
      mean: -0.11900137040483988
      stderr: 0.11200424391015025
      samples: 301
    yy:
      mean: 0.0975653057631541
      stderr: 0.17286544201628415
      samples: 301
    yz:
      mean: -0.1530982358458239
      stderr: 0.11372216648493144
      samples: 301
    zz:
      mean: 0.20330478612357758
      stderr: 0.18668292478202805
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
      stderr: 5.640690546725121e-15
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
      mean: -5689.488938925666
      stderr: 216.70183010518733
      samples: 301
    xy:
      mean: 1115.812565472917
      stderr: 37.51345677409258
      samples: 301
    xz:
      mean: 14.608017661150289
      stderr: 7.950410537233251
      samples: 301
    yy:
      mean: -5734.9267244691155
      stderr: 224.82238541601785
      samples: 301
    yz:
      mean: -5.323258876216567
      stderr: 10.832547267507632
      samples: 301
    zz:
      mean: -5545.968536785653
      stderr: 220.03305995175597
      samples: 301
run:
  dt: 3.922291596441723e-06
  events: 301
  final_strain: 7.000002996506273
  output: results-finite-size/point-0000.h5
  particle_steps_per_second: 1336254.9631279248
  particles: 1872
  seed: 1
  status: complete
  steps: 1745026
  wall_seconds: 2444.659711013

