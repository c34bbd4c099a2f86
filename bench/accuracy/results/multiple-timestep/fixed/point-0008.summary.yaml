coordination:
  Z:
    mean: 3.5961196013289043
    stderr: 0.02643861946456002
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1191383911551673
    stderr: 0.02287390731507304
    samples: 301
  Z_s0_s0:
    mean: 1.9551222700288662
    stderr: 0.01562718165415028
    samples: 301
  Z_s0_s1:
    mean: 1.1640161211262994
    stderr: 0.012809157356944035
    samples: 301
  Z_s1:
    mean: 4.898919026131798
    stderr: 0.04258237209157175
    samples: 301
  Z_s1_s0:
    mean: 3.1793276144195954
    stderr: 0.034986205915235186
    samples: 301
  Z_s1_s1:
    mean: 1.7195914117122029
    stderr: 0.02210960403365787
    samples: 301
  Z_sliding:
    mean: 0.8550830564784057
    stderr: 0.009457527611236949
    samples: 301
  Z_sticking:
    mean: 2.741036544850499
    stderr: 0.03465520252661606
    samples: 301
  Z_within_gap_min:
    mean: 4.5517475083056524
    stderr: 0.01437885385719462
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 899.0299003322259
    stderr: 6.60965486614001
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.5961196013289043
    stderr: 0.02643861946456002
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1191383911551673
    stderr: 0.02287390731507304
    samples: 301
  Z_s0_s0:
    mean: 1.9551222700288662
    stderr: 0.01562718165415028
    samples: 301
  Z_s0_s1:
    mean: 1.1640161211262994
    stderr: 0.012809157356944035
    samples: 301
  Z_s1:
    mean: 4.898919026131798
    stderr: 0.04258237209157175
    samples: 301
  Z_s1_s0:
    mean: 3.1793276144195954
    stderr: 0.034986205915235186
    samples: 301
  Z_s1_s1:
    mean: 1.7195914117122029
    stderr: 0.02210960403365787
    samples: 301
  Z_sliding:
    mean: 0.8550830564784057
    stderr: 0.009457527611236949
    samples: 301
  Z_sticking:
    mean: 2.741036544850499
    stderr: 0.03465520252661606
    samples: 301
  Z_within_gap_min:
    mean: 4.5517475083056524
    stderr: 0.01437885385719462
    samples: 301
  Z_without_rattlers:
    mean: 4.021075647916512
    stderr: 0.022745694402415362
    samples: 301
  contacts:
    mean: 899.0299003322259
    stderr: 6.60965486614001
    samples: 301
  rattler_fraction:
    mean: 0.13166777408637875
    stderr: 0.0037281072573032738
    samples: 301
force_distribution:
  contacts:
    mean: 899.3770491803278
    stderr: 7.315382691565791
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2412850655340269
    stderr: 0.0045959275246107
    samples: 61
  fraction_sticking:
    mean: 0.758714934465973
    stderr: 0.004595927524610697
    samples: 61
  mean_normal_force:
    mean: 6006.86150285855
    stderr: 926.3154175997767
    samples: 61
  mean_tangential_force:
    mean: 1506.3493707895545
    stderr: 225.34462277845444
    samples: 61
  outside_fraction:
    mean: 0.002052384933427309
    stderr: 0.0002907124522210487
    samples: 61
  tangential_outside_fraction:
    mean: 0.00047431458051494366
    stderr: 0.00014080237927437461
    samples: 61
  theta_second_moment:
    mean: 1.794835496794874
    stderr: 0.01620007516634754
    samples: 61
  theta_second_moment_run: 2.828529632581864
  underflow_fraction:
    mean: 0.0012270500198104772
    stderr: 0.00014356645679565596
    samples: 61
force_distribution_contact:
  contacts:
    mean: 899.3770491803278
    stderr: 7.315382691565791
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.2412850655340269
    stderr: 0.0045959275246107
    samples: 61
  fraction_sticking:
    mean: 0.758714934465973
    stderr: 0.004595927524610697
    samples: 61
  mean_normal_force:
    mean: 6009.386660342514
    stderr: 926.321722007917
    samples: 61
  mean_tangential_force:
    mean: 1506.3493707895545
    stderr: 225.34462277845444
    samples: 61
  outside_fraction:
    mean: 0.0008058421162054758
    stderr: 0.00019197616216819376
    samples: 61
  tangential_outside_fraction:
    mean: 0.00047431458051494366
    stderr: 0.00014080237927437461
    samples: 61
  theta_second_moment:
    mean: 1.793666489021042
    stderr: 0.016161369958934357
    samples: 61
  theta_second_moment_run: 2.82676094850305
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1138.5081967213114
    stderr: 4.218027890815551
    samples: 61
  fraction_frictionless:
    mean: 0.21012993958920406
    stderr: 0.004302518580993588
    samples: 61
  fraction_sliding:
    mean: 0.19023588844406075
    stderr: 0.0029499411420158216
    samples: 61
  fraction_sticking:
    mean: 0.599634171966735
    stderr: 0.0064571988650096775
    samples: 61
  mean_normal_force:
    mean: 4816.013783445926
    stderr: 762.0749377029676
    samples: 61
  mean_tangential_force:
    mean: 1207.044417696973
    stderr: 185.47525965337684
    samples: 61
  outside_fraction:
    mean: 0.11989669511036478
    stderr: 0.0021877685003019566
    samples: 61
  tangential_outside_fraction:
    mean: 0.0031572540375756925
    stderr: 0.00031428030978387873
    samples: 61
  theta_second_moment:
    mean: 2.2751552818815157
    stderr: 0.02452965155967346
    samples: 61
  theta_second_moment_run: 3.5798667363104792
  underflow_fraction:
    mean: 0.11642379933013174
    stderr: 0.0020571149573234016
    samples: 61
