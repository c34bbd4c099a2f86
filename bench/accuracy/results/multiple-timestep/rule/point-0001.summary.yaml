coordination:
  Z:
    mean: 5.292265780730899
    stderr: 0.015252411952162637
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.656899587894631
    stderr: 0.015365681049379963
    samples: 301
  Z_s0_s0:
    mean: 2.9245865330501237
    stderr: 0.013982833635259345
    samples: 301
  Z_s0_s1:
    mean: 1.732313054844508
    stderr: 0.011880609047783442
    samples: 301
  Z_s1:
    mean: 7.027668964149353
    stderr: 0.01893761174106874
    samples: 301
  Z_s1_s0:
    mean: 4.731541627411116
    stderr: 0.03245002172752782
    samples: 301
  Z_s1_s1:
    mean: 2.2961273367382344
    stderr: 0.02139127752163766
    samples: 301
  Z_sliding:
    mean: 5.29215946843854
    stderr: 0.015254652380275029
    samples: 301
  Z_sticking:
    mean: 0.00010631229235880399
    stderr: 3.714596729698613e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.072651162790695
    stderr: 0.007581801675499612
    samples: 301
  Z_without_rattlers:
    mean: 5.191258107001259
    stderr: 0.09535563713277515
    samples: 301
  contacts:
    mean: 1323.0664451827242
    stderr: 3.813102988040657
    samples: 301
  rattler_fraction:
    mean: 0.21561461794019934
    stderr: 0.015215658228267936
    samples: 301
coordination_frictional:
  Z:
    mean: 5.292265780730899
    stderr: 0.015252411952162637
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.656899587894631
    stderr: 0.015365681049379963
    samples: 301
  Z_s0_s0:
    mean: 2.9245865330501237
    stderr: 0.013982833635259345
    samples: 301
  Z_s0_s1:
    mean: 1.732313054844508
    stderr: 0.011880609047783442
    samples: 301
  Z_s1:
    mean: 7.027668964149353
    stderr: 0.01893761174106874
    samples: 301
  Z_s1_s0:
    mean: 4.731541627411116
    stderr: 0.03245002172752782
    samples: 301
  Z_s1_s1:
    mean: 2.2961273367382344
    stderr: 0.02139127752163766
    samples: 301
  Z_sliding:
    mean: 5.29215946843854
    stderr: 0.015254652380275029
    samples: 301
  Z_sticking:
    mean: 0.00010631229235880399
    stderr: 3.714596729698613e-05
    samples: 301
  Z_within_gap_min:
    mean: 6.072651162790695
    stderr: 0.007581801675499612
    samples: 301
  Z_without_rattlers:
    mean: 5.472191239333238
    stderr: 0.012545745069604599
    samples: 301
  contacts:
    mean: 1323.0664451827242
    stderr: 3.813102988040657
    samples: 301
  rattler_fraction:
    mean: 0.0383521594684386
    stderr: 0.0009558922455949704
    samples: 301
force_distribution:
  contacts:
    mean: 1320.2459016393443
    stderr: 5.608086264552144
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.999976083813895
    stderr: 1.677352079674066e-05
    samples: 61
  fraction_sticking:
    mean: 2.391618610507079e-05
    stderr: 1.6773520796741002e-05
    samples: 61
  mean_normal_force:
    mean: 7878.2575809879045
    stderr: 623.3762533517613
    samples: 61
  mean_tangential_force:
    mean: 0.7880993311929076
    stderr: 0.062355244627727624
    samples: 61
  outside_fraction:
    mean: 0.0009880074694993855
    stderr: 0.00011309330235297231
    samples: 61
  tangential_outside_fraction:
    mean: 0.00011428399367649855
    stderr: 4.014356823903192e-05
    samples: 61
  theta_second_moment:
    mean: 1.5911274402628386
    stderr: 0.0065012359990506904
    samples: 61
  theta_second_moment_run: 2.179846135291354
  underflow_fraction:
    mean: 0.0008737234758228868
    stderr: 0.00010630846338463817
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1320.2459016393443
    stderr: 5.608086264552144
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.999976083813895
    stderr: 1.677352079674066e-05
    samples: 61
  fraction_sticking:
    mean: 2.391618610507079e-05
    stderr: 1.6773520796741002e-05
    samples: 61
  mean_normal_force:
    mean: 7881.0755620852415
    stderr: 623.5637821901194
    samples: 61
  mean_tangential_force:
    mean: 0.7880993311929076
    stderr: 0.062355244627727624
    samples: 61
  outside_fraction:
    mean: 0.00011428399367649855
    stderr: 4.014356823903192e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.00011428399367649855
    stderr: 4.014356823903192e-05
    samples: 61
  theta_second_moment:
    mean: 1.5906712094763127
    stderr: 0.006477309314644927
    samples: 61
  theta_second_moment_run: 2.1793153643595637
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1518.1147540983607
    stderr: 2.7604840749816284
    samples: 61
  fraction_frictionless:
    mean: 0.13051468346416134
    stderr: 0.0024592747418912824
    samples: 61
  fraction_sliding:
    mean: 0.8694640269608438
    stderr: 0.0024563316282573337
    samples: 61
  fraction_sticking:
    mean: 2.128957499471492e-05
    stderr: 1.493030913089841e-05
    samples: 61
  mean_normal_force:
    mean: 6923.449860125199
    stderr: 562.8935738182863
    samples: 61
  mean_tangential_force:
    mean: 0.6923800692630308
    stderr: 0.05630889744906175
    samples: 61
  outside_fraction:
    mean: 0.07453755672260141
    stderr: 0.0016158210819920212
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004783963089304783
    stderr: 0.00011030733496025464
    samples: 61
  theta_second_moment:
    mean: 1.8304149281919573
    stderr: 0.013988988715101328
    samples: 61
  theta_second_moment_run: 2.5059155522881245
  underflow_fraction:
    mean: 0.07405916041367093
    stderr: 0.0014350236575925235
    samples: 61
