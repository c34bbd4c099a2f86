coordination:
  Z:
    mean: 5.128810631229238
    stderr: 0.022626261815316517
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.5311892961530775
    stderr: 0.02227974484784193
    samples: 301
  Z_s0_s0:
    mean: 2.8876422852785795
    stderr: 0.0199261834699123
    samples: 301
  Z_s0_s1:
    mean: 1.6435470108744978
    stderr: 0.006770979162592855
    samples: 301
  Z_s1:
    mean: 6.761119650914857
    stderr: 0.03045097001111774
    samples: 301
  Z_s1_s0:
    mean: 4.489091089403476
    stderr: 0.018493868459022275
    samples: 301
  Z_s1_s1:
    mean: 2.272028561511377
    stderr: 0.021831401830924694
    samples: 301
  Z_sliding:
    mean: 5.128744186046514
    stderr: 0.022614941272393847
    samples: 301
  Z_sticking:
    mean: 6.64451827242525e-05
    stderr: 3.500847806596536e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.93080398671096
    stderr: 0.014405018890346654
    samples: 301
  Z_without_rattlers:
    mean: 3.671712708514912
    stderr: 0.2771347029296775
    samples: 301
  contacts:
    mean: 1282.202657807309
    stderr: 5.656565453829119
    samples: 301
  rattler_fraction:
    mean: 0.45739534883720934
    stderr: 0.043146438333585904
    samples: 301
coordination_frictional:
  Z:
    mean: 5.128810631229238
    stderr: 0.022626261815316517
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.5311892961530775
    stderr: 0.02227974484784193
    samples: 301
  Z_s0_s0:
    mean: 2.8876422852785795
    stderr: 0.0199261834699123
    samples: 301
  Z_s0_s1:
    mean: 1.6435470108744978
    stderr: 0.006770979162592855
    samples: 301
  Z_s1:
    mean: 6.761119650914857
    stderr: 0.03045097001111774
    samples: 301
  Z_s1_s0:
    mean: 4.489091089403476
    stderr: 0.018493868459022275
    samples: 301
  Z_s1_s1:
    mean: 2.272028561511377
    stderr: 0.021831401830924694
    samples: 301
  Z_sliding:
    mean: 5.128744186046514
    stderr: 0.022614941272393847
    samples: 301
  Z_sticking:
    mean: 6.64451827242525e-05
    stderr: 3.500847806596536e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.93080398671096
    stderr: 0.014405018890346654
    samples: 301
  Z_without_rattlers:
    mean: 5.304674978508248
    stderr: 0.020815438172140713
    samples: 301
  contacts:
    mean: 1282.202657807309
    stderr: 5.656565453829119
    samples: 301
  rattler_fraction:
    mean: 0.0402524916943522
    stderr: 0.0009323395259083115
    samples: 301
force_distribution:
  contacts:
    mean: 1281.9016393442623
    stderr: 5.622685555087004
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
    mean: 3031.8466418853764
    stderr: 238.96806409760313
    samples: 61
  mean_tangential_force:
    mean: 0.3031698271269992
    stderr: 0.023897042391824132
    samples: 61
  outside_fraction:
    mean: 0.00026949186768440936
    stderr: 7.136030623054477e-05
    samples: 61
  tangential_outside_fraction:
    mean: 9.016840102709408e-05
    stderr: 3.753867276228394e-05
    samples: 61
  theta_second_moment:
    mean: 1.5959355676179445
    stderr: 0.00655385160882738
    samples: 61
  theta_second_moment_run: 2.0671714949635356
  underflow_fraction:
    mean: 0.0001793234666573153
    stderr: 5.552784277727116e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1281.9016393442623
    stderr: 5.622685555087004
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
    mean: 3031.6982712699896
    stderr: 238.97042391824138
    samples: 61
  mean_tangential_force:
    mean: 0.3031698271269992
    stderr: 0.023897042391824132
    samples: 61
  outside_fraction:
    mean: 9.016840102709408e-05
    stderr: 3.753867276228394e-05
    samples: 61
  tangential_outside_fraction:
    mean: 9.016840102709408e-05
    stderr: 3.753867276228394e-05
    samples: 61
  theta_second_moment:
    mean: 1.5959529653425573
    stderr: 0.006543987997989316
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1482.639344262295
    stderr: 3.4614053746483298
    samples: 61
  fraction_frictionless:
    mean: 0.1355764308786753
    stderr: 0.00243016455477911
    samples: 61
  fraction_sliding:
    mean: 0.8644235691213249
    stderr: 0.0024301645547791097
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 2644.2496686728095
    stderr: 214.54409910807837
    samples: 61
  mean_tangential_force:
    mean: 0.264396812197821
    stderr: 0.02145300585532535
    samples: 61
  outside_fraction:
    mean: 0.08257460563630178
    stderr: 0.0016965522570885697
    samples: 61
  tangential_outside_fraction:
    mean: 0.00036767097662142095
    stderr: 7.375094481219124e-05
    samples: 61
  theta_second_moment:
    mean: 1.8494258250490117
    stderr: 0.010557171666745729
    samples: 61
  theta_second_moment_run: 2.3919514479442787
  underflow_fraction:
    mean: 0.08220693465968038
    stderr: 0.0016705053078031325
    samples: 61
