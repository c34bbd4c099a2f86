coordination:
  Z:
    mean: 2.6277873754152816
    stderr: 0.02036207564783348
    samples: 301
  Z_frictionless:
    mean: 2.6254617940199334
    stderr: 0.020424275378295362
    samples: 301
  Z_s0:
    mean: 2.304485957554961
    stderr: 0.019743667307959022
    samples: 301
  Z_s0_s0:
    mean: 1.478169308134996
    stderr: 0.027878442605865177
    samples: 301
  Z_s0_s1:
    mean: 0.8263166494199655
    stderr: 0.008778216292093648
    samples: 301
  Z_s1:
    mean: 3.510834531660634
    stderr: 0.03790827068708524
    samples: 301
  Z_s1_s0:
    mean: 2.256954430505281
    stderr: 0.023976322111240827
    samples: 301
  Z_s1_s1:
    mean: 1.2538801011553518
    stderr: 0.02021725427286438
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0.002325581395348838
    stderr: 0.0006362228454658412
    samples: 301
  Z_within_gap_min:
    mean: 3.7460465116279082
    stderr: 0.021182170179706795
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 656.9468438538206
    stderr: 5.090518911958376
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.6277873754152816
    stderr: 0.02036207564783348
    samples: 301
  Z_frictionless:
    mean: 2.6254617940199334
    stderr: 0.020424275378295362
    samples: 301
  Z_s0:
    mean: 2.304485957554961
    stderr: 0.019743667307959022
    samples: 301
  Z_s0_s0:
    mean: 1.478169308134996
    stderr: 0.027878442605865177
    samples: 301
  Z_s0_s1:
    mean: 0.8263166494199655
    stderr: 0.008778216292093648
    samples: 301
  Z_s1:
    mean: 3.510834531660634
    stderr: 0.03790827068708524
    samples: 301
  Z_s1_s0:
    mean: 2.256954430505281
    stderr: 0.023976322111240827
    samples: 301
  Z_s1_s1:
    mean: 1.2538801011553518
    stderr: 0.02021725427286438
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0.002325581395348838
    stderr: 0.0006362228454658412
    samples: 301
  Z_within_gap_min:
    mean: 3.7460465116279082
    stderr: 0.021182170179706795
    samples: 301
  Z_without_rattlers:
    mean: 3.1320726413802182
    stderr: 0.028229811033620454
    samples: 301
  contacts:
    mean: 656.9468438538206
    stderr: 5.090518911958376
    samples: 301
  rattler_fraction:
    mean: 0.2780930232558141
    stderr: 0.006516777154847057
    samples: 301
force_distribution:
  contacts:
    mean: 657.9344262295082
    stderr: 6.4798068704767955
    samples: 61
  fraction_frictionless:
    mean: 0.9991109105728778
    stderr: 0.0002948019132411264
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0.0008890894271220012
    stderr: 0.0002948019132411256
    samples: 61
  mean_normal_force:
    mean: 44.31927868175738
    stderr: 0.6410632197543008
    samples: 61
  mean_tangential_force:
    mean: 0.03095097489001874
    stderr: 0.01218457501164913
    samples: 61
  outside_fraction:
    mean: 0.00357908019031545
    stderr: 0.0004031463020482767
    samples: 61
  tangential_outside_fraction:
    mean: 0.004930405004949279
    stderr: 0.0009482296758544272
    samples: 11
  theta_second_moment:
    mean: 1.8150829069429033
    stderr: 0.020327255820683583
    samples: 61
  theta_second_moment_run: 1.8407327530974347
  underflow_fraction:
    mean: 0.002130740841241102
    stderr: 0.0002294069801886492
    samples: 61
force_distribution_contact:
  contacts:
    mean: 657.9344262295082
    stderr: 6.4798068704767955
    samples: 61
  fraction_frictionless:
    mean: 0.9991109105728778
    stderr: 0.0002948019132411264
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0.0008890894271220012
    stderr: 0.0002948019132411256
    samples: 61
  mean_normal_force:
    mean: 44.32464798815345
    stderr: 0.6405332718527434
    samples: 61
  mean_tangential_force:
    mean: 0.03095097489001874
    stderr: 0.01218457501164913
    samples: 61
  outside_fraction:
    mean: 0.0015001013498201962
    stderr: 0.0003084551065296977
    samples: 61
  tangential_outside_fraction:
    mean: 0.004930405004949279
    stderr: 0.0009482296758544272
    samples: 11
  theta_second_moment:
    mean: 1.814121617687769
    stderr: 0.02038386200742134
    samples: 61
  theta_second_moment_run: 1.8396073455623523
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 936.5737704918033
    stderr: 4.48224262906502
    samples: 61
  fraction_frictionless:
    mean: 0.9993754597817874
    stderr: 0.00020636833102788266
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0.0006245402182127985
    stderr: 0.00020636833102788285
    samples: 61
  mean_normal_force:
    mean: 31.090661437035045
    stderr: 0.49470604296807774
    samples: 61
  mean_tangential_force:
    mean: 0.02171045668759004
    stderr: 0.008537674916505589
    samples: 61
  outside_fraction:
    mean: 0.20363004341316232
    stderr: 0.002738545723595993
    samples: 61
  tangential_outside_fraction:
    mean: 0.0034633593919073365
    stderr: 0.0006586577863625274
    samples: 11
  theta_second_moment:
    mean: 2.721763716747868
    stderr: 0.040435017318031743
    samples: 61
  theta_second_moment_run: 2.7487167083415756
  underflow_fraction:
    mean: 0.19596100659907115
    stderr: 0.0024689725006454563
    samples: 61
