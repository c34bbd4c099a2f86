coordination:
  Z:
    mean: 3.6634966887417226
    stderr: 0.021160223138712943
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.172565410921724
    stderr: 0.022840451563623847
    samples: 151
  Z_s0_s0:
    mean: 1.984221763833098
    stderr: 0.019833184111062312
    samples: 151
  Z_s0_s1:
    mean: 1.1883436470886255
    stderr: 0.008459543329634864
    samples: 151
  Z_s1:
    mean: 5.004398537115744
    stderr: 0.02278823064256063
    samples: 151
  Z_s1_s0:
    mean: 3.2457744390629624
    stderr: 0.02310591685556988
    samples: 151
  Z_s1_s1:
    mean: 1.7586240980527832
    stderr: 0.01595344795899523
    samples: 151
  Z_sliding:
    mean: 0.8818013245033114
    stderr: 0.00940520635882741
    samples: 151
  Z_sticking:
    mean: 2.78169536423841
    stderr: 0.02765597203914867
    samples: 151
  Z_within_gap_min:
    mean: 4.511470198675494
    stderr: 0.013820505873121903
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 915.8741721854304
    stderr: 5.290055784678233
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.6634966887417226
    stderr: 0.021160223138712943
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.172565410921724
    stderr: 0.022840451563623847
    samples: 151
  Z_s0_s0:
    mean: 1.984221763833098
    stderr: 0.019833184111062312
    samples: 151
  Z_s0_s1:
    mean: 1.1883436470886255
    stderr: 0.008459543329634864
    samples: 151
  Z_s1:
    mean: 5.004398537115744
    stderr: 0.02278823064256063
    samples: 151
  Z_s1_s0:
    mean: 3.2457744390629624
    stderr: 0.02310591685556988
    samples: 151
  Z_s1_s1:
    mean: 1.7586240980527832
    stderr: 0.01595344795899523
    samples: 151
  Z_sliding:
    mean: 0.8818013245033114
    stderr: 0.00940520635882741
    samples: 151
  Z_sticking:
    mean: 2.78169536423841
    stderr: 0.02765597203914867
    samples: 151
  Z_within_gap_min:
    mean: 4.511470198675494
    stderr: 0.013820505873121903
    samples: 151
  Z_without_rattlers:
    mean: 4.046226780867054
    stderr: 0.017215864957242512
    samples: 151
  contacts:
    mean: 915.8741721854304
    stderr: 5.290055784678233
    samples: 151
  rattler_fraction:
    mean: 0.11929801324503313
    stderr: 0.003024340107015083
    samples: 151
force_distribution:
  contacts:
    mean: 913.0322580645161
    stderr: 7.898482071119642
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.24245910020845568
    stderr: 0.006188091348473298
    samples: 31
  fraction_sticking:
    mean: 0.7575408997915442
    stderr: 0.006188091348473299
    samples: 31
  mean_normal_force:
    mean: 4529.294145912806
    stderr: 561.9271374377436
    samples: 31
  mean_tangential_force:
    mean: 1140.2234727484993
    stderr: 138.1207153052163
    samples: 31
  outside_fraction:
    mean: 0.000789310218072162
    stderr: 0.00023362497581755533
    samples: 31
  tangential_outside_fraction:
    mean: 0.00038867352651557845
    stderr: 0.00010872453951635837
    samples: 31
  theta_second_moment:
    mean: 1.7984056079464594
    stderr: 0.013947381418540778
    samples: 31
  theta_second_moment_run: 2.25884294716305
  underflow_fraction:
    mean: 0.00021516655752976826
    stderr: 8.027711079350545e-05
    samples: 31
force_distribution_contact:
  contacts:
    mean: 913.0322580645161
    stderr: 7.898482071119642
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.24245910020845568
    stderr: 0.006188091348473298
    samples: 31
  fraction_sticking:
    mean: 0.7575408997915442
    stderr: 0.006188091348473299
    samples: 31
  mean_normal_force:
    mean: 4529.474472814754
    stderr: 561.8006420252376
    samples: 31
  mean_tangential_force:
    mean: 1140.2234727484993
    stderr: 138.1207153052163
    samples: 31
  outside_fraction:
    mean: 0.0005741436605423936
    stderr: 0.00023742784687738358
    samples: 31
  tangential_outside_fraction:
    mean: 0.00038867352651557845
    stderr: 0.00010872453951635837
    samples: 31
  theta_second_moment:
    mean: 1.7983636831891974
    stderr: 0.01392955747554999
    samples: 31
  theta_second_moment_run: 2.2587724775593334
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1128.3548387096773
    stderr: 5.050433790544364
    samples: 31
  fraction_frictionless:
    mean: 0.19096878980131976
    stderr: 0.0042396339575505645
    samples: 31
  fraction_sliding:
    mean: 0.19584037261020143
    stderr: 0.005281549973016194
    samples: 31
  fraction_sticking:
    mean: 0.6131908375884789
    stderr: 0.007702265618345563
    samples: 31
  mean_normal_force:
    mean: 3693.5034024761553
    stderr: 472.50212466139754
    samples: 31
  mean_tangential_force:
    mean: 929.7009323400985
    stderr: 116.21506492301134
    samples: 31
  outside_fraction:
    mean: 0.1113495136787744
    stderr: 0.0032574023639654736
    samples: 31
  tangential_outside_fraction:
    mean: 0.0023193904967555344
    stderr: 0.00035434948438967985
    samples: 31
  theta_second_moment:
    mean: 2.2255497427304283
    stderr: 0.02647207840344431
    samples: 31
  theta_second_moment_run: 2.7920613233297185
  underflow_fraction:
    mean: 0.10908621767466654
    stderr: 0.002622942370538741
    samples: 31
