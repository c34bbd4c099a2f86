coordination:
  Z:
    mean: 3.1820662251655634
    stderr: 0.02832001687667106
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.7232294720081045
    stderr: 0.03195001850315206
    samples: 151
  Z_s0_s0:
    mean: 1.6686208518799979
    stderr: 0.03346698045242176
    samples: 151
  Z_s0_s1:
    mean: 1.0546086201281075
    stderr: 0.008007045668685552
    samples: 151
  Z_s1:
    mean: 4.435306909162793
    stderr: 0.03284577316640263
    samples: 151
  Z_s1_s0:
    mean: 2.8804981713946822
    stderr: 0.021869990408499365
    samples: 151
  Z_s1_s1:
    mean: 1.5548087377681126
    stderr: 0.024771543801273017
    samples: 151
  Z_sliding:
    mean: 0.32156291390728453
    stderr: 0.0030742053786776305
    samples: 151
  Z_sticking:
    mean: 2.860503311258277
    stderr: 0.027474492017928485
    samples: 151
  Z_within_gap_min:
    mean: 4.0363178807947016
    stderr: 0.029806766083441072
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 795.5165562913908
    stderr: 7.080004219167775
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.1820662251655634
    stderr: 0.02832001687667106
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.7232294720081045
    stderr: 0.03195001850315206
    samples: 151
  Z_s0_s0:
    mean: 1.6686208518799979
    stderr: 0.03346698045242176
    samples: 151
  Z_s0_s1:
    mean: 1.0546086201281075
    stderr: 0.008007045668685552
    samples: 151
  Z_s1:
    mean: 4.435306909162793
    stderr: 0.03284577316640263
    samples: 151
  Z_s1_s0:
    mean: 2.8804981713946822
    stderr: 0.021869990408499365
    samples: 151
  Z_s1_s1:
    mean: 1.5548087377681126
    stderr: 0.024771543801273017
    samples: 151
  Z_sliding:
    mean: 0.32156291390728453
    stderr: 0.0030742053786776305
    samples: 151
  Z_sticking:
    mean: 2.860503311258277
    stderr: 0.027474492017928485
    samples: 151
  Z_within_gap_min:
    mean: 4.0363178807947016
    stderr: 0.029806766083441072
    samples: 151
  Z_without_rattlers:
    mean: 3.665808334224811
    stderr: 0.012366063873149657
    samples: 151
  contacts:
    mean: 795.5165562913908
    stderr: 7.080004219167775
    samples: 151
  rattler_fraction:
    mean: 0.16966887417218543
    stderr: 0.005121703801058756
    samples: 151
force_distribution:
  contacts:
    mean: 796.4516129032259
    stderr: 5.049824591796077
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.10400450129801536
    stderr: 0.0020764863669164436
    samples: 31
  fraction_sticking:
    mean: 0.8959954987019847
    stderr: 0.0020764863669164436
    samples: 31
  mean_normal_force:
    mean: 1978.875528969923
    stderr: 123.56327813325471
    samples: 31
  mean_tangential_force:
    mean: 683.1180106678851
    stderr: 41.63517572166747
    samples: 31
  outside_fraction:
    mean: 0.0010694663802179464
    stderr: 0.00043479222299417405
    samples: 31
  tangential_outside_fraction:
    mean: 0.0006550253369243843
    stderr: 0.0002628385080624332
    samples: 31
  theta_second_moment:
    mean: 1.752962844117116
    stderr: 0.02182676094509344
    samples: 31
  theta_second_moment_run: 1.9344876585011777
  underflow_fraction:
    mean: 0.0004500453534436382
    stderr: 0.00013934613781646247
    samples: 31
force_distribution_contact:
  contacts:
    mean: 796.4516129032259
    stderr: 5.049824591796077
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.10400450129801536
    stderr: 0.0020764863669164436
    samples: 31
  fraction_sticking:
    mean: 0.8959954987019847
    stderr: 0.0020764863669164436
    samples: 31
  mean_normal_force:
    mean: 1979.0517387034945
    stderr: 123.57051960805865
    samples: 31
  mean_tangential_force:
    mean: 683.1180106678851
    stderr: 41.63517572166747
    samples: 31
  outside_fraction:
    mean: 0.000619421026774308
    stderr: 0.0003472490240266159
    samples: 31
  tangential_outside_fraction:
    mean: 0.0006550253369243843
    stderr: 0.0002628385080624332
    samples: 31
  theta_second_moment:
    mean: 1.752911135473293
    stderr: 0.021823318390662694
    samples: 31
  theta_second_moment_run: 1.9345076146956741
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1006.483870967742
    stderr: 4.506559836711938
    samples: 31
  fraction_frictionless:
    mean: 0.2087009517265132
    stderr: 0.004017801083000839
    samples: 31
  fraction_sliding:
    mean: 0.08223710151228947
    stderr: 0.0015839866404934288
    samples: 31
  fraction_sticking:
    mean: 0.7090619467611973
    stderr: 0.004294105411235529
    samples: 31
  mean_normal_force:
    mean: 1576.849875094209
    stderr: 104.53635570369256
    samples: 31
  mean_tangential_force:
    mean: 544.0847040461254
    stderr: 35.29519903679039
    samples: 31
  outside_fraction:
    mean: 0.12019751491729723
    stderr: 0.00282689102959754
    samples: 31
  tangential_outside_fraction:
    mean: 0.002440908030218047
    stderr: 0.00044666145316819736
    samples: 31
  theta_second_moment:
    mean: 2.217429370112718
    stderr: 0.03169061522802822
    samples: 31
  theta_second_moment_run: 2.4448760072591598
  underflow_fraction:
    mean: 0.11784468832203678
    stderr: 0.002646574809246167
    samples: 31
