coordination:
  Z:
    mean: 2.946923588039869
    stderr: 0.022148749271275484
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.517092387851061
    stderr: 0.020310440970652988
    samples: 301
  Z_s0_s0:
    mean: 1.5246990904634832
    stderr: 0.02958785624588272
    samples: 301
  Z_s0_s1:
    mean: 0.99239329738758
    stderr: 0.008713416513136457
    samples: 301
  Z_s1:
    mean: 4.120940149749591
    stderr: 0.047981654262617315
    samples: 301
  Z_s1_s0:
    mean: 2.7105667674914464
    stderr: 0.023799331670208652
    samples: 301
  Z_s1_s1:
    mean: 1.410373382258145
    stderr: 0.06678695443608466
    samples: 301
  Z_sliding:
    mean: 0.010152823920265789
    stderr: 0.00038460072779329695
    samples: 301
  Z_sticking:
    mean: 2.9367707641196006
    stderr: 0.022140428382726486
    samples: 301
  Z_within_gap_min:
    mean: 3.9789102990033207
    stderr: 0.015004895256366862
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 736.7308970099667
    stderr: 5.537187317818874
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.946923588039869
    stderr: 0.022148749271275484
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.517092387851061
    stderr: 0.020310440970652988
    samples: 301
  Z_s0_s0:
    mean: 1.5246990904634832
    stderr: 0.02958785624588272
    samples: 301
  Z_s0_s1:
    mean: 0.99239329738758
    stderr: 0.008713416513136457
    samples: 301
  Z_s1:
    mean: 4.120940149749591
    stderr: 0.047981654262617315
    samples: 301
  Z_s1_s0:
    mean: 2.7105667674914464
    stderr: 0.023799331670208652
    samples: 301
  Z_s1_s1:
    mean: 1.410373382258145
    stderr: 0.06678695443608466
    samples: 301
  Z_sliding:
    mean: 0.010152823920265789
    stderr: 0.00038460072779329695
    samples: 301
  Z_sticking:
    mean: 2.9367707641196006
    stderr: 0.022140428382726486
    samples: 301
  Z_within_gap_min:
    mean: 3.9789102990033207
    stderr: 0.015004895256366862
    samples: 301
  Z_without_rattlers:
    mean: 3.525836912441625
    stderr: 0.012572196346033517
    samples: 301
  contacts:
    mean: 736.7308970099667
    stderr: 5.537187317818874
    samples: 301
  rattler_fraction:
    mean: 0.19571428571428579
    stderr: 0.0031425688277588334
    samples: 301
force_distribution:
  contacts:
    mean: 733.2131147540983
    stderr: 6.017507948452491
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.003223131095807232
    stderr: 0.00025758675657429407
    samples: 61
  fraction_sticking:
    mean: 0.9967768689041926
    stderr: 0.0002575867565742939
    samples: 61
  mean_normal_force:
    mean: 3603.1638750414536
    stderr: 311.9125614608128
    samples: 61
  mean_tangential_force:
    mean: 1356.4823808233593
    stderr: 112.98796801367986
    samples: 61
  outside_fraction:
    mean: 0.002384896512368189
    stderr: 0.0002913799129515727
    samples: 61
  tangential_outside_fraction:
    mean: 0.0002875726188344874
    stderr: 8.391303925015053e-05
    samples: 61
  theta_second_moment:
    mean: 1.6935587642670393
    stderr: 0.009396204037102597
    samples: 61
  theta_second_moment_run: 2.4283238600080135
  underflow_fraction:
    mean: 0.0019252874520514819
    stderr: 0.0002176450585917715
    samples: 61
force_distribution_contact:
  contacts:
    mean: 733.2131147540983
    stderr: 6.017507948452491
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.003223131095807232
    stderr: 0.00025758675657429407
    samples: 61
  fraction_sticking:
    mean: 0.9967768689041926
    stderr: 0.0002575867565742939
    samples: 61
  mean_normal_force:
    mean: 3603.0852857884533
    stderr: 311.92298460624914
    samples: 61
  mean_tangential_force:
    mean: 1356.4823808233593
    stderr: 112.98796801367986
    samples: 61
  outside_fraction:
    mean: 0.0004596090603167073
    stderr: 0.00016335002671870417
    samples: 61
  tangential_outside_fraction:
    mean: 0.0002875726188344874
    stderr: 8.391303925015053e-05
    samples: 61
  theta_second_moment:
    mean: 1.6932862321780597
    stderr: 0.009392089634946444
    samples: 61
  theta_second_moment_run: 2.428150020075582
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 993.5901639344262
    stderr: 3.8145883313889275
    samples: 61
  fraction_frictionless:
    mean: 0.26205573666106213
    stderr: 0.0033442900341808033
    samples: 61
  fraction_sliding:
    mean: 0.002378623754028401
    stderr: 0.00019047542519073406
    samples: 61
  fraction_sticking:
    mean: 0.7355656395849094
    stderr: 0.0033393523376790937
    samples: 61
  mean_normal_force:
    mean: 2697.34342812616
    stderr: 247.9866062850675
    samples: 61
  mean_tangential_force:
    mean: 1015.0114610494229
    stderr: 89.77697035831144
    samples: 61
  outside_fraction:
    mean: 0.14834338833451172
    stderr: 0.00252273194002628
    samples: 61
  tangential_outside_fraction:
    mean: 0.0025010270414054427
    stderr: 0.0002985360159212058
    samples: 61
  theta_second_moment:
    mean: 2.3008595071580658
    stderr: 0.018147571763894137
    samples: 61
  theta_second_moment_run: 3.2920609244593533
  underflow_fraction:
    mean: 0.14501582044439365
    stderr: 0.002361368903505744
    samples: 61
