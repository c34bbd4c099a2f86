coordination:
  Z:
    mean: 3.637382059800664
    stderr: 0.020754840469931275
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1549207559501116
    stderr: 0.01977413021973309
    samples: 301
  Z_s0_s0:
    mean: 1.9575912713541392
    stderr: 0.015031071160928902
    samples: 301
  Z_s0_s1:
    mean: 1.1973294845959728
    stderr: 0.00780357043813316
    samples: 301
  Z_s1:
    mean: 4.9551495016611256
    stderr: 0.034989001152470674
    samples: 301
  Z_s1_s0:
    mean: 3.270317845986017
    stderr: 0.02131422970415474
    samples: 301
  Z_s1_s1:
    mean: 1.6848316556751122
    stderr: 0.014672954655856538
    samples: 301
  Z_sliding:
    mean: 0.8593621262458476
    stderr: 0.007602954445995082
    samples: 301
  Z_sticking:
    mean: 2.778019933554819
    stderr: 0.025295763310158467
    samples: 301
  Z_within_gap_min:
    mean: 4.577807308970099
    stderr: 0.011028302278510697
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 909.3455149501661
    stderr: 5.18871011748282
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.637382059800664
    stderr: 0.020754840469931275
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1549207559501116
    stderr: 0.01977413021973309
    samples: 301
  Z_s0_s0:
    mean: 1.9575912713541392
    stderr: 0.015031071160928902
    samples: 301
  Z_s0_s1:
    mean: 1.1973294845959728
    stderr: 0.00780357043813316
    samples: 301
  Z_s1:
    mean: 4.9551495016611256
    stderr: 0.034989001152470674
    samples: 301
  Z_s1_s0:
    mean: 3.270317845986017
    stderr: 0.02131422970415474
    samples: 301
  Z_s1_s1:
    mean: 1.6848316556751122
    stderr: 0.014672954655856538
    samples: 301
  Z_sliding:
    mean: 0.8593621262458476
    stderr: 0.007602954445995082
    samples: 301
  Z_sticking:
    mean: 2.778019933554819
    stderr: 0.025295763310158467
    samples: 301
  Z_within_gap_min:
    mean: 4.577807308970099
    stderr: 0.011028302278510697
    samples: 301
  Z_without_rattlers:
    mean: 4.05704074952117
    stderr: 0.01664370754957176
    samples: 301
  contacts:
    mean: 909.3455149501661
    stderr: 5.18871011748282
    samples: 301
  rattler_fraction:
    mean: 0.1274883720930232
    stderr: 0.0029852061234265878
    samples: 301
force_distribution:
  contacts:
    mean: 912.5573770491803
    stderr: 5.788388496847014
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.23553052421144682
    stderr: 0.003449141491517612
    samples: 61
  fraction_sticking:
    mean: 0.7644694757885535
    stderr: 0.0034491414915176146
    samples: 61
  mean_normal_force:
    mean: 6674.100456225487
    stderr: 557.0253700669501
    samples: 61
  mean_tangential_force:
    mean: 1674.6344359295122
    stderr: 136.79886895635988
    samples: 61
  outside_fraction:
    mean: 0.0013237590337984615
    stderr: 0.00015207797358504185
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003074955722264803
    stderr: 8.22302295469336e-05
    samples: 61
  theta_second_moment:
    mean: 1.7488356067706474
    stderr: 0.008650064282899678
    samples: 61
  theta_second_moment_run: 2.440164683749373
  underflow_fraction:
    mean: 0.0009816024425946728
    stderr: 0.000124563199461282
    samples: 61
force_distribution_contact:
  contacts:
    mean: 912.5573770491803
    stderr: 5.788388496847014
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.23553052421144682
    stderr: 0.003449141491517612
    samples: 61
  fraction_sticking:
    mean: 0.7644694757885535
    stderr: 0.0034491414915176146
    samples: 61
  mean_normal_force:
    mean: 6675.840879120305
    stderr: 557.0490873333024
    samples: 61
  mean_tangential_force:
    mean: 1674.6344359295122
    stderr: 136.79886895635988
    samples: 61
  outside_fraction:
    mean: 0.00034215659120378854
    stderr: 8.84349954257925e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0003074955722264803
    stderr: 8.22302295469336e-05
    samples: 61
  theta_second_moment:
    mean: 1.7481010223963558
    stderr: 0.008621843151638794
    samples: 61
  theta_second_moment_run: 2.4394115708228252
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1145.5245901639344
    stderr: 3.194802333097766
    samples: 61
  fraction_frictionless:
    mean: 0.2035541706043071
    stderr: 0.0036994296969130483
    samples: 61
  fraction_sliding:
    mean: 0.18726024175501071
    stderr: 0.002371804789869496
    samples: 61
  fraction_sticking:
    mean: 0.6091855876406822
    stderr: 0.004958666009220218
    samples: 61
  mean_normal_force:
    mean: 5394.488431939539
    stderr: 468.9778726022832
    samples: 61
  mean_tangential_force:
    mean: 1352.9259000473637
    stderr: 115.2724849334537
    samples: 61
  outside_fraction:
    mean: 0.1119716459165191
    stderr: 0.0024043179515728834
    samples: 61
  tangential_outside_fraction:
    mean: 0.0022019979290558442
    stderr: 0.0002743190569438058
    samples: 61
  theta_second_moment:
    mean: 2.1971913472234212
    stderr: 0.015258390298799218
    samples: 61
  theta_second_moment_run: 3.0619240475055345
  underflow_fraction:
    mean: 0.10971799124284563
    stderr: 0.002317371331680876
    samples: 61
