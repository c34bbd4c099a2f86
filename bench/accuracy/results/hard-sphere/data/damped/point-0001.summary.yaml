coordination:
  Z:
    mean: 5.183189368770767
    stderr: 0.023717974659374832
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.561743187553328
    stderr: 0.0233754522914537
    samples: 301
  Z_s0_s0:
    mean: 2.863351669299058
    stderr: 0.016673894603567635
    samples: 301
  Z_s0_s1:
    mean: 1.6983915182542717
    stderr: 0.010556899288898754
    samples: 301
  Z_s1:
    mean: 6.880572221946745
    stderr: 0.02931698321841841
    samples: 301
  Z_s1_s0:
    mean: 4.638890266276588
    stderr: 0.028834515968186245
    samples: 301
  Z_s1_s1:
    mean: 2.241681955670154
    stderr: 0.027482117229588782
    samples: 301
  Z_sliding:
    mean: 5.183189368770767
    stderr: 0.0237179746593748
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 5.938299003322261
    stderr: 0.013770222069348146
    samples: 301
  Z_without_rattlers:
    mean: 4.185050756331224
    stderr: 0.2035220589829471
    samples: 301
  contacts:
    mean: 1295.797342192691
    stderr: 5.929493664843719
    samples: 301
  rattler_fraction:
    mean: 0.3814684385382061
    stderr: 0.03623492360783148
    samples: 301
coordination_frictional:
  Z:
    mean: 5.183189368770767
    stderr: 0.023717974659374832
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.561743187553328
    stderr: 0.0233754522914537
    samples: 301
  Z_s0_s0:
    mean: 2.863351669299058
    stderr: 0.016673894603567635
    samples: 301
  Z_s0_s1:
    mean: 1.6983915182542717
    stderr: 0.010556899288898754
    samples: 301
  Z_s1:
    mean: 6.880572221946745
    stderr: 0.02931698321841841
    samples: 301
  Z_s1_s0:
    mean: 4.638890266276588
    stderr: 0.028834515968186245
    samples: 301
  Z_s1_s1:
    mean: 2.241681955670154
    stderr: 0.027482117229588782
    samples: 301
  Z_sliding:
    mean: 5.183189368770767
    stderr: 0.0237179746593748
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 5.938299003322261
    stderr: 0.013770222069348146
    samples: 301
  Z_without_rattlers:
    mean: 5.353727190162385
    stderr: 0.02045990436783444
    samples: 301
  contacts:
    mean: 1295.797342192691
    stderr: 5.929493664843719
    samples: 301
  rattler_fraction:
    mean: 0.03867109634551496
    stderr: 0.0011414314943617488
    samples: 301
force_distribution:
  contacts:
    mean: 1294.2459016393443
    stderr: 7.03012963652803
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
    mean: 2464.959668589537
    stderr: 161.14830896337367
    samples: 61
  mean_tangential_force:
    mean: 0.2472748283232816
    stderr: 0.016322249088126833
    samples: 61
  outside_fraction:
    mean: 0.0038634197081274285
    stderr: 0.0007621556100598152
    samples: 61
  tangential_outside_fraction:
    mean: 0.00014024171670772373
    stderr: 4.9473104748662e-05
    samples: 61
  theta_second_moment:
    mean: 1.6327403650082961
    stderr: 0.008989830072300002
    samples: 61
  theta_second_moment_run: 1.8986836434973275
  underflow_fraction:
    mean: 0.003662934227697142
    stderr: 0.0007408137476877768
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1294.2459016393443
    stderr: 7.03012963652803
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
    mean: 2464.9879821148998
    stderr: 161.12252826154108
    samples: 61
  mean_tangential_force:
    mean: 0.2472748283232816
    stderr: 0.016322249088126833
    samples: 61
  outside_fraction:
    mean: 0.0027366531630887516
    stderr: 0.0004932863290893129
    samples: 61
  tangential_outside_fraction:
    mean: 0.00014024171670772373
    stderr: 4.9473104748662e-05
    samples: 61
  theta_second_moment:
    mean: 1.6229195919465662
    stderr: 0.006138281700677997
    samples: 61
  underflow_fraction:
    mean: 0.0025722857030065598
    stderr: 0.00048646922018843157
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1483.5737704918033
    stderr: 3.761685415149365
    samples: 61
  fraction_frictionless:
    mean: 0.1277999167048356
    stderr: 0.0022171601233405944
    samples: 61
  fraction_sliding:
    mean: 0.8722000832951644
    stderr: 0.002217160123340594
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 2163.904472053834
    stderr: 147.60640385340835
    samples: 61
  mean_tangential_force:
    mean: 0.21706575181771734
    stderr: 0.014943714719019724
    samples: 61
  outside_fraction:
    mean: 0.08251054609724064
    stderr: 0.0014947343812829663
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004877823334809564
    stderr: 8.832236146400657e-05
    samples: 61
  theta_second_moment:
    mean: 1.8741997820793148
    stderr: 0.010838657815609271
    samples: 61
  theta_second_moment_run: 2.1777935494539715
  underflow_fraction:
    mean: 0.08190361955393113
    stderr: 0.0014705551112035487
    samples: 61
