coordination:
  Z:
    mean: 2.1975149501661133
    stderr: 0.05749489563583412
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.8907739229889433
    stderr: 0.05090124774435932
    samples: 301
  Z_s0_s0:
    mean: 1.169398907103826
    stderr: 0.03071395861609678
    samples: 301
  Z_s0_s1:
    mean: 0.721375015885119
    stderr: 0.02137199268499596
    samples: 301
  Z_s1:
    mean: 3.035329994545543
    stderr: 0.08402865919184815
    samples: 301
  Z_s1_s0:
    mean: 1.9703228045817416
    stderr: 0.058374248676929294
    samples: 301
  Z_s1_s1:
    mean: 1.0650071899638027
    stderr: 0.03694547662519956
    samples: 301
  Z_sliding:
    mean: 0.02223255813953482
    stderr: 0.0008333259638436751
    samples: 301
  Z_sticking:
    mean: 2.1752823920265794
    stderr: 0.05693715794184103
    samples: 301
  Z_within_gap_min:
    mean: 2.893847176079736
    stderr: 0.05409479617901326
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 549.3787375415283
    stderr: 14.373723908958524
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.1975149501661133
    stderr: 0.05749489563583412
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.8907739229889433
    stderr: 0.05090124774435932
    samples: 301
  Z_s0_s0:
    mean: 1.169398907103826
    stderr: 0.03071395861609678
    samples: 301
  Z_s0_s1:
    mean: 0.721375015885119
    stderr: 0.02137199268499596
    samples: 301
  Z_s1:
    mean: 3.035329994545543
    stderr: 0.08402865919184815
    samples: 301
  Z_s1_s0:
    mean: 1.9703228045817416
    stderr: 0.058374248676929294
    samples: 301
  Z_s1_s1:
    mean: 1.0650071899638027
    stderr: 0.03694547662519956
    samples: 301
  Z_sliding:
    mean: 0.02223255813953482
    stderr: 0.0008333259638436751
    samples: 301
  Z_sticking:
    mean: 2.1752823920265794
    stderr: 0.05693715794184103
    samples: 301
  Z_within_gap_min:
    mean: 2.893847176079736
    stderr: 0.05409479617901326
    samples: 301
  Z_without_rattlers:
    mean: 2.805915733447906
    stderr: 0.035941255360033224
    samples: 301
  contacts:
    mean: 549.3787375415283
    stderr: 14.373723908958524
    samples: 301
  rattler_fraction:
    mean: 0.3458006644518267
    stderr: 0.018600562747156865
    samples: 301
force_distribution:
  contacts:
    mean: 549.3770491803278
    stderr: 10.709512899151537
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.010696818989024344
    stderr: 0.0006305762970245177
    samples: 61
  fraction_sticking:
    mean: 0.9893031810109758
    stderr: 0.0006305762970245178
    samples: 61
  mean_normal_force:
    mean: 105.30315335456386
    stderr: 6.413980619583878
    samples: 61
  mean_tangential_force:
    mean: 49.20691869273363
    stderr: 2.660172271999794
    samples: 61
  outside_fraction:
    mean: 0.0029640633048809923
    stderr: 0.00034333062640185257
    samples: 61
  tangential_outside_fraction:
    mean: 0.00039259719114311914
    stderr: 0.0001065604718488949
    samples: 61
  theta_second_moment:
    mean: 1.8516270070234744
    stderr: 0.02146195993458113
    samples: 61
  theta_second_moment_run: 1.9366777373640538
  underflow_fraction:
    mean: 0.001403492149636328
    stderr: 0.0001929097929712443
    samples: 61
force_distribution_contact:
  contacts:
    mean: 549.3770491803278
    stderr: 10.709512899151537
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.010696818989024344
    stderr: 0.0006305762970245177
    samples: 61
  fraction_sticking:
    mean: 0.9893031810109758
    stderr: 0.0006305762970245178
    samples: 61
  mean_normal_force:
    mean: 105.32881510321405
    stderr: 6.437148628910017
    samples: 61
  mean_tangential_force:
    mean: 49.20691869273363
    stderr: 2.660172271999794
    samples: 61
  outside_fraction:
    mean: 0.0015281730472941695
    stderr: 0.00031650083173584794
    samples: 61
  tangential_outside_fraction:
    mean: 0.00039259719114311914
    stderr: 0.0001065604718488949
    samples: 61
  theta_second_moment:
    mean: 1.8505383715193167
    stderr: 0.02140834483085851
    samples: 61
  theta_second_moment_run: 1.9359031567860596
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 722.7868852459017
    stderr: 9.78704386832771
    samples: 61
  fraction_frictionless:
    mean: 0.2402710611200839
    stderr: 0.003527404770566495
    samples: 61
  fraction_sliding:
    mean: 0.008103235144588314
    stderr: 0.0004722293532006244
    samples: 61
  fraction_sticking:
    mean: 0.7516257037353277
    stderr: 0.0035519438288739717
    samples: 61
  mean_normal_force:
    mean: 80.36500459298709
    stderr: 5.393451320644914
    samples: 61
  mean_tangential_force:
    mean: 37.491241060523365
    stderr: 2.2484237648015837
    samples: 61
  outside_fraction:
    mean: 0.15582865867434498
    stderr: 0.003105536292043371
    samples: 61
  tangential_outside_fraction:
    mean: 0.004025312763762858
    stderr: 0.0005029675236303181
    samples: 61
  theta_second_moment:
    mean: 2.4670576331301395
    stderr: 0.0329130045238774
    samples: 61
  theta_second_moment_run: 2.5711626693662226
  underflow_fraction:
    mean: 0.1501900101596446
    stderr: 0.0028546018588948866
    samples: 61
