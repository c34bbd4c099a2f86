coordination:
  Z:
    mean: 2.981289036544851
    stderr: 0.020508845170735937
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5487627761741374
    stderr: 0.018308937202409982
    samples: 301
  Z_s0_s0:
    mean: 1.565673619810105
    stderr: 0.013870576875665928
    samples: 301
  Z_s0_s1:
    mean: 0.9830891563640313
    stderr: 0.006949438293428963
    samples: 301
  Z_s1:
    mean: 4.1626667327812825
    stderr: 0.04224963917138056
    samples: 301
  Z_s1_s0:
    mean: 2.6851539643972817
    stderr: 0.018981301607425383
    samples: 301
  Z_s1_s1:
    mean: 1.4775127683839937
    stderr: 0.04397398764905899
    samples: 301
  Z_sliding:
    mean: 0.010910299003322268
    stderr: 0.00038248731437775526
    samples: 301
  Z_sticking:
    mean: 2.9703787375415294
    stderr: 0.020591458659806258
    samples: 301
  Z_within_gap_min:
    mean: 3.858737541528238
    stderr: 0.01806914602801366
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 745.3222591362127
    stderr: 5.127211292683982
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.981289036544851
    stderr: 0.020508845170735937
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.5487627761741374
    stderr: 0.018308937202409982
    samples: 301
  Z_s0_s0:
    mean: 1.565673619810105
    stderr: 0.013870576875665928
    samples: 301
  Z_s0_s1:
    mean: 0.9830891563640313
    stderr: 0.006949438293428963
    samples: 301
  Z_s1:
    mean: 4.1626667327812825
    stderr: 0.04224963917138056
    samples: 301
  Z_s1_s0:
    mean: 2.6851539643972817
    stderr: 0.018981301607425383
    samples: 301
  Z_s1_s1:
    mean: 1.4775127683839937
    stderr: 0.04397398764905899
    samples: 301
  Z_sliding:
    mean: 0.010910299003322268
    stderr: 0.00038248731437775526
    samples: 301
  Z_sticking:
    mean: 2.9703787375415294
    stderr: 0.020591458659806258
    samples: 301
  Z_within_gap_min:
    mean: 3.858737541528238
    stderr: 0.01806914602801366
    samples: 301
  Z_without_rattlers:
    mean: 3.5199089445158154
    stderr: 0.03004813405140902
    samples: 301
  contacts:
    mean: 745.3222591362127
    stderr: 5.127211292683982
    samples: 301
  rattler_fraction:
    mean: 0.18809966777408627
    stderr: 0.003862949181461364
    samples: 301
force_distribution:
  contacts:
    mean: 743.0491803278688
    stderr: 7.480033800359592
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.0038407337627577617
    stderr: 0.0002961639607409639
    samples: 61
  fraction_sticking:
    mean: 0.9961592662372424
    stderr: 0.00029616396074096406
    samples: 61
  mean_normal_force:
    mean: 2394.1391371878153
    stderr: 215.82422808600023
    samples: 61
  mean_tangential_force:
    mean: 937.734338094635
    stderr: 82.04658361988821
    samples: 61
  outside_fraction:
    mean: 0.0023405127071083856
    stderr: 0.00020600284654334302
    samples: 61
  tangential_outside_fraction:
    mean: 0.00042022752641089075
    stderr: 0.0001338925962985515
    samples: 61
  theta_second_moment:
    mean: 1.7240994266262724
    stderr: 0.00940090431862916
    samples: 61
  theta_second_moment_run: 2.580492987220335
  underflow_fraction:
    mean: 0.0018368224285687854
    stderr: 0.00018569251742160794
    samples: 61
force_distribution_contact:
  contacts:
    mean: 743.0491803278688
    stderr: 7.480033800359592
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.0038407337627577617
    stderr: 0.0002961639607409639
    samples: 61
  fraction_sticking:
    mean: 0.9961592662372424
    stderr: 0.00029616396074096406
    samples: 61
  mean_normal_force:
    mean: 2394.190376573923
    stderr: 215.91261563101767
    samples: 61
  mean_tangential_force:
    mean: 937.734338094635
    stderr: 82.04658361988821
    samples: 61
  outside_fraction:
    mean: 0.0005036902785396003
    stderr: 0.00013701884604003331
    samples: 61
  tangential_outside_fraction:
    mean: 0.00042022752641089075
    stderr: 0.0001338925962985515
    samples: 61
  theta_second_moment:
    mean: 1.7238059572863464
    stderr: 0.009401300322782368
    samples: 61
  theta_second_moment_run: 2.580526240793095
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 964.7704918032787
    stderr: 6.190047386133293
    samples: 61
  fraction_frictionless:
    mean: 0.23002617473610387
    stderr: 0.002761450428261485
    samples: 61
  fraction_sliding:
    mean: 0.0029630623920914897
    stderr: 0.00022860930568515403
    samples: 61
  fraction_sticking:
    mean: 0.7670107628718048
    stderr: 0.0027336179278322575
    samples: 61
  mean_normal_force:
    mean: 1863.9286261393656
    stderr: 175.17993465764636
    samples: 61
  mean_tangential_force:
    mean: 730.1183538862934
    stderr: 66.66279810006016
    samples: 61
  outside_fraction:
    mean: 0.1331954543966315
    stderr: 0.00206268128942806
    samples: 61
  tangential_outside_fraction:
    mean: 0.002428433792803976
    stderr: 0.0003210742509863417
    samples: 61
  theta_second_moment:
    mean: 2.2449532577654607
    stderr: 0.015958810061001995
    samples: 61
  theta_second_moment_run: 3.354980070921393
  underflow_fraction:
    mean: 0.13012203683435541
    stderr: 0.0019565236055862577
    samples: 61
