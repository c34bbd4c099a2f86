coordination:
  Z:
    mean: 3.9999867109634533
    stderr: 0.022809539143472918
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.511709601873535
    stderr: 0.01944871091162923
    samples: 301
  Z_s0_s0:
    mean: 2.2215020968356853
    stderr: 0.013550160269639441
    samples: 301
  Z_s0_s1:
    mean: 1.2902075050378528
    stderr: 0.010702195333272713
    samples: 301
  Z_s1:
    mean: 5.333639113403087
    stderr: 0.042852083749569676
    samples: 301
  Z_s1_s0:
    mean: 3.523999603312344
    stderr: 0.029231369343118003
    samples: 301
  Z_s1_s1:
    mean: 1.809639510090742
    stderr: 0.028216960917491117
    samples: 301
  Z_sliding:
    mean: 3.999986710963454
    stderr: 0.022809539143472897
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 5.048279069767438
    stderr: 0.017656354733760933
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 999.9966777408638
    stderr: 5.702384785868224
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.9999867109634533
    stderr: 0.022809539143472918
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.511709601873535
    stderr: 0.01944871091162923
    samples: 301
  Z_s0_s0:
    mean: 2.2215020968356853
    stderr: 0.013550160269639441
    samples: 301
  Z_s0_s1:
    mean: 1.2902075050378528
    stderr: 0.010702195333272713
    samples: 301
  Z_s1:
    mean: 5.333639113403087
    stderr: 0.042852083749569676
    samples: 301
  Z_s1_s0:
    mean: 3.523999603312344
    stderr: 0.029231369343118003
    samples: 301
  Z_s1_s1:
    mean: 1.809639510090742
    stderr: 0.028216960917491117
    samples: 301
  Z_sliding:
    mean: 3.999986710963454
    stderr: 0.022809539143472897
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 5.048279069767438
    stderr: 0.017656354733760933
    samples: 301
  Z_without_rattlers:
    mean: 4.300072925562165
    stderr: 0.01967637635430784
    samples: 301
  contacts:
    mean: 999.9966777408638
    stderr: 5.702384785868224
    samples: 301
  rattler_fraction:
    mean: 0.09673754152823923
    stderr: 0.0020641673867013905
    samples: 301
force_distribution:
  contacts:
    mean: 1000.4098360655738
    stderr: 5.8885064120079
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
    mean: 212.10134250730718
    stderr: 6.603614159085818
    samples: 61
  mean_tangential_force:
    mean: 0.021207040373983587
    stderr: 0.0006580931556752588
    samples: 61
  outside_fraction:
    mean: 0.0017320720740979132
    stderr: 0.00019915839967506657
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007498020903775656
    stderr: 0.00016845130626307495
    samples: 61
  theta_second_moment:
    mean: 1.7142861052013927
    stderr: 0.01252286299530854
    samples: 61
  theta_second_moment_run: 1.7747065631868923
  underflow_fraction:
    mean: 0.0009333153756316186
    stderr: 0.00012563580158921292
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1000.4098360655738
    stderr: 5.8885064120079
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
    mean: 212.0704037398358
    stderr: 6.5809315567525895
    samples: 61
  mean_tangential_force:
    mean: 0.021207040373983587
    stderr: 0.0006580931556752588
    samples: 61
  outside_fraction:
    mean: 0.0007498020903775656
    stderr: 0.00016845130626307495
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007498020903775656
    stderr: 0.00016845130626307495
    samples: 61
  theta_second_moment:
    mean: 1.7136714455904556
    stderr: 0.012372480600653931
    samples: 61
  theta_second_moment_run: 1.7737709418458303
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1262.1639344262296
    stderr: 4.416608833083463
    samples: 61
  fraction_frictionless:
    mean: 0.2075220371803888
    stderr: 0.0024090421908620763
    samples: 61
  fraction_sliding:
    mean: 0.7924779628196111
    stderr: 0.002409042190862076
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 168.59889796028781
    stderr: 5.656594825857816
    samples: 61
  mean_tangential_force:
    mean: 0.016845067518326033
    stderr: 0.0005606256722707238
    samples: 61
  outside_fraction:
    mean: 0.13543888622588957
    stderr: 0.002192914287738686
    samples: 61
  tangential_outside_fraction:
    mean: 0.002684739385734995
    stderr: 0.00031720089525162854
    samples: 61
  theta_second_moment:
    mean: 2.187613589933431
    stderr: 0.0185738925092667
    samples: 61
  theta_second_moment_run: 2.2586892449003915
  underflow_fraction:
    mean: 0.13272836618836065
    stderr: 0.0020772542074430603
    samples: 61