mobilization:
  contacts:
    mean: 1320.2459016393443
    stderr: 5.608086264552144
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.999976083813895
    stderr: 1.677352079674066e-05
    samples: 61
  sliding_fraction:
    mean: 0.999976083813895
    stderr: 1.677352079674066e-05
    samples: 61
  sticking_fraction:
    mean: 2.391618610507079e-05
    stderr: 1.6773520796741002e-05
    samples: 61
physics:
  box: 8.4576 x 8.4576 x 8.4576 (Lees-Edwards offset 6.18143e-05)
  contact_damping: "damping ratio 0.140507, restitution 0.640287 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 75637084.37694524
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 7.56371e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000136051 d_s (1.36051 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 3.69655e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact on 6 substeps of 3.55631e-06 (at most 3.69655e-06) per step of 2.13378e-05; drag, lubrication once per step"
  neighbour_list: Verlet list, skin 0.15, built 1323 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00994516 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of contact, the inner term)"
  substeps: 6
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.635"
rheology:
  N1:
    mean: 64.91753931799373
    stderr: 51.1913448883823
    samples: 301
  N2:
    mean: -203.33189618733186
    stderr: 47.636675999778575
    samples: 301
  eta_s:
    mean: 1334.098197908882
    stderr: 57.91302363650558
    samples: 301
  eta_s_contact:
    mean: 1324.1283802188636
    stderr: 57.92843024842347
    samples: 301
  eta_s_kinetic:
    mean: -0.013422388695453246
    stderr: 0.0009283820051083207
    samples: 301
  eta_s_lubrication:
    mean: 7.395740078714365
    stderr: 0.2508802595125123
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
    mean: 0.000528137652650325
    stderr: 2.4337113158577344e-05
    samples: 301
  mean_overlap:
    mean: 0.00010619076785862025
    stderr: 4.98670906102918e-06
    samples: 301
  particle_pressure:
    mean: 6908.020244252354
    stderr: 342.38098327020936
    samples: 301
  shear_stress:
    mean: 1334.098197908882
    stderr: 57.91302363650558
    samples: 301
  stress_contact:
    xx:
      mean: -6932.00626315082
      stderr: 342.98360285537535
      samples: 301
    xy:
      mean: 1324.1283802188636
      stderr: 57.92843024842347
      samples: 301
    xz:
      mean: 22.61508387507283
      stderr: 32.8146105130963
      samples: 301
    yy:
      mean: -6997.544318685186
      stderr: 342.4553133505594
      samples: 301
    yz:
      mean: -6.617525947818627
      stderr: 24.038214577410603
      samples: 301
    zz:
      mean: -6794.85378585023
      stderr: 343.7731725697909
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.11933711256679483
      stderr: 0.00576297334598984
      samples: 301
    xy:
      mean: -0.013422388695453246
      stderr: 0.0009283820051083207
      samples: 301
    xz:
      mean: -0.0012140987754260361
      stderr: 0.0009411613038853826
      samples: 301
    yy:
      mean: -0.11630642382031547
      stderr: 0.005226537329252083
      samples: 301
    yz:
      mean: 0.00020648035960969412
      stderr: 0.0007764289538748586
      samples: 301
    zz:
      mean: -0.11183155964461179
      stderr: 0.0059133951057511345
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.39358317273788895
      stderr: 0.4037293828604659
      samples: 301
    xy:
      mean: 7.395740078714365
      stderr: 0.2508802595125123
      samples: 301
    xz:
      mean: 0.06195186061814674
      stderr: 0.24245329727144338
      samples: 301
    yy:
      mean: 0.22390235487194768
      stderr: 0.43026658645840987
      samples: 301
    yz:
      mean: 0.2877015065135314
      stderr: 0.26176102304506604
      samples: 301
    zz:
      mean: 0.8607908430807141
      stderr: 0.47208535794714224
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
      mean: -6932.519183436135
      stderr: 342.98624983900976
      samples: 301
    xy:
      mean: 1334.098197908882
      stderr: 57.91302363650558
      samples: 301
    xz:
      mean: 22.67582163691552
      stderr: 32.80225423139943
      samples: 301
    yy:
      mean: -6997.436722754125
      stderr: 342.4468620738188
      samples: 301
    yz:
      mean: -6.329617960945481
      stderr: 24.08815821295637
      samples: 301
    zz:
      mean: -6794.104826566794
      stderr: 343.69210001795125
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-accuracy/point-0001.h5
  particle_steps_per_second: 262631.13348173385
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 624.556570371

