coordination:
  Z:
    mean: 4.1913222591362125
    stderr: 0.01065262260960238
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.372791968483924
    stderr: 0.013352799759475965
    samples: 301
  Z_s0_s0:
    mean: 1.8643864713250897
    stderr: 0.007960648764610676
    samples: 301
  Z_s0_s1:
    mean: 1.5084054971588337
    stderr: 0.007035579038721175
    samples: 301
  Z_s1:
    mean: 6.427009470917833
    stderr: 0.019194237296562007
    samples: 301
  Z_s1_s0:
    mean: 4.11997322358308
    stderr: 0.019216581553521926
    samples: 301
  Z_s1_s1:
    mean: 2.307036247334753
    stderr: 0.019744079152093353
    samples: 301
  Z_sliding:
    mean: 4.191255813953489
    stderr: 0.010658064317445782
    samples: 301
  Z_sticking:
    mean: 6.64451827242525e-05
    stderr: 2.9516423032483094e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.911720930232563
    stderr: 0.010167676364645082
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 1047.8305647840532
    stderr: 2.6631556524005937
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 4.1913222591362125
    stderr: 0.01065262260960238
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.372791968483924
    stderr: 0.013352799759475965
    samples: 301
  Z_s0_s0:
    mean: 1.8643864713250897
    stderr: 0.007960648764610676
    samples: 301
  Z_s0_s1:
    mean: 1.5084054971588337
    stderr: 0.007035579038721175
    samples: 301
  Z_s1:
    mean: 6.427009470917833
    stderr: 0.019194237296562007
    samples: 301
  Z_s1_s0:
    mean: 4.11997322358308
    stderr: 0.019216581553521926
    samples: 301
  Z_s1_s1:
    mean: 2.307036247334753
    stderr: 0.019744079152093353
    samples: 301
  Z_sliding:
    mean: 4.191255813953489
    stderr: 0.010658064317445782
    samples: 301
  Z_sticking:
    mean: 6.64451827242525e-05
    stderr: 2.9516423032483094e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.911720930232563
    stderr: 0.010167676364645082
    samples: 301
  Z_without_rattlers:
    mean: 4.466603446965676
    stderr: 0.00858770554646601
    samples: 301
  contacts:
    mean: 1047.8305647840532
    stderr: 2.6631556524005937
    samples: 301
  rattler_fraction:
    mean: 0.08285049833887041
    stderr: 0.0011946642465819359
    samples: 301
force_distribution:
  contacts:
    mean: 1049.7540983606557
    stderr: 3.514812973571
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999527228380698
    stderr: 3.5246909442999764e-05
    samples: 61
  fraction_sticking:
    mean: 4.727716193006399e-05
    stderr: 3.524690944299887e-05
    samples: 61
  mean_normal_force:
    mean: 1981.7728633170832
    stderr: 58.588712534854615
    samples: 61
  mean_tangential_force:
    mean: 0.4849325022183811
    stderr: 0.015920219923180018
    samples: 61
  outside_fraction:
    mean: 0.5767212051687117
    stderr: 0.0044055905250013384
    samples: 61
  tangential_outside_fraction:
    mean: 0.0056959265167608065
    stderr: 0.0003742421932297242
    samples: 61
  theta_second_moment:
    mean: 56.599464861418205
    stderr: 1.936076824396825
    samples: 61
  theta_second_moment_run: 58.957599305506754
  underflow_fraction:
    mean: 0.4099537340654019
    stderr: 0.0017515644099271154
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1049.7540983606557
    stderr: 3.514812973571
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999527228380698
    stderr: 3.5246909442999764e-05
    samples: 61
  fraction_sticking:
    mean: 4.727716193006399e-05
    stderr: 3.524690944299887e-05
    samples: 61
  mean_normal_force:
    mean: 1725.6636808009177
    stderr: 48.01194413814656
    samples: 61
  mean_tangential_force:
    mean: 0.4849325022183811
    stderr: 0.015920219923180018
    samples: 61
  outside_fraction:
    mean: 0.43249039263394856
    stderr: 0.003860173506927218
    samples: 61
  tangential_outside_fraction:
    mean: 0.0056959265167608065
    stderr: 0.0003742421932297242
    samples: 61
  theta_second_moment:
    mean: 17.359070762007224
    stderr: 0.4656284254464204
    samples: 61
  underflow_fraction:
    mean: 0.3520825751886082
    stderr: 0.0021597912434817225
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1479.639344262295
    stderr: 2.813611799618719
    samples: 61
  fraction_frictionless:
    mean: 0.2905475099175102
    stderr: 0.002467425536319926
    samples: 61
  fraction_sliding:
    mean: 0.7094192721209174
    stderr: 0.0024672391113099473
    samples: 61
  fraction_sticking:
    mean: 3.321796157228787e-05
    stderr: 2.4863311069966236e-05
    samples: 61
  mean_normal_force:
    mean: 1220.072740579309
    stderr: 32.31780358216501
    samples: 61
  mean_tangential_force:
    mean: 0.344046609402565
    stderr: 0.011302628502401248
    samples: 61
  outside_fraction:
    mean: 0.6628327281111902
    stderr: 0.0035649746650540408
    samples: 61
  tangential_outside_fraction:
    mean: 0.014912970260245757
    stderr: 0.00044792811027157773
    samples: 61
  theta_second_moment:
    mean: 112.72725679189634
    stderr: 3.4457624147567705
    samples: 61
  theta_second_moment_run: 119.38008182802041
  underflow_fraction:
    mean: 0.4518187379419508
    stderr: 0.0012920101821156495
    samples: 61
