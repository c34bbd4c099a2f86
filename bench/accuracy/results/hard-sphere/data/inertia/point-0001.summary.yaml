coordination:
  Z:
    mean: 2.6102178217821783
    stderr: 0.018133449446262856
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.262890223448574
    stderr: 0.01817301786817349
    samples: 101
  Z_s0_s0:
    mean: 1.3856516799220904
    stderr: 0.016044172880713903
    samples: 101
  Z_s0_s1:
    mean: 0.8772385435264843
    stderr: 0.00941109398599296
    samples: 101
  Z_s1:
    mean: 3.558888724693366
    stderr: 0.031241689294470874
    samples: 101
  Z_s1_s0:
    mean: 2.3960396039603964
    stderr: 0.02570492834980169
    samples: 101
  Z_s1_s1:
    mean: 1.1628491207329683
    stderr: 0.03420346445368647
    samples: 101
  Z_sliding:
    mean: 0.011089108910891097
    stderr: 0.0006914039397495403
    samples: 101
  Z_sticking:
    mean: 2.5991287128712877
    stderr: 0.018341193108057544
    samples: 101
  Z_within_gap_min:
    mean: 3.4084356435643555
    stderr: 0.015638557172328676
    samples: 101
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 101
  contacts:
    mean: 652.5544554455446
    stderr: 4.533362361565703
    samples: 101
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 101
coordination_frictional:
  Z:
    mean: 2.6102178217821783
    stderr: 0.018133449446262856
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.262890223448574
    stderr: 0.01817301786817349
    samples: 101
  Z_s0_s0:
    mean: 1.3856516799220904
    stderr: 0.016044172880713903
    samples: 101
  Z_s0_s1:
    mean: 0.8772385435264843
    stderr: 0.00941109398599296
    samples: 101
  Z_s1:
    mean: 3.558888724693366
    stderr: 0.031241689294470874
    samples: 101
  Z_s1_s0:
    mean: 2.3960396039603964
    stderr: 0.02570492834980169
    samples: 101
  Z_s1_s1:
    mean: 1.1628491207329683
    stderr: 0.03420346445368647
    samples: 101
  Z_sliding:
    mean: 0.011089108910891097
    stderr: 0.0006914039397495403
    samples: 101
  Z_sticking:
    mean: 2.5991287128712877
    stderr: 0.018341193108057544
    samples: 101
  Z_within_gap_min:
    mean: 3.4084356435643555
    stderr: 0.015638557172328676
    samples: 101
  Z_without_rattlers:
    mean: 3.1325596209625313
    stderr: 0.012086281264499822
    samples: 101
  contacts:
    mean: 652.5544554455446
    stderr: 4.533362361565703
    samples: 101
  rattler_fraction:
    mean: 0.23948514851485148
    stderr: 0.004784010246373718
    samples: 101
force_distribution:
  contacts:
    mean: 647.6666666666666
    stderr: 5.282950681317645
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.004511683223285666
    stderr: 0.0005074077399182233
    samples: 21
  fraction_sticking:
    mean: 0.9954883167767145
    stderr: 0.0005074077399182257
    samples: 21
  mean_normal_force:
    mean: 311.4356757374388
    stderr: 11.063308576338773
    samples: 21
  mean_tangential_force:
    mean: 131.82532178912868
    stderr: 4.651516621462007
    samples: 21
  outside_fraction:
    mean: 0.003084762735130111
    stderr: 0.0004846846448138593
    samples: 21
  tangential_outside_fraction:
    mean: 0.0005981815758606141
    stderr: 0.00023074211424206048
    samples: 21
  theta_second_moment:
    mean: 1.8195621387929883
    stderr: 0.018706595290808564
    samples: 21
  theta_second_moment_run: 1.8763107076781687
  underflow_fraction:
    mean: 0.0016212016703805027
    stderr: 0.0003625934763116262
    samples: 21
