coordination:
  Z:
    mean: 3.056594059405942
    stderr: 0.017063834465107387
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.6229508196721305
    stderr: 0.026414374693396216
    samples: 101
  Z_s0_s0:
    mean: 1.6239246875507223
    stderr: 0.035571199979778964
    samples: 101
  Z_s0_s1:
    mean: 0.9990261321214089
    stderr: 0.013858942859951982
    samples: 101
  Z_s1:
    mean: 4.241022609723658
    stderr: 0.04090981021239388
    samples: 101
  Z_s1_s0:
    mean: 2.728683316092804
    stderr: 0.037853530498077784
    samples: 101
  Z_s1_s1:
    mean: 1.5123392936308557
    stderr: 0.023473771980276267
    samples: 101
  Z_sliding:
    mean: 0.01409900990099011
    stderr: 0.0006815104003906355
    samples: 101
  Z_sticking:
    mean: 3.0424950495049496
    stderr: 0.017049119683312717
    samples: 101
  Z_within_gap_min:
    mean: 3.9352871287128695
    stderr: 0.010509399508298758
    samples: 101
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 101
  contacts:
    mean: 764.1485148514852
    stderr: 4.2659586162768415
    samples: 101
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 101
coordination_frictional:
  Z:
    mean: 3.056594059405942
    stderr: 0.017063834465107387
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.6229508196721305
    stderr: 0.026414374693396216
    samples: 101
  Z_s0_s0:
    mean: 1.6239246875507223
    stderr: 0.035571199979778964
    samples: 101
  Z_s0_s1:
    mean: 0.9990261321214089
    stderr: 0.013858942859951982
    samples: 101
  Z_s1:
    mean: 4.241022609723658
    stderr: 0.04090981021239388
    samples: 101
  Z_s1_s0:
    mean: 2.728683316092804
    stderr: 0.037853530498077784
    samples: 101
  Z_s1_s1:
    mean: 1.5123392936308557
    stderr: 0.023473771980276267
    samples: 101
  Z_sliding:
    mean: 0.01409900990099011
    stderr: 0.0006815104003906355
    samples: 101
  Z_sticking:
    mean: 3.0424950495049496
    stderr: 0.017049119683312717
    samples: 101
  Z_within_gap_min:
    mean: 3.9352871287128695
    stderr: 0.010509399508298758
    samples: 101
  Z_without_rattlers:
    mean: 3.5907950773679564
    stderr: 0.011938884809778935
    samples: 101
  contacts:
    mean: 764.1485148514852
    stderr: 4.2659586162768415
    samples: 101
  rattler_fraction:
    mean: 0.18146534653465343
    stderr: 0.0042481083044022564
    samples: 101
force_distribution:
  contacts:
    mean: 764.7142857142857
    stderr: 5.453477743709403
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.004605305866187196
    stderr: 0.0003514353310990391
    samples: 21
  fraction_sticking:
    mean: 0.9953946941338129
    stderr: 0.00035143533109904
    samples: 21
  mean_normal_force:
    mean: 4020.8645985511475
    stderr: 363.2252422899544
    samples: 21
  mean_tangential_force:
    mean: 1554.495268247071
    stderr: 134.7205606394203
    samples: 21
  outside_fraction:
    mean: 0.0020074059391017736
    stderr: 0.0003631210690004247
    samples: 21
  tangential_outside_fraction:
    mean: 0.00030791210198385683
    stderr: 0.0001232218259439095
    samples: 21
  theta_second_moment:
    mean: 1.7561998671673897
    stderr: 0.012986509464349927
    samples: 21
  theta_second_moment_run: 2.0253842820236256
  underflow_fraction:
    mean: 0.001250132431747346
    stderr: 0.00026298088270152055
    samples: 21
force_distribution_contact:
  contacts:
    mean: 764.7142857142857
    stderr: 5.453477743709403
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.004605305866187196
    stderr: 0.0003514353310990391
    samples: 21
  fraction_sticking:
    mean: 0.9953946941338129
    stderr: 0.00035143533109904
    samples: 21
  mean_normal_force:
    mean: 4021.092940787815
    stderr: 363.2921918666682
    samples: 21
  mean_tangential_force:
    mean: 1554.495268247071
    stderr: 134.7205606394203
    samples: 21
  outside_fraction:
    mean: 0.0007572735073544274
    stderr: 0.00028569673503006605
    samples: 21
  tangential_outside_fraction:
    mean: 0.00030791210198385683
    stderr: 0.0001232218259439095
    samples: 21
  theta_second_moment:
    mean: 1.7561391229595742
    stderr: 0.013008743748967176
    samples: 21
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 21
force_distribution_within_gap_min:
  contacts:
    mean: 983.5238095238095
    stderr: 3.3782349911349856
    samples: 21
  fraction_frictionless:
    mean: 0.22239263532388515
    stderr: 0.0045614658926746
    samples: 21
  fraction_sliding:
    mean: 0.003576973739712203
    stderr: 0.0002722076833538575
    samples: 21
  fraction_sticking:
    mean: 0.7740303909364028
    stderr: 0.004581540157189698
    samples: 21
  mean_normal_force:
    mean: 3147.004507669125
    stderr: 293.3698634014122
    samples: 21
  mean_tangential_force:
    mean: 1216.0662793540778
    stderr: 109.00498451856829
    samples: 21
  outside_fraction:
    mean: 0.12479157189549929
    stderr: 0.00335929842452706
    samples: 21
  tangential_outside_fraction:
    mean: 0.0032866610955625125
    stderr: 0.0005588096475101996
    samples: 21
  theta_second_moment:
    mean: 2.260415834556574
    stderr: 0.025557941919421717
    samples: 21
  theta_second_moment_run: 2.604615289421605
  underflow_fraction:
    mean: 0.12163986923255019
    stderr: 0.003275681286749625
    samples: 21
