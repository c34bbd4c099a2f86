coordination:
  Z:
    mean: 4.6868970099667795
    stderr: 0.026824715743908184
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.130239819908144
    stderr: 0.02749646052627978
    samples: 301
  Z_s0_s0:
    mean: 2.5923243105858407
    stderr: 0.049345396695530765
    samples: 301
  Z_s0_s1:
    mean: 1.5379155093222956
    stderr: 0.01060941682420459
    samples: 301
  Z_s1:
    mean: 6.207318887291122
    stderr: 0.03634993490849296
    samples: 301
  Z_s1_s0:
    mean: 4.2005751971041825
    stderr: 0.02897795938551405
    samples: 301
  Z_s1_s1:
    mean: 2.0067436901869375
    stderr: 0.0179499094661633
    samples: 301
  Z_sliding:
    mean: 4.6868970099667795
    stderr: 0.02682471574390817
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 5.605036544850497
    stderr: 0.018049989149220503
    samples: 301
  Z_without_rattlers:
    mean: 0.06730647086099317
    stderr: 0.03349589733512709
    samples: 301
  contacts:
    mean: 1171.7242524916944
    stderr: 6.7061789359770545
    samples: 301
  rattler_fraction:
    mean: 0.9906644518272423
    stderr: 0.004659045084925957
    samples: 301
coordination_frictional:
  Z:
    mean: 4.6868970099667795
    stderr: 0.026824715743908184
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.130239819908144
    stderr: 0.02749646052627978
    samples: 301
  Z_s0_s0:
    mean: 2.5923243105858407
    stderr: 0.049345396695530765
    samples: 301
  Z_s0_s1:
    mean: 1.5379155093222956
    stderr: 0.01060941682420459
    samples: 301
  Z_s1:
    mean: 6.207318887291122
    stderr: 0.03634993490849296
    samples: 301
  Z_s1_s0:
    mean: 4.2005751971041825
    stderr: 0.02897795938551405
    samples: 301
  Z_s1_s1:
    mean: 2.0067436901869375
    stderr: 0.0179499094661633
    samples: 301
  Z_sliding:
    mean: 4.6868970099667795
    stderr: 0.02682471574390817
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 5.605036544850497
    stderr: 0.018049989149220503
    samples: 301
  Z_without_rattlers:
    mean: 4.904503885763063
    stderr: 0.022803986146907318
    samples: 301
  contacts:
    mean: 1171.7242524916944
    stderr: 6.7061789359770545
    samples: 301
  rattler_fraction:
    mean: 0.056863787375415316
    stderr: 0.001762370477429454
    samples: 301
force_distribution:
  contacts:
    mean: 1170.622950819672
    stderr: 7.7647411213305295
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
    mean: 760.7979771694515
    stderr: 39.147059201961135
    samples: 61
  mean_tangential_force:
    mean: 0.07607521785324908
    stderr: 0.003914980763330313
    samples: 61
  outside_fraction:
    mean: 0.0005320572914085637
    stderr: 9.215609229245711e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0001831261088642825
    stderr: 6.0824386456682836e-05
    samples: 61
  theta_second_moment:
    mean: 1.6320618348160127
    stderr: 0.007220540647763224
    samples: 61
  theta_second_moment_run: 1.7551390918599468
  underflow_fraction:
    mean: 0.000362638074369491
    stderr: 7.03045322234942e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1170.622950819672
    stderr: 7.7647411213305295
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
    mean: 760.7521785324905
    stderr: 39.14980763330315
    samples: 61
  mean_tangential_force:
    mean: 0.07607521785324908
    stderr: 0.003914980763330313
    samples: 61
  outside_fraction:
    mean: 0.0001831261088642825
    stderr: 6.0824386456682836e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0001831261088642825
    stderr: 6.0824386456682836e-05
    samples: 61
  theta_second_moment:
    mean: 1.6318535031036734
    stderr: 0.007204878641824419
    samples: 61
  theta_second_moment_run: 1.7550380401419259
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1400.6065573770493
    stderr: 5.140241103129606
    samples: 61
  fraction_frictionless:
    mean: 0.1643404373882615
    stderr: 0.002434306403176916
    samples: 61
  fraction_sliding:
    mean: 0.8356595626117383
    stderr: 0.002434306403176917
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 638.2269237644309
    stderr: 34.91162839801219
    samples: 61
  mean_tangential_force:
    mean: 0.06379923505958147
    stderr: 0.0034971385255739154
    samples: 61
  outside_fraction:
    mean: 0.10391126539639362
    stderr: 0.0018011490151126231
    samples: 61
  tangential_outside_fraction:
    mean: 0.0009727733615895481
    stderr: 0.00015160504398513752
    samples: 61
  theta_second_moment:
    mean: 1.959836675939883
    stderr: 0.015310925116736165
    samples: 61
  theta_second_moment_run: 2.1049037058147597
  underflow_fraction:
    mean: 0.1029384920348041
    stderr: 0.0017752492942832002
    samples: 61