mobilization:
  contacts:
    mean: 913.0322580645161
    stderr: 7.898482071119642
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.24245910020845568
    stderr: 0.006188091348473298
    samples: 31
  sliding_fraction:
    mean: 0.24245910020845568
    stderr: 0.006188091348473298
    samples: 31
  sticking_fraction:
    mean: 0.7575408997915442
    stderr: 0.006188091348473299
    samples: 31
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 1.15274e-05)
  contact_stiffness: 34456550.80139856
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.44566e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 6.1052e-05 d_s (0.61052 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 1.3692e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 303 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.00098e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: -118.01058634638609
    stderr: 48.54388991392742
    samples: 151
  N2:
    mean: -224.0004322007625
    stderr: 35.89446672989974
    samples: 151
  eta_s:
    mean: 1076.2389337937313
    stderr: 135.34024806430048
    samples: 151
  eta_s_contact:
    mean: 1068.164166727413
    stderr: 135.40126552038728
    samples: 151
  eta_s_kinetic:
    mean: -0.00020584113608850349
    stderr: 2.0398407086303086e-05
    samples: 151
  eta_s_lubrication:
    mean: 5.637472907455568
    stderr: 0.128458295926366
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.4374999999999998
    stderr: 3.8459253727671276e-16
    samples: 151
  max_overlap:
    mean: 0.0007444050855177345
    stderr: 8.995435663033483e-05
    samples: 151
  mean_overlap:
    mean: 0.00013300694613119053
    stderr: 1.6752499983826142e-05
    samples: 151
  particle_pressure:
    mean: 2501.732513232439
    stderr: 340.7692661451495
    samples: 151
  shear_stress:
    mean: 1076.2389337937313
    stderr: 135.34024806430048
    samples: 151
  stress_contact:
    xx:
      mean: -2654.4433742818956
      stderr: 362.46500279283805
      samples: 151
    xy:
      mean: 1068.164166727413
      stderr: 135.40126552038728
      samples: 151
    xz:
      mean: -34.85971082714408
      stderr: 13.198238012807874
      samples: 151
    yy:
      mean: -2537.1956136501494
      stderr: 330.3701196619475
      samples: 151
    yz:
      mean: 28.530154227822347
      stderr: 17.953381845117168
      samples: 151
    zz:
      mean: -2313.505970479651
      stderr: 330.5108717351405
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0016876405454696163
      stderr: 7.527145674966816e-05
      samples: 151
    xy:
      mean: -0.00020584113608850349
      stderr: 2.0398407086303086e-05
      samples: 151
    xz:
      mean: 3.0888533250522806e-05
      stderr: 1.1678958627970924e-05
      samples: 151
    yy:
      mean: -0.001667872918548037
      stderr: 6.642727573156951e-05
      samples: 151
    yz:
      mean: -1.4711332093720887e-05
      stderr: 2.0386191887927305e-05
      samples: 151
    zz:
      mean: -0.001369031085604295
      stderr: 6.931013565304805e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.6279862745095198
      stderr: 0.2197329213535793
      samples: 151
    xy:
      mean: 5.637472907455568
      stderr: 0.128458295926366
      samples: 151
    xz:
      mean: -0.13473597214571043
      stderr: 0.13471336254711433
      samples: 151
    yy:
      mean: 0.1348196725022429
      stderr: 0.23325294435594804
      samples: 151
    yz:
      mean: 0.061236486101083065
      stderr: 0.11670087129559537
      samples: 151
    zz:
      mean: 0.44530986093271846
      stderr: 0.2229712674791996
      samples: 151
  stress_solvent:
    xx:
      mean: 0
      stderr: 0
      samples: 151
    xy:
      mean: 1
      stderr: 0
      samples: 151
    xz:
      mean: 0
      stderr: 0
      samples: 151
    yy:
      mean: 0
      stderr: 0
      samples: 151
    yz:
      mean: 0
      stderr: 0
      samples: 151
    zz:
      mean: 0
      stderr: 0
      samples: 151
  stress_stresslet:
    xx:
      mean: 0
      stderr: 0
      samples: 151
    xy:
      mean: 1.4374999999999998
      stderr: 3.8459253727671276e-16
      samples: 151
    xz:
      mean: 0
      stderr: 0
      samples: 151
    yy:
      mean: 0
      stderr: 0
      samples: 151
    yz:
      mean: 0
      stderr: 0
      samples: 151
    zz:
      mean: 0
      stderr: 0
      samples: 151
  stress_total:
    xx:
      mean: -2655.073048196952
      stderr: 362.5255797788567
      samples: 151
    xy:
      mean: 1076.2389337937313
      stderr: 135.34024806430048
      samples: 151
    xz:
      mean: -34.99441591075651
      stderr: 13.20396622677481
      samples: 151
    yy:
      mean: -2537.0624618505644
      stderr: 330.347345434718
      samples: 151
    yz:
      mean: 28.59137600259134
      stderr: 17.945549121608554
      samples: 151
    zz:
      mean: -2313.0620296498037
      stderr: 330.59072699902293
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0007.h5
  particle_steps_per_second: 1300770.9412462162
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 1152.918974776