mobilization:
  contacts:
    mean: 1281.9016393442623
    stderr: 5.622685555087004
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
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 1.80947e-05)
  contact_stiffness: 33494676.344432805
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.34947e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 100000 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 5.27868e-05 d_s (0.527868 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.00101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 899 times so far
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
    mean: 20.74530865222893
    stderr: 21.364253239089816
    samples: 301
  N2:
    mean: -72.5862222167861
    stderr: 26.896437905239726
    samples: 301
  eta_s:
    mean: 540.0069156185143
    stderr: 33.56314254961822
    samples: 301
  eta_s_contact:
    mean: 528.3845032986288
    stderr: 33.50199445209657
    samples: 301
  eta_s_kinetic:
    mean: -0.00582587328461086
    stderr: 0.0004972067235025626
    samples: 301
  eta_s_lubrication:
    mean: 9.053238193170445
    stderr: 0.15917936261304716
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
    mean: 0.00042492253767958575
    stderr: 2.8341721528807454e-05
    samples: 301
  mean_overlap:
    mean: 8.604406331118182e-05
    stderr: 6.098177676951354e-06
    samples: 301
  particle_pressure:
    mean: 2378.3377700432625
    stderr: 179.65003823839194
    samples: 301
  shear_stress:
    mean: 540.0069156185143
    stderr: 33.56314254961822
    samples: 301
  stress_contact:
    xx:
      mean: -2388.1508479324157
      stderr: 178.8691950772059
      samples: 301
    xy:
      mean: 528.3845032986288
      stderr: 33.50199445209657
      samples: 301
    xz:
      mean: -17.787421478086788
      stderr: 7.9014618721311045
      samples: 301
    yy:
      mean: -2409.74546523607
      stderr: 182.28561979630086
      samples: 301
    yz:
      mean: 13.805650060858778
      stderr: 6.129633949210703
      samples: 301
    zz:
      mean: -2337.3090863730104
      stderr: 179.05416214859358
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.06206030691514271
      stderr: 0.0035999708459060423
      samples: 301
    xy:
      mean: -0.00582587328461086
      stderr: 0.0004972067235025626
      samples: 301
    xz:
      mean: 0.00030155207059322616
      stderr: 0.0003596586472021475
      samples: 301
    yy:
      mean: -0.06166101143078724
      stderr: 0.0025144333937801265
      samples: 301
    yz:
      mean: 0.000358474289279878
      stderr: 0.0002772952291056076
      samples: 301
    zz:
      mean: -0.05571871559924443
      stderr: 0.0030394373252619787
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.4900634413745737
      stderr: 0.23616803006873305
      samples: 301
    xy:
      mean: 9.053238193170445
      stderr: 0.15917936261304716
      samples: 301
    xz:
      mean: 0.06147598358729992
      stderr: 0.15169239647510055
      samples: 301
    yy:
      mean: 0.35884591456927134
      stderr: 0.23068938969076164
      samples: 301
    yz:
      mean: -0.1335095979444299
      stderr: 0.14419999959783053
      samples: 301
    zz:
      mean: 0.5027469724644446
      stderr: 0.2446721117514632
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
      mean: -2388.7029716807006
      stderr: 178.8689547324331
      samples: 301
    xy:
      mean: 540.0069156185143
      stderr: 33.56314254961822
      samples: 301
    xz:
      mean: -17.725643942428874
      stderr: 7.896838067936654
      samples: 301
    yy:
      mean: -2409.4482803329306
      stderr: 182.23677101567748
      samples: 301
    yz:
      mean: 13.67249893720363
      stderr: 6.152264670374901
      samples: 301
    zz:
      mean: -2336.862058116146
      stderr: 179.0454635392747
      samples: 301
run:
  dt: 5.554900559651489e-06
  events: 301
  final_strain: 7.000002133850418
  output: /work/runs/hs-work/presets/point-0001.h5
  particle_steps_per_second: 1544693.6109448
  particles: 500
  seed: 1
  status: complete
  steps: 1230640
  wall_seconds: 398.344367867