mobilization:
  contacts:
    mean: 549.3770491803278
    stderr: 10.709512899151537
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.010696818989024344
    stderr: 0.0006305762970245177
    samples: 61
  sliding_fraction:
    mean: 0.010696818989024344
    stderr: 0.0006305762970245177
    samples: 61
  sticking_fraction:
    mean: 0.9893031810109758
    stderr: 0.0006305762970245178
    samples: 61
physics:
  box: 9.41714 x 9.41714 x 9.41714 (Lees-Edwards offset 6.8827e-05)
  contact_stiffness: 740567.4077522903
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 740567 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000118877 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 275 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.90304e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.46"
rheology:
  N1:
    mean: 0.06467627118797589
    stderr: 1.0340610031819306
    samples: 301
  N2:
    mean: -11.710394537334189
    stderr: 0.6257181720593877
    samples: 301
  eta_s:
    mean: 27.233163625776882
    stderr: 1.762843970899575
    samples: 301
  eta_s_contact:
    mean: 22.696030695248293
    stderr: 1.7632035530288606
    samples: 301
  eta_s_kinetic:
    mean: 0.0008137031675261436
    stderr: 6.855700183258782e-05
    samples: 301
  eta_s_lubrication:
    mean: 2.386319227361064
    stderr: 0.03710079177680877
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.149999999999997
    stderr: 1.666567661532422e-15
    samples: 301
  max_overlap:
    mean: 0.0008681565747654703
    stderr: 4.3898000478780954e-05
    samples: 301
  mean_overlap:
    mean: 0.00014406710577737238
    stderr: 1.0436655177100196e-05
    samples: 301
  particle_pressure:
    mean: 27.697344465833876
    stderr: 2.6511652919284545
    samples: 301
  shear_stress:
    mean: 27.233163625776882
    stderr: 1.762843970899575
    samples: 301
  stress_contact:
    xx:
      mean: -31.076977312004033
      stderr: 2.8287712065523247
      samples: 301
    xy:
      mean: 22.696030695248293
      stderr: 1.7632035530288606
      samples: 301
    xz:
      mean: 0.887187527668641
      stderr: 0.29612452636075565
      samples: 301
    yy:
      mean: -31.862313556842572
      stderr: 2.71611998953836
      samples: 301
    yz:
      mean: -0.7071996056232916
      stderr: 0.21390092557706636
      samples: 301
    zz:
      mean: -20.08810999967958
      stderr: 2.5375008589572174
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.004595400257533093
      stderr: 0.00015692726511288738
      samples: 301
    xy:
      mean: 0.0008137031675261436
      stderr: 6.855700183258782e-05
      samples: 301
    xz:
      mean: -4.2825441006858016e-05
      stderr: 4.246060428276774e-05
      samples: 301
    yy:
      mean: -0.004723301392890686
      stderr: 0.0001580693177829672
      samples: 301
    yz:
      mean: -2.509632600906371e-05
      stderr: 4.3458493648648254e-05
      samples: 301
    zz:
      mean: -0.0031720845437289437
      stderr: 0.0002748570552419071
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.476119085225071
      stderr: 0.04222449092219554
      samples: 301
    xy:
      mean: 2.386319227361064
      stderr: 0.03710079177680877
      samples: 301
    xz:
      mean: -0.0031297212933246716
      stderr: 0.019659139999312986
      samples: 301
    yy:
      mean: 0.24466878956088678
      stderr: 0.04362954341235863
      samples: 301
    yz:
      mean: 0.017427888185302342
      stderr: 0.020982528546200346
      samples: 301
    zz:
      mean: 0.17930855288291947
      stderr: 0.04239356149954145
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
      mean: 1.149999999999997
      stderr: 1.666567661532422e-15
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
      mean: -31.557691797486612
      stderr: 2.8266134101154776
      samples: 301
    xy:
      mean: 27.233163625776882
      stderr: 1.762843970899575
      samples: 301
    xz:
      mean: 0.8840149809343099
      stderr: 0.2958798484801616
      samples: 301
    yy:
      mean: -31.622368068674586
      stderr: 2.719885536865889
      samples: 301
    yz:
      mean: -0.6897968137639984
      stderr: 0.228008716005164
      samples: 301
    zz:
      mean: -19.91197353134039
      stderr: 2.524225841045603
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0042.h5
  particle_steps_per_second: 2075940.3445131648
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 79.013831218