mobilization:
  contacts:
    mean: 1170.622950819672
    stderr: 7.7647411213305295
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
  box: 8.52526 x 8.52526 x 8.52526 (Lees-Edwards offset 5.09963e-05)
  contact_damping: "damping ratio 0.407327, restitution 0.24631 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 9.0e+06
  contact_time: 0.000107163 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 563 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.70801e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.07163e-05"
  timestep_changes: 0 changes
  timestep_limit: 1.07163e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.62"
rheology:
  N1:
    mean: -7.327106622702847
    stderr: 8.646522154449336
    samples: 301
  N2:
    mean: -48.17976849896731
    stderr: 4.786319739709131
    samples: 301
  eta_s:
    mean: 182.21406071933458
    stderr: 6.503374566758136
    samples: 301
  eta_s_contact:
    mean: 170.97027326692145
    stderr: 6.522410511053826
    samples: 301
  eta_s_kinetic:
    mean: -0.0013336239907097655
    stderr: 0.00019189882998080178
    samples: 301
  eta_s_lubrication:
    mean: 8.695121076403538
    stderr: 0.08504372790425914
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5500000000000076
    stderr: 4.6151104473205536e-15
    samples: 301
  max_overlap:
    mean: 0.0004412134929635193
    stderr: 2.8350902032021412e-05
    samples: 301
  mean_overlap:
    mean: 8.542817151273729e-05
    stderr: 3.939282102365031e-06
    samples: 301
  particle_pressure:
    mean: 567.8309767199737
    stderr: 29.35931481332192
    samples: 301
  shear_stress:
    mean: 182.21406071933458
    stderr: 6.503374566758136
    samples: 301
  stress_contact:
    xx:
      mean: -587.844566930002
      stderr: 29.09230759859046
      samples: 301
    xy:
      mean: 170.97027326692145
      stderr: 6.522410511053826
      samples: 301
    xz:
      mean: 0.5660510474877597
      stderr: 2.7278246768521286
      samples: 301
    yy:
      mean: -581.5648624737172
      stderr: 30.08807286595118
      samples: 301
    yz:
      mean: -1.9183375258925042
      stderr: 3.748177701619826
      samples: 301
    zz:
      mean: -533.757311570101
      stderr: 29.385433082809502
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.024481218469288135
      stderr: 0.0008363921391892012
      samples: 301
    xy:
      mean: -0.0013336239907097655
      stderr: 0.00019189882998080178
      samples: 301
    xz:
      mean: 0.00026465705327220377
      stderr: 0.00014524955307431092
      samples: 301
    yy:
      mean: -0.02453599876976394
      stderr: 0.0015238965083259688
      samples: 301
    yz:
      mean: -5.9763732781750166e-05
      stderr: 0.00022053020936647425
      samples: 301
    zz:
      mean: -0.02166845583007663
      stderr: 0.0007862294975755768
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.9065891529597411
      stderr: 0.1439560725514529
      samples: 301
    xy:
      mean: 8.695121076403538
      stderr: 0.08504372790425914
      samples: 301
    xz:
      mean: 0.009766897239415148
      stderr: 0.10138093878464119
      samples: 301
    yy:
      mean: 0.14086779375816041
      stderr: 0.13333716802210532
      samples: 301
    yz:
      mean: 0.07079586436286651
      stderr: 0.07891228298342473
      samples: 301
    zz:
      mean: 0.5102178461701256
      stderr: 0.15651573621805476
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
      mean: 1.5500000000000076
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
      mean: -588.775637301431
      stderr: 29.087191166493035
      samples: 301
    xy:
      mean: 182.21406071933458
      stderr: 6.503374566758136
      samples: 301
    xz:
      mean: 0.5760826017804483
      stderr: 2.7795851886988996
      samples: 301
    yy:
      mean: -581.4485306787279
      stderr: 30.110593601533672
      samples: 301
    yz:
      mean: -1.8476014252624193
      stderr: 3.798386090041758
      samples: 301
    zz:
      mean: -533.2687621797616
      stderr: 29.37933983351353
      samples: 301
run:
  dt: 1.0716252226356385e-05
  events: 301
  final_strain: 7.00000598178716
  output: build/multiple-timestep-fixed/point-0000.h5
  particle_steps_per_second: 873645.9062229462
  particles: 500
  seed: 1
  status: complete
  steps: 653214
  wall_seconds: 373.843679314