mobilization:
  contacts:
    mean: 796.4516129032259
    stderr: 5.049824591796077
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.10400450129801536
    stderr: 0.0020764863669164436
    samples: 31
  sliding_fraction:
    mean: 0.10400450129801536
    stderr: 0.0020764863669164436
    samples: 31
  sticking_fraction:
    mean: 0.8959954987019847
    stderr: 0.0020764863669164436
    samples: 31
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 1.17006e-05)
  contact_stiffness: 12860311.071546035
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.28603e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000151263 d_s (1.51263 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 2.24119e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 286 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.84329e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.33362e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.33362e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: 0.4654424285587646
    stderr: 24.467621124484857
    samples: 151
  N2:
    mean: -158.6818966945374
    stderr: 29.297246544951733
    samples: 151
  eta_s:
    mean: 441.1261069860753
    stderr: 28.65981279145234
    samples: 151
  eta_s_contact:
    mean: 434.1507547879784
    stderr: 28.63043620435224
    samples: 151
  eta_s_kinetic:
    mean: -0.00016642178815797892
    stderr: 1.2042415900825102e-05
    samples: 151
  eta_s_lubrication:
    mean: 4.600518619884831
    stderr: 0.1094871313487419
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.3750000000000002
    stderr: 0
    samples: 151
  max_overlap:
    mean: 0.0008193183638666919
    stderr: 4.973521197523653e-05
    samples: 151
  mean_overlap:
    mean: 0.00015484357819796994
    stderr: 9.544180157265657e-06
    samples: 151
  particle_pressure:
    mean: 893.913248251264
    stderr: 59.35557692736111
    samples: 151
  shear_stress:
    mean: 441.1261069860753
    stderr: 28.65981279145234
    samples: 151
  stress_contact:
    xx:
      mean: -945.8497737381501
      stderr: 46.17382478472441
      samples: 151
    xy:
      mean: 434.1507547879784
      stderr: 28.63043620435224
      samples: 151
    xz:
      mean: -0.9020277406518498
      stderr: 9.189745081763006
      samples: 151
    yy:
      mean: -947.2005041297966
      stderr: 69.28775019272611
      samples: 151
    yz:
      mean: 5.192379795880103
      stderr: 13.434151865559837
      samples: 151
    zz:
      mean: -788.9082555527444
      stderr: 52.98535687825261
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0015609712111983585
      stderr: 8.81715695811571e-05
      samples: 151
    xy:
      mean: -0.00016642178815797892
      stderr: 1.2042415900825102e-05
      samples: 151
    xz:
      mean: 1.690508934146066e-05
      stderr: 2.4672346139380468e-05
      samples: 151
    yy:
      mean: -0.0014569867390224868
      stderr: 7.948980930791772e-05
      samples: 151
    yz:
      mean: -6.496549582891822e-06
      stderr: 1.2392101076638796e-05
      samples: 151
    zz:
      mean: -0.001247593946976813
      stderr: 7.128869111388052e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.6455841543763663
      stderr: 0.19196791260402538
      samples: 151
    xy:
      mean: 4.600518619884831
      stderr: 0.1094871313487419
      samples: 151
    xz:
      mean: -0.06951162541215514
      stderr: 0.12280351883118697
      samples: 151
    yy:
      mean: 0.23959982423885862
      stderr: 0.18717134951386794
      samples: 151
    yz:
      mean: -0.07185448767772944
      stderr: 0.1021937119356925
      samples: 151
    zz:
      mean: 0.6290385489329867
      stderr: 0.17996119771637753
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
      mean: 1.3750000000000002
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
  stress_total:
    xx:
      mean: -946.4969188637369
      stderr: 46.20486860493257
      samples: 151
    xy:
      mean: 441.1261069860753
      stderr: 28.65981279145234
      samples: 151
    xz:
      mean: -0.971522460974661
      stderr: 9.212848850938032
      samples: 151
    yy:
      mean: -946.9623612922966
      stderr: 69.29999699398054
      samples: 151
    yz:
      mean: 5.1205188116527935
      stderr: 13.481720719190271
      samples: 151
    zz:
      mean: -788.2804645977586
      stderr: 52.962191900995485
      samples: 151
run:
  dt: 1.3336151656835997e-06
  events: 151
  final_strain: 4.000001318650922
  output: results-low-stokes/point-0014.h5
  particle_steps_per_second: 2469484.449145635
  particles: 500
  seed: 1
  status: complete
  steps: 2999367
  wall_seconds: 607.286067551