mobilization:
  contacts:
    mean: 657.9344262295082
    stderr: 6.4798068704767955
    samples: 61
  frictional_fraction:
    mean: 0.0008890894271220012
    stderr: 0.0002948019132411256
    samples: 61
  mobilized_fraction:
    mean: 0
    stderr: 0
    samples: 61
  sliding_fraction:
    mean: 0
    stderr: 0
    samples: 61
  sticking_fraction:
    mean: 0.0008890894271220012
    stderr: 0.0002948019132411256
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 6.52449e-05)
  contact_stiffness: 422274.5540382937
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 422275 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000116188 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 231 times so far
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
    mean: -2.3781807931195913
    stderr: 0.4257040041144267
    samples: 301
  N2:
    mean: -3.340247071891141
    stderr: 0.36710226871298496
    samples: 301
  eta_s:
    mean: 16.974402015577745
    stderr: 0.2488910620052573
    samples: 301
  eta_s_contact:
    mean: 9.361443153695332
    stderr: 0.235202324204183
    samples: 301
  eta_s_kinetic:
    mean: 0.000566245967341232
    stderr: 2.2375972653497022e-05
    samples: 301
  eta_s_lubrication:
    mean: 5.262392615915054
    stderr: 0.03325365318650922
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
    mean: 0.000615233213498549
    stderr: 1.9333609700758687e-05
    samples: 301
  mean_overlap:
    mean: 0.00010449571349291337
    stderr: 3.4879564756885053e-06
    samples: 301
  particle_pressure:
    mean: 15.92467908352417
    stderr: 0.664514820958155
    samples: 301
  shear_stress:
    mean: 16.974402015577745
    stderr: 0.2488910620052573
    samples: 301
  stress_contact:
    xx:
      mean: -17.89684475004215
      stderr: 0.649180452258336
      samples: 301
    xy:
      mean: 9.361443153695332
      stderr: 0.235202324204183
      samples: 301
    xz:
      mean: -0.3118187717690923
      stderr: 0.10780828803847345
      samples: 301
    yy:
      mean: -16.492051552952297
      stderr: 0.7508894793159776
      samples: 301
    yz:
      mean: 0.06724826099342253
      stderr: 0.09588681567263353
      samples: 301
    zz:
      mean: -13.365334692226773
      stderr: 0.519730354864742
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.002826806128273197
      stderr: 7.637424651581919e-05
      samples: 301
    xy:
      mean: 0.000566245967341232
      stderr: 2.2375972653497022e-05
      samples: 301
    xz:
      mean: 4.13832600699169e-06
      stderr: 3.2024767622993615e-05
      samples: 301
    yy:
      mean: -0.0029511644572487172
      stderr: 0.00013059014179855443
      samples: 301
    yz:
      mean: -2.1994941533115724e-05
      stderr: 6.602539285721455e-05
      samples: 301
    zz:
      mean: -0.001926095324010482
      stderr: 5.3700753146762564e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7238770800638681
      stderr: 0.07820879933314588
      samples: 301
    xy:
      mean: 5.262392615915054
      stderr: 0.03325365318650922
      samples: 301
    xz:
      mean: 0.002804077627415443
      stderr: 0.044748738221453505
      samples: 301
    yy:
      mean: 0.24963487429484185
      stderr: 0.06452418687463975
      samples: 301
    yz:
      mean: 0.01218512714118074
      stderr: 0.02945482558949982
      samples: 301
    zz:
      mean: 0.4621400163272347
      stderr: 0.07852844641378268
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
      mean: -18.623548636234286
      stderr: 0.6646955810366614
      samples: 301
    xy:
      mean: 16.974402015577745
      stderr: 0.2488910620052573
      samples: 301
    xz:
      mean: -0.3090105558156701
      stderr: 0.13820310170968123
      samples: 301
    yy:
      mean: -16.245367843114675
      stderr: 0.7887978652688098
      samples: 301
    yz:
      mean: 0.07941139319307015
      stderr: 0.11419520703525306
      samples: 301
    zz:
      mean: -12.905120771223544
      stderr: 0.5330008653306793
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0055.h5
  particle_steps_per_second: 1562015.3929181716
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 105.010488849