mobilization:
  contacts:
    mean: 733.2131147540983
    stderr: 6.017507948452491
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.003223131095807232
    stderr: 0.00025758675657429407
    samples: 61
  sliding_fraction:
    mean: 0.003223131095807232
    stderr: 0.00025758675657429407
    samples: 61
  sticking_fraction:
    mean: 0.9967768689041926
    stderr: 0.0002575867565742939
    samples: 61
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 7.58926e-06)
  contact_stiffness: 43297111.171274535
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.32971e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000189368 d_s (1.89368 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 651 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.84329e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: 57.22562076838906
    stderr: 23.05793549272595
    samples: 301
  N2:
    mean: -300.6803086731131
    stderr: 35.72292122336729
    samples: 301
  eta_s:
    mean: 762.0701258204215
    stderr: 64.02315998240775
    samples: 301
  eta_s_contact:
    mean: 755.1805392209303
    stderr: 63.9975070499889
    samples: 301
  eta_s_kinetic:
    mean: -0.007209420767485417
    stderr: 0.000713908224252935
    samples: 301
  eta_s_lubrication:
    mean: 4.521796020259086
    stderr: 0.12212183601590841
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3750000000000002
    stderr: 0
    samples: 301
  max_overlap:
    mean: 0.00047456175394744156
    stderr: 4.081482441219744e-05
    samples: 301
  mean_overlap:
    mean: 8.861381351195229e-05
    stderr: 7.38053070925912e-06
    samples: 301
  particle_pressure:
    mean: 1615.012970590654
    stderr: 144.01052573801056
    samples: 301
  shear_stress:
    mean: 762.0701258204215
    stderr: 64.02315998240775
    samples: 301
  stress_contact:
    xx:
      mean: -1676.4571886726912
      stderr: 148.5093947421704
      samples: 301
    xy:
      mean: 755.1805392209303
      stderr: 63.9975070499889
      samples: 301
    xz:
      mean: -0.9305256094414085
      stderr: 8.582736209549447
      samples: 301
    yy:
      mean: -1734.515891336039
      stderr: 157.92254104444058
      samples: 301
    yz:
      mean: 11.320374063577482
      stderr: 8.97200582278666
      samples: 301
    zz:
      mean: -1433.7700817770387
      stderr: 126.36871481337826
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.04482031367633924
      stderr: 0.0029371346424071536
      samples: 301
    xy:
      mean: -0.007209420767485417
      stderr: 0.000713908224252935
      samples: 301
    xz:
      mean: -0.00054905695837778
      stderr: 0.0002532105521581638
      samples: 301
    yy:
      mean: -0.043432752119153026
      stderr: 0.0027074850526349853
      samples: 301
    yz:
      mean: -0.00023772585087112735
      stderr: 0.00027232824165761315
      samples: 301
    zz:
      mean: -0.03970228813198216
      stderr: 0.0027125150413396383
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5873173163982601
      stderr: 0.19828635974925096
      samples: 301
    xy:
      mean: 4.521796020259086
      stderr: 0.12212183601590841
      samples: 301
    xz:
      mean: -0.0634023959386346
      stderr: 0.12430375067140696
      samples: 301
    yy:
      mean: 0.2443770170039807
      stderr: 0.18096055941526704
      samples: 301
    yz:
      mean: -0.11199567360018957
      stderr: 0.13101489649406914
      samples: 301
    zz:
      mean: 0.1751456671292082
      stderr: 0.1816155972435061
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
      mean: 1.3750000000000002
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
  stress_total:
    xx:
      mean: -1677.0893263027644
      stderr: 148.53422235644769
      samples: 301
    xy:
      mean: 762.0701258204215
      stderr: 64.02315998240775
      samples: 301
    xz:
      mean: -0.9944770623384248
      stderr: 8.626604615122709
      samples: 301
    yy:
      mean: -1734.3149470711544
      stderr: 157.95793045119623
      samples: 301
    yz:
      mean: 11.20814066412642
      stderr: 9.008060387320432
      samples: 301
    zz:
      mean: -1433.634638398042
      stderr: 126.43041506166102
      samples: 301
run:
  dt: 4.885789156580185e-06
  events: 301
  final_strain: 7.000000855341771
  output: results/point-0048.h5
  particle_steps_per_second: 2103317.6311650597
  particles: 500
  seed: 1
  status: complete
  steps: 1386736
  wall_seconds: 329.654441976