force_distribution_contact:
  contacts:
    mean: 647.6666666666666
    stderr: 5.282950681317645
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.004511683223285666
    stderr: 0.0005074077399182233
    samples: 21
  fraction_sticking:
    mean: 0.9954883167767145
    stderr: 0.0005074077399182257
    samples: 21
  mean_normal_force:
    mean: 311.4698879158277
    stderr: 11.070488252587399
    samples: 21
  mean_tangential_force:
    mean: 131.82532178912868
    stderr: 4.651516621462007
    samples: 21
  outside_fraction:
    mean: 0.001463561064749608
    stderr: 0.00038692053466786994
    samples: 21
  tangential_outside_fraction:
    mean: 0.0005981815758606141
    stderr: 0.00023074211424206048
    samples: 21
  theta_second_moment:
    mean: 1.819115126355439
    stderr: 0.018806453844490346
    samples: 21
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 21
force_distribution_within_gap_min:
  contacts:
    mean: 852.3809523809524
    stderr: 4.321732101223918
    samples: 21
  fraction_frictionless:
    mean: 0.24015608561624888
    stderr: 0.006383813894024502
    samples: 21
  fraction_sliding:
    mean: 0.0034105311079678353
    stderr: 0.00037997265879107666
    samples: 21
  fraction_sticking:
    mean: 0.7564333832757834
    stderr: 0.006641647833019702
    samples: 21
  mean_normal_force:
    mean: 236.48874772947715
    stderr: 8.772914717454219
    samples: 21
  mean_tangential_force:
    mean: 100.27426753583684
    stderr: 3.7511080256971567
    samples: 21
  outside_fraction:
    mean: 0.15164447718044569
    stderr: 0.003658238572776234
    samples: 21
  tangential_outside_fraction:
    mean: 0.0036533743893306784
    stderr: 0.0011286814081250497
    samples: 21
  theta_second_moment:
    mean: 2.4149154083086013
    stderr: 0.04585433240743572
    samples: 21
  theta_second_moment_run: 2.4878647999876122
  underflow_fraction:
    mean: 0.14599455882493664
    stderr: 0.0035371436174589637
    samples: 21
mobilization:
  contacts:
    mean: 647.6666666666666
    stderr: 5.282950681317645
    samples: 21
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 21
  mobilized_fraction:
    mean: 0.004511683223285666
    stderr: 0.0005074077399182233
    samples: 21
  sliding_fraction:
    mean: 0.004511683223285666
    stderr: 0.0005074077399182233
    samples: 21
  sticking_fraction:
    mean: 0.9954883167767145
    stderr: 0.0005074077399182257
    samples: 21
physics:
  box: 9.159 x 9.159 x 9.159 (Lees-Edwards offset 5.6031e-06)
  contact_stiffness: 1.0e+08
  contact_time: 8.03719e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 150 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.11084e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "8.03719e-07"
  timestep_changes: 0 changes
  timestep_limit: 8.03719e-07 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.5"