mobilization:
  contacts:
    mean: 1049.7540983606557
    stderr: 3.514812973571
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999527228380698
    stderr: 3.5246909442999764e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999527228380698
    stderr: 3.5246909442999764e-05
    samples: 61
  sticking_fraction:
    mean: 4.727716193006399e-05
    stderr: 3.524690944299887e-05
    samples: 61
physics:
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 6.19771e-05)
  contact_stiffness: 1.0e+06
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  dashpot_time: 5.11663e-05 (dashpot time m_eff/gamma_n = sqrt(m_eff/k_n)/(2 zeta))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 747 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00997097 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.63"
rheology:
  N1:
    mean: 18.249454940708098
    stderr: 11.403615929484769
    samples: 301
  N2:
    mean: -69.21237837180131
    stderr: 11.97583075203143
    samples: 301
  eta_s:
    mean: 298.1463010087902
    stderr: 7.748141102078413
    samples: 301
  eta_s_contact:
    mean: 286.0357362700575
    stderr: 7.180671145593116
    samples: 301
  eta_s_kinetic:
    mean: -0.0012240860956924207
    stderr: 0.0003042578644174261
    samples: 301
  eta_s_lubrication:
    mean: 9.536788824828065
    stderr: 2.944850996012363
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5749999999999922
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.00748916195882547
    stderr: 0.00019216606793011232
    samples: 301
  mean_overlap:
    mean: 0.0015271330270450597
    stderr: 3.669892213416109e-05
    samples: 301
  particle_pressure:
    mean: 1172.1157092084713
    stderr: 34.73543972152428
    samples: 301
  shear_stress:
    mean: 298.1463010087902
    stderr: 7.748141102078413
    samples: 301
  stress_contact:
    xx:
      mean: -1183.3142531088572
      stderr: 32.790826649822485
      samples: 301
    xy:
      mean: 286.0357362700575
      stderr: 7.180671145593116
      samples: 301
    xz:
      mean: -9.881655177183411
      stderr: 3.755964306077
      samples: 301
    yy:
      mean: -1200.0429492644346
      stderr: 36.66060164293717
      samples: 301
    yz:
      mean: 1.5218249495583294
      stderr: 5.082528001219278
      samples: 301
    zz:
      mean: -1138.2596947420272
      stderr: 27.032660022626164
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.05854283845333401
      stderr: 0.001954256256447696
      samples: 301
    xy:
      mean: -0.0012240860956924207
      stderr: 0.0003042578644174261
      samples: 301
    xz:
      mean: 0.0004768449058808536
      stderr: 0.00035585309099828985
      samples: 301
    yy:
      mean: -0.05789329574554755
      stderr: 0.0018223925540832074
      samples: 301
    yz:
      mean: -0.00021090238282777846
      stderr: 0.0004041435930873821
      samples: 301
    zz:
      mean: -0.05435397945891002
      stderr: 0.0017393329940244158
      samples: 301
  stress_lubrication:
    xx:
      mean: 0.3525972420441298
      stderr: 4.30776537493364
      samples: 301
    xy:
      mean: 9.536788824828065
      stderr: 2.944850996012363
      samples: 301
    xz:
      mean: -0.6033221268750772
      stderr: 2.8510782962236343
      samples: 301
    yy:
      mean: -1.1688110857947565
      stderr: 4.423618583115005
      samples: 301
    yz:
      mean: -4.320669834870667
      stderr: 2.5966945711297607
      samples: 301
    zz:
      mean: 6.256773447314165
      stderr: 4.359904721643173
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
      mean: 1.5749999999999922
      stderr: 4.3587154224694115e-15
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
      mean: -1183.0201987052662
      stderr: 33.709915498828714
      samples: 301
    xy:
      mean: 298.1463010087902
      stderr: 7.748141102078413
      samples: 301
    xz:
      mean: -10.484500459152597
      stderr: 5.760265032512077
      samples: 301
    yy:
      mean: -1201.2696536459728
      stderr: 37.70123105120737
      samples: 301
    yz:
      mean: -2.799055787695165
      stderr: 6.732429682703266
      samples: 301
    zz:
      mean: -1132.0572752741728
      stderr: 27.659579226134966
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: /work/runs/hs-work/damped/point-0000.h5
  particle_steps_per_second: 770886.2361399283
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 212.778477952