mobilization:
  contacts:
    mean: 912.5573770491803
    stderr: 5.788388496847014
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.23553052421144682
    stderr: 0.003449141491517612
    samples: 61
  sliding_fraction:
    mean: 0.23553052421144682
    stderr: 0.003449141491517612
    samples: 61
  sticking_fraction:
    mean: 0.7644694757885535
    stderr: 0.0034491414915176146
    samples: 61
physics:
  box: 8.7169 x 8.7169 x 8.7169 (Lees-Edwards offset 6.37093e-05)
  contact_damping: "damping ratio 0.184221, restitution 0.554979 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 4.4e+07
  contact_time: 4.84661e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact, lubrication (touching pairs) on 5 substeps of 4.26757e-06 (at most 4.84661e-06) per step of 2.13378e-05; drag, lubrication (pairs apart) once per step"
  neighbour_list: Verlet list, skin 0.15, built 566 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.96257e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of the terms on the substeps: contact, the touching pairs of the lubrication)"
  substeps: 5
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.58"
rheology:
  N1:
    mean: -59.408820455780045
    stderr: 77.12303169913551
    samples: 301
  N2:
    mean: -477.49673153815206
    stderr: 71.35176174675665
    samples: 301
  eta_s:
    mean: 1589.845614751265
    stderr: 186.99319870650686
    samples: 301
  eta_s_contact:
    mean: 1582.2393435652357
    stderr: 187.0230909117871
    samples: 301
  eta_s_kinetic:
    mean: -0.003974775166424641
    stderr: 0.000515294315617582
    samples: 301
  eta_s_lubrication:
    mean: 5.160245961196042
    stderr: 0.11881266601120721
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4499999999999926
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0008801578664159592
    stderr: 0.000107695518897947
    samples: 301
  mean_overlap:
    mean: 0.00015758017899375368
    stderr: 1.8772989921303382e-05
    samples: 301
  particle_pressure:
    mean: 3826.264481172023
    stderr: 493.9602887960225
    samples: 301
  shear_stress:
    mean: 1589.845614751265
    stderr: 186.99319870650686
    samples: 301
  stress_contact:
    xx:
      mean: -4024.360568362753
      stderr: 507.00166558170633
      samples: 301
    xy:
      mean: 1582.2393435652357
      stderr: 187.0230909117871
      samples: 301
    xz:
      mean: 7.959387618269
      stderr: 26.772657615646267
      samples: 301
    yy:
      mean: -3965.8993508692024
      stderr: 515.3230926273263
      samples: 301
    yz:
      mean: 6.6745001968141535
      stderr: 29.969482045136285
      samples: 301
    zz:
      mean: -3488.475220608057
      stderr: 461.4435121948988
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.03114557379128279
      stderr: 0.001688250047635099
      samples: 301
    xy:
      mean: -0.003974775166424641
      stderr: 0.000515294315617582
      samples: 301
    xz:
      mean: -0.00034573616140332226
      stderr: 0.00015929726055324066
      samples: 301
    yy:
      mean: -0.02974751354237824
      stderr: 0.0015352212575811478
      samples: 301
    yz:
      mean: -0.00039298932868819634
      stderr: 0.0001548667011059871
      samples: 301
    zz:
      mean: -0.025705240428360615
      stderr: 0.001430809131990811
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6442247187175228
      stderr: 0.21572406042498524
      samples: 301
    xy:
      mean: 5.160245961196042
      stderr: 0.11881266601120721
      samples: 301
    xz:
      mean: -0.024960709058085118
      stderr: 0.10104065959578251
      samples: 301
    yy:
      mean: 0.30198018326142645
      stderr: 0.18950628810219855
      samples: 301
    yz:
      mean: 0.06291530872262559
      stderr: 0.11011400542006253
      samples: 301
    zz:
      mean: 0.37053918715868467
      stderr: 0.1865625845204522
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
      mean: 1.4499999999999926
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
      mean: -4025.0359386552636
      stderr: 506.92727852836657
      samples: 301
    xy:
      mean: 1589.845614751265
      stderr: 186.99319870650686
      samples: 301
    xz:
      mean: 7.934081173049509
      stderr: 26.759501917410923
      samples: 301
    yy:
      mean: -3965.627118199481
      stderr: 515.3461440828994
      samples: 301
    yz:
      mean: 6.737022516208099
      stderr: 29.92340786579175
      samples: 301
    zz:
      mean: -3488.130386661332
      stderr: 461.4027671676372
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-fixed/point-0007.h5
  particle_steps_per_second: 587032.6088256356
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 279.418890082