rheology:
  N1:
    mean: 4.09023354953805
    stderr: 2.386902039781909
    samples: 101
  N2:
    mean: -34.31824760347919
    stderr: 3.75936212929389
    samples: 101
  eta_s:
    mean: 76.61993343926598
    stderr: 1.7614246993884486
    samples: 101
  eta_s_contact:
    mean: 71.19872919236482
    stderr: 1.7655198108239678
    samples: 101
  eta_s_kinetic:
    mean: 2.0504058682306273e-05
    stderr: 1.5848841513968698e-05
    samples: 101
  eta_s_lubrication:
    mean: 3.171183742842484
    stderr: 0.06911596996413444
    samples: 101
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 101
  eta_s_stresslet:
    mean: 1.2499999999999998
    stderr: 9.930136612989092e-17
    samples: 101
  max_overlap:
    mean: 1.905280744094154e-05
    stderr: 7.804586768730792e-07
    samples: 101
  mean_overlap:
    mean: 3.1691525365282693e-06
    stderr: 8.944121789830383e-08
    samples: 101
  particle_pressure:
    mean: 105.47051488563909
    stderr: 3.950154742420302
    samples: 101
  shear_stress:
    mean: 76.61993343926598
    stderr: 1.7614246993884486
    samples: 101
  stress_contact:
    xx:
      mean: -113.69083663646455
      stderr: 3.1503524986238127
      samples: 101
    xy:
      mean: 71.19872919236482
      stderr: 1.7655198108239678
      samples: 101
    xz:
      mean: -4.866043876823001
      stderr: 1.3765958968707093
      samples: 101
    yy:
      mean: -118.61113468209616
      stderr: 5.141686664081269
      samples: 101
    yz:
      mean: 3.357431878662927
      stderr: 1.6120934077081002
      samples: 101
    zz:
      mean: -84.19391954609407
      stderr: 3.8252582531787906
      samples: 101
  stress_kinetic:
    xx:
      mean: -0.0006204400133611165
      stderr: 3.101675135934295e-05
      samples: 101
    xy:
      mean: 2.0504058682306273e-05
      stderr: 1.5848841513968698e-05
      samples: 101
    xz:
      mean: 3.942869596690485e-07
      stderr: 1.9593495150481205e-05
      samples: 101
    yy:
      mean: -0.0005772790843145377
      stderr: 2.674685677510452e-05
      samples: 101
    yz:
      mean: 4.088466267335066e-06
      stderr: 1.0372792392013609e-05
      samples: 101
    zz:
      mean: -0.0004597287801799683
      stderr: 1.5995493688849328e-05
      samples: 101
  stress_lubrication:
    xx:
      mean: -0.49165131062891493
      stderr: 0.10338396091495307
      samples: 101
    xy:
      mean: 3.171183742842484
      stderr: 0.06911596996413444
      samples: 101
    xz:
      mean: -0.03460925139948845
      stderr: 0.06296218809366126
      samples: 101
    yy:
      mean: 0.3383700245355457
      stderr: 0.1714710177331526
      samples: 101
    yz:
      mean: 0.045030876515074925
      stderr: 0.12216509415146613
      samples: 101
    zz:
      mean: 0.23928494170854653
      stderr: 0.10898216491305772
      samples: 101
  stress_solvent:
    xx:
      mean: 0
      stderr: 0
      samples: 101
    xy:
      mean: 1
      stderr: 0
      samples: 101
    xz:
      mean: 0
      stderr: 0
      samples: 101
    yy:
      mean: 0
      stderr: 0
      samples: 101
    yz:
      mean: 0
      stderr: 0
      samples: 101
    zz:
      mean: 0
      stderr: 0
      samples: 101
  stress_stresslet:
    xx:
      mean: 0
      stderr: 0
      samples: 101
    xy:
      mean: 1.2499999999999998
      stderr: 9.930136612989092e-17
      samples: 101
    xz:
      mean: 0
      stderr: 0
      samples: 101
    yy:
      mean: 0
      stderr: 0
      samples: 101
    yz:
      mean: 0
      stderr: 0
      samples: 101
    zz:
      mean: 0
      stderr: 0
      samples: 101
  stress_total:
    xx:
      mean: -114.1831083871069
      stderr: 3.1722638410332866
      samples: 101
    xy:
      mean: 76.61993343926598
      stderr: 1.7614246993884486
      samples: 101
    xz:
      mean: -4.900652733935529
      stderr: 1.3844574120750617
      samples: 101
    yy:
      mean: -118.27334193664495
      stderr: 5.1417902477777
      samples: 101
    yz:
      mean: 3.4024668436442678
      stderr: 1.6458878932054564
      samples: 101
    zz:
      mean: -83.95509433316566
      stderr: 3.8894478554985734
      samples: 101
run:
  dt: 8.03718916976729e-07
  events: 101
  final_strain: 3.0000006117342704
  output: /work/runs/hs-work/inertia/point-0001.h5
  particle_steps_per_second: 1788979.5060641365
  particles: 500
  seed: 1
  status: complete
  steps: 3732649
  wall_seconds: 1043.234141964