mobilization:
  contacts:
    mean: 743.0491803278688
    stderr: 7.480033800359592
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.0038407337627577617
    stderr: 0.0002961639607409639
    samples: 61
  sliding_fraction:
    mean: 0.0038407337627577617
    stderr: 0.0002961639607409639
    samples: 61
  sticking_fraction:
    mean: 0.9961592662372424
    stderr: 0.00029616396074096406
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 1.78108e-05)
  contact_stiffness: 17713807.747668527
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.77138e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000188642 d_s (1.88642 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 591 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.64998e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.54"
rheology:
  N1:
    mean: 11.696398396379779
    stderr: 16.79431724804134
    samples: 301
  N2:
    mean: -184.10671245609655
    stderr: 21.778460856842475
    samples: 301
  eta_s:
    mean: 495.9723240165651
    stderr: 87.8648949695868
    samples: 301
  eta_s_contact:
    mean: 489.5421469093047
    stderr: 87.86851220956626
    samples: 301
  eta_s_kinetic:
    mean: -0.004475820655233156
    stderr: 0.0006514471344048089
    samples: 301
  eta_s_lubrication:
    mean: 4.084652927916206
    stderr: 0.08931244701967868
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3500000000000059
    stderr: 3.589530347915986e-15
    samples: 301
  max_overlap:
    mean: 0.0007686348150592007
    stderr: 0.00015883960487947968
    samples: 301
  mean_overlap:
    mean: 0.00013829401848381684
    stderr: 2.796904317905312e-05
    samples: 301
  particle_pressure:
    mean: 1025.033124814599
    stderr: 225.05909771690133
    samples: 301
  shear_stress:
    mean: 495.9723240165651
    stderr: 87.8648949695868
    samples: 301
  stress_contact:
    xx:
      mean: -1078.1174918999727
      stderr: 232.4911734310346
      samples: 301
    xy:
      mean: 489.5421469093047
      stderr: 87.86851220956626
      samples: 301
    xz:
      mean: -12.718860008419618
      stderr: 9.52183596011907
      samples: 301
    yy:
      mean: -1090.5485972871058
      stderr: 233.2963699978021
      samples: 301
    yz:
      mean: -1.7014625655139872
      stderr: 8.156491052822169
      samples: 301
    zz:
      mean: -906.6269140392078
      stderr: 209.34399646039506
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.0343648905479126
      stderr: 0.0036660873801572635
      samples: 301
    xy:
      mean: -0.004475820655233156
      stderr: 0.0006514471344048089
      samples: 301
    xz:
      mean: -0.00023768334512991654
      stderr: 0.0003152605930934795
      samples: 301
    yy:
      mean: -0.032980153231865886
      stderr: 0.004241454982334781
      samples: 301
    yz:
      mean: 0.000216607411604563
      stderr: 0.00017457960297017461
      samples: 301
    zz:
      mean: -0.02875747993847889
      stderr: 0.0033343741216722155
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.4525732451902186
      stderr: 0.16957837812280155
      samples: 301
    xy:
      mean: 4.084652927916206
      stderr: 0.08931244701967868
      samples: 301
    xz:
      mean: 0.10499560109246438
      stderr: 0.08262165587394414
      samples: 301
    yy:
      mean: 0.2807490082474659
      stderr: 0.15050969000263653
      samples: 301
    yz:
      mean: 0.21133650340460575
      stderr: 0.09568723176201563
      samples: 301
    zz:
      mean: 0.46155554315303293
      stderr: 0.14628701038370004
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
      mean: 1.3500000000000059
      stderr: 3.589530347915986e-15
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
      mean: -1078.6044300357107
      stderr: 232.58260415181076
      samples: 301
    xy:
      mean: 495.9723240165651
      stderr: 87.8648949695868
      samples: 301
    xz:
      mean: -12.61410209067229
      stderr: 9.553756732812941
      samples: 301
    yy:
      mean: -1090.3008284320906
      stderr: 233.41730924063606
      samples: 301
    yz:
      mean: -1.4899094546977918
      stderr: 8.213321674781568
      samples: 301
    zz:
      mean: -906.1941159759945
      stderr: 209.39263919528236
      samples: 301
run:
  dt: 7.638502379475816e-06
  events: 301
  final_strain: 7.000001995156919
  output: results/point-0046.h5
  particle_steps_per_second: 1583034.3892295475
  particles: 500
  seed: 1
  status: complete
  steps: 889487
  wall_seconds: 280.943675656