mobilization:
  contacts:
    mean: 899.3770491803278
    stderr: 7.315382691565791
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.2412850655340269
    stderr: 0.0045959275246107
    samples: 61
  sliding_fraction:
    mean: 0.2412850655340269
    stderr: 0.0045959275246107
    samples: 61
  sticking_fraction:
    mean: 0.758714934465973
    stderr: 0.004595927524610697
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
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact on 5 substeps of 4.26757e-06 (at most 4.84661e-06) per step of 2.13378e-05; drag, lubrication once per step"
  neighbour_list: Verlet list, skin 0.15, built 542 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.96257e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of the terms on the substeps: contact)"
  substeps: 5
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.58"
rheology:
  N1:
    mean: 128.90410720867976
    stderr: 78.3853321863992
    samples: 301
  N2:
    mean: -555.3459095980287
    stderr: 119.83926779183945
    samples: 301
  eta_s:
    mean: 1399.3254928528727
    stderr: 223.31622542093533
    samples: 301
  eta_s_contact:
    mean: 1391.6351132782247
    stderr: 223.2979333533508
    samples: 301
  eta_s_kinetic:
    mean: -0.003480650380804034
    stderr: 0.00038836923881100386
    samples: 301
  eta_s_lubrication:
    mean: 5.243860225028355
    stderr: 0.11140669543243177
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
    mean: 0.0008037270113291446
    stderr: 0.00013135785177419154
    samples: 301
  mean_overlap:
    mean: 0.00013814955872890216
    stderr: 2.2189230851334197e-05
    samples: 301
  particle_pressure:
    mean: 3322.908477372261
    stderr: 570.1331894709105
    samples: 301
  shear_stress:
    mean: 1399.3254928528727
    stderr: 223.31622542093533
    samples: 301
  stress_contact:
    xx:
      mean: -3421.7885851177653
      stderr: 564.5457877540983
      samples: 301
    xy:
      mean: 1391.6351132782247
      stderr: 223.2979333533508
      samples: 301
    xz:
      mean: -58.80078701254024
      stderr: 26.50413669539075
      samples: 301
    yy:
      mean: -3551.631160829854
      stderr: 631.7451911801568
      samples: 301
    yz:
      mean: 9.91652659889349
      stderr: 21.96344997160508
      samples: 301
    zz:
      mean: -2996.351446786052
      stderr: 515.1328128042608
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.028367991971236673
      stderr: 0.0015390133658925017
      samples: 301
    xy:
      mean: -0.003480650380804034
      stderr: 0.00038836923881100386
      samples: 301
    xz:
      mean: 5.97504542982263e-05
      stderr: 0.0002032184818928595
      samples: 301
    yy:
      mean: -0.028451207560183957
      stderr: 0.001604632495686604
      samples: 301
    yz:
      mean: 0.0005255695838285764
      stderr: 0.00022887119305566866
      samples: 301
    zz:
      mean: -0.023709039688027872
      stderr: 0.00144098453255808
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.27075598941237133
      stderr: 0.1624161937235136
      samples: 301
    xy:
      mean: 5.243860225028355
      stderr: 0.11140669543243177
      samples: 301
    xz:
      mean: 0.1368663994019989
      stderr: 0.10996130299190722
      samples: 301
    yy:
      mean: 0.6677957295871969
      stderr: 0.17819647707815717
      samples: 301
    yz:
      mean: 0.08322289434142158
      stderr: 0.10442729847336644
      samples: 301
    zz:
      mean: 0.7292491159399911
      stderr: 0.17013998981231926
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
      mean: -3422.0877090991476
      stderr: 564.5254425927371
      samples: 301
    xy:
      mean: 1399.3254928528727
      stderr: 223.31622542093533
      samples: 301
    xz:
      mean: -58.66386086268395
      stderr: 26.501925210630045
      samples: 301
    yy:
      mean: -3550.9918163078282
      stderr: 631.766270729313
      samples: 301
    yz:
      mean: 10.000275062818716
      stderr: 21.95370157250678
      samples: 301
    zz:
      mean: -2995.645906709801
      stderr: 515.0942443479432
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-fixed/point-0008.h5
  particle_steps_per_second: 601167.0219376477
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 272.849298139