mobilization:
  contacts:
    mean: 1000.4098360655738
    stderr: 5.8885064120079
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
  box: 8.61895 x 8.61895 x 8.61895 (Lees-Edwards offset 6.29933e-05)
  contact_stiffness: 1739349.783909174
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.73935e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00011588 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 353 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.63517e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.6"
rheology:
  N1:
    mean: -4.2042353081914206
    stderr: 1.692969615390448
    samples: 301
  N2:
    mean: -12.616651453841264
    stderr: 1.3548756735958711
    samples: 301
  eta_s:
    mean: 61.48373768658714
    stderr: 1.5772246306045636
    samples: 301
  eta_s_contact:
    mean: 51.21680599019381
    stderr: 1.5635242621495022
    samples: 301
  eta_s_kinetic:
    mean: 0.00013686829187162553
    stderr: 9.598389237105473e-05
    samples: 301
  eta_s_lubrication:
    mean: 7.766794828101488
    stderr: 0.06604193282344152
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4999999999999998
    stderr: 1.2819751242557092e-16
    samples: 301
  max_overlap:
    mean: 0.0007112995686761948
    stderr: 2.1090530928611262e-05
    samples: 301
  mean_overlap:
    mean: 0.00012334961281927574
    stderr: 3.8864765909724954e-06
    samples: 301
  particle_pressure:
    mean: 130.87930375495768
    stderr: 4.816174451134132
    samples: 301
  shear_stress:
    mean: 61.48373768658714
    stderr: 1.5772246306045636
    samples: 301
  stress_contact:
    xx:
      mean: -137.09702836531187
      stderr: 4.9758457725983485
      samples: 301
    xy:
      mean: 51.21680599019381
      stderr: 1.5635242621495022
      samples: 301
    xz:
      mean: -0.5638002973891366
      stderr: 0.7933036619659395
      samples: 301
    yy:
      mean: -133.90520781267008
      stderr: 4.917631081951811
      samples: 301
    yz:
      mean: -0.1887378502122632
      stderr: 0.6969934969962908
      samples: 301
    zz:
      mean: -121.59525019646054
      stderr: 4.649943674237431
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.009147423896417399
      stderr: 0.00026916697144844896
      samples: 301
    xy:
      mean: 0.00013686829187162553
      stderr: 9.598389237105473e-05
      samples: 301
    xz:
      mean: 4.2758949076333995e-05
      stderr: 7.505323190814454e-05
      samples: 301
    yy:
      mean: -0.00923110598221325
      stderr: 0.00028406478113661903
      samples: 301
    yz:
      mean: 8.048829196305579e-05
      stderr: 8.638432372866358e-05
      samples: 301
    zz:
      mean: -0.007678382133500601
      stderr: 0.00026511019923157225
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7815019891574204
      stderr: 0.10595074879636888
      samples: 301
    xy:
      mean: 7.766794828101488
      stderr: 0.06604193282344152
      samples: 301
    xz:
      mean: 0.0042097718537399825
      stderr: 0.058616514093816394
      samples: 301
    yy:
      mean: 0.2309964484780651
      stderr: 0.12135878655063886
      samples: 301
    yz:
      mean: -0.014319901580974055
      stderr: 0.05696871935960745
      samples: 301
    zz:
      mean: 0.5361375622611428
      stderr: 0.11020528147725821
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
      mean: 1.4999999999999998
      stderr: 1.2819751242557092e-16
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
      mean: -137.88767777836566
      stderr: 5.008294756396875
      samples: 301
    xy:
      mean: 61.48373768658714
      stderr: 1.5772246306045636
      samples: 301
    xz:
      mean: -0.5595477665863208
      stderr: 0.8074218938176895
      samples: 301
    yy:
      mean: -133.6834424701742
      stderr: 4.920750021418348
      samples: 301
    yz:
      mean: -0.202977263501275
      stderr: 0.7205763888809993
      samples: 301
    zz:
      mean: -121.066791016333
      stderr: 4.666893531983269
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0003.h5
  particle_steps_per_second: 1582008.86865044
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 103.683363128