mobilization:
  contacts:
    mean: 1294.2459016393443
    stderr: 7.03012963652803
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
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 5.40229e-05)
  contact_stiffness: 1.0e+07
  contact_time: 0.000101663 (contact time t_c = pi sqrt(m_eff/k_n))
  dashpot_time: 1.61802e-05 (dashpot time m_eff/gamma_n = sqrt(m_eff/k_n)/(2 zeta))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 895 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00997097 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "8.09011e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.01663e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.1 x the dashpot time m_eff/gamma_n = sqrt(m_eff/k_n)/(2 zeta); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.63"
rheology:
  N1:
    mean: 6.391574393213136
    stderr: 19.015969732220096
    samples: 301
  N2:
    mean: -78.45114234174444
    stderr: 15.319755892978817
    samples: 301
  eta_s:
    mean: 483.1208463516709
    stderr: 21.680727239413322
    samples: 301
  eta_s_contact:
    mean: 471.3231561303342
    stderr: 21.627067290975944
    samples: 301
  eta_s_kinetic:
    mean: -0.005508265986119058
    stderr: 0.00031885771205635276
    samples: 301
  eta_s_lubrication:
    mean: 9.22819848732288
    stderr: 0.1417532241067437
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
    mean: 0.0012849424817774398
    stderr: 6.892131508584037e-05
    samples: 301
  mean_overlap:
    mean: 0.0002508916746299635
    stderr: 1.356823497682104e-05
    samples: 301
  particle_pressure:
    mean: 2084.958517548521
    stderr: 122.51359127338468
    samples: 301
  shear_stress:
    mean: 483.1208463516709
    stderr: 21.680727239413322
    samples: 301
  stress_contact:
    xx:
      mean: -2106.312766467558
      stderr: 127.04504836648664
      samples: 301
    xy:
      mean: 471.3231561303342
      stderr: 21.627067290975944
      samples: 301
    xz:
      mean: 2.3626170798230652
      stderr: 9.57170547746965
      samples: 301
    yy:
      mean: -2113.566454938969
      stderr: 124.65167652030382
      samples: 301
    yz:
      mean: -2.1806521183703427
      stderr: 7.214521646352864
      samples: 301
    zz:
      mean: -2035.354639615739
      stderr: 117.26972238735704
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.05611289487006176
      stderr: 0.0023977295406122983
      samples: 301
    xy:
      mean: -0.005508265986119058
      stderr: 0.00031885771205635276
      samples: 301
    xz:
      mean: 0.0003502547104925812
      stderr: 0.0004910718947309348
      samples: 301
    yy:
      mean: -0.05580866045199529
      stderr: 0.0021529205456992614
      samples: 301
    yz:
      mean: 2.9677674796838433e-05
      stderr: 0.00025247907428566926
      samples: 301
    zz:
      mean: -0.05085969257361147
      stderr: 0.0023235952415052033
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.47896937119790917
      stderr: 0.24181710064613673
      samples: 301
    xy:
      mean: 9.22819848732288
      stderr: 0.1417532241067437
      samples: 301
    xz:
      mean: -0.24357256720177825
      stderr: 0.14819184513526656
      samples: 301
    yy:
      mean: 0.3828404725796908
      stderr: 0.25722413519387743
      samples: 301
    yz:
      mean: -0.05973821355840937
      stderr: 0.13391723479757184
      samples: 301
    zz:
      mean: 0.6172185232164275
      stderr: 0.24186423557073733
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
      mean: -2106.8478487336274
      stderr: 126.9840721022598
      samples: 301
    xy:
      mean: 483.1208463516709
      stderr: 21.680727239413322
      samples: 301
    xz:
      mean: 2.119394767331786
      stderr: 9.611174872143186
      samples: 301
    yy:
      mean: -2113.23942312684
      stderr: 124.6784536958293
      samples: 301
    yz:
      mean: -2.240360654253958
      stderr: 7.216157876094588
      samples: 301
    zz:
      mean: -2034.788280785098
      stderr: 117.31803630178975
      samples: 301
run:
  dt: 8.09010796898208e-06
  events: 301
  final_strain: 7.000006370701589
  output: /work/runs/hs-work/damped/point-0001.h5
  particle_steps_per_second: 943456.9640945795
  particles: 500
  seed: 1
  status: complete
  steps: 865255
  wall_seconds: 458.555627299