mobilization:
  contacts:
    mean: 764.7142857142857
    stderr: 5.453477743709403
    samples: 21
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 21
  mobilized_fraction:
    mean: 0.004605305866187196
    stderr: 0.0003514353310990391
    samples: 21
  sliding_fraction:
    mean: 0.004605305866187196
    stderr: 0.0003514353310990391
    samples: 21
  sticking_fraction:
    mean: 0.9953946941338129
    stderr: 0.00035143533109904
    samples: 21
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 5.42784e-06)
  contact_stiffness: 1.0e+08
  contact_time: 8.03719e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 290 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.84329e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "8.03719e-07"
  timestep_changes: 0 changes
  timestep_limit: 8.03719e-07 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: 24.563784688755906
    stderr: 49.39606989551063
    samples: 101
  N2:
    mean: -340.0175088949396
    stderr: 26.91683655615238
    samples: 101
  eta_s:
    mean: 863.6561746866566
    stderr: 53.72837824529827
    samples: 101
  eta_s_contact:
    mean: 857.0410788301504
    stderr: 53.774546865386775
    samples: 101
  eta_s_kinetic:
    mean: -0.0005542050704021003
    stderr: 4.937699194002545e-05
    samples: 101
  eta_s_lubrication:
    mean: 4.240650061577081
    stderr: 0.2146975064067835
    samples: 101
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 101
  eta_s_stresslet:
    mean: 1.3750000000000002
    stderr: 0
    samples: 101
  max_overlap:
    mean: 0.00023270589752302976
    stderr: 1.5685319861771628e-05
    samples: 101
  mean_overlap:
    mean: 4.144944697590124e-05
    stderr: 2.7302964241778084e-06
    samples: 101
  particle_pressure:
    mean: 1795.5548585705737
    stderr: 124.53731808469522
    samples: 101
  shear_stress:
    mean: 863.6561746866566
    stderr: 53.72837824529827
    samples: 101
  stress_contact:
    xx:
      mean: -1891.5120705925103
      stderr: 126.64288020456125
      samples: 101
    xy:
      mean: 857.0410788301504
      stderr: 53.774546865386775
      samples: 101
    xz:
      mean: -26.538287271676786
      stderr: 14.184716953334844
      samples: 101
    yy:
      mean: -1917.1582969461838
      stderr: 135.70923635293636
      samples: 101
    yz:
      mean: 21.951801953768875
      stderr: 20.94475263302912
      samples: 101
    zz:
      mean: -1576.9643591473027
      stderr: 112.7507981992959
      samples: 101
  stress_kinetic:
    xx:
      mean: -0.0033155602346539013
      stderr: 0.0001693720008419557
      samples: 101
    xy:
      mean: -0.0005542050704021003
      stderr: 4.937699194002545e-05
      samples: 101
    xz:
      mean: 6.107683400128525e-05
      stderr: 3.458096926756896e-05
      samples: 101
    yy:
      mean: -0.003159058325263798
      stderr: 0.00016627028240437088
      samples: 101
    yz:
      mean: 1.0692223107096113e-06
      stderr: 3.459081092996885e-05
      samples: 101
    zz:
      mean: -0.003003965923174193
      stderr: 0.0001719987758636747
      samples: 101
  stress_lubrication:
    xx:
      mean: -1.0027855903036456
      stderr: 0.27478806137588296
      samples: 101
    xy:
      mean: 4.240650061577081
      stderr: 0.2146975064067835
      samples: 101
    xz:
      mean: -0.006371916102137411
      stderr: 0.2483094164385051
      samples: 101
    yy:
      mean: 0.0794995727046543
      stderr: 0.36242361119677236
      samples: 101
    yz:
      mean: 0.18000020079360735
      stderr: 0.1818355419614985
      samples: 101
    zz:
      mean: -0.0970844236400429
      stderr: 0.3232159496400227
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
      mean: 1.3750000000000002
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
  stress_total:
    xx:
      mean: -1892.5181717430492
      stderr: 126.6551887794511
      samples: 101
    xy:
      mean: 863.6561746866566
      stderr: 53.72837824529827
      samples: 101
    xz:
      mean: -26.544598110944893
      stderr: 14.136610893201857
      samples: 101
    yy:
      mean: -1917.0819564318053
      stderr: 135.77782802898582
      samples: 101
    yz:
      mean: 22.131803223784797
      stderr: 20.961578695829186
      samples: 101
    zz:
      mean: -1577.064447536866
      stderr: 112.6882693480277
      samples: 101
run:
  dt: 8.03718916976729e-07
  events: 101
  final_strain: 3.0000006117342704
  output: /work/runs/hs-work/inertia/point-0005.h5
  particle_steps_per_second: 1448359.1573800861
  particles: 500
  seed: 1
  status: complete
  steps: 3732649
  wall_seconds: 1288.578520383

