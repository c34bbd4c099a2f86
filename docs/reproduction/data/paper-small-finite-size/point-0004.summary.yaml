coordination:
  Z:
    mean: 3.1415987434199373
    stderr: 0.016961107118651335
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.693713436178635
    stderr: 0.021458591718354052
    samples: 151
  Z_s0_s0:
    mean: 1.6565172899812717
    stderr: 0.023770213485327096
    samples: 151
  Z_s0_s1:
    mean: 1.0371961461973622
    stderr: 0.0026432376499763333
    samples: 151
  Z_s1:
    mean: 4.370596026490066
    stderr: 0.013215440913235836
    samples: 151
  Z_s1_s0:
    mean: 2.8460662251655626
    stderr: 0.007253044111535075
    samples: 151
  Z_s1_s1:
    mean: 1.5245298013245034
    stderr: 0.017285868748028968
    samples: 151
  Z_sliding:
    mean: 0.0209146997226467
    stderr: 0.0003621734708091135
    samples: 151
  Z_sticking:
    mean: 3.120684043697289
    stderr: 0.017054326109021925
    samples: 151
  Z_within_gap_min:
    mean: 3.963087960604517
    stderr: 0.004803329420895518
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 2940.53642384106
    stderr: 15.875596263057687
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.1415987434199373
    stderr: 0.016961107118651335
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.693713436178635
    stderr: 0.021458591718354052
    samples: 151
  Z_s0_s0:
    mean: 1.6565172899812717
    stderr: 0.023770213485327096
    samples: 151
  Z_s0_s1:
    mean: 1.0371961461973622
    stderr: 0.0026432376499763333
    samples: 151
  Z_s1:
    mean: 4.370596026490066
    stderr: 0.013215440913235836
    samples: 151
  Z_s1_s0:
    mean: 2.8460662251655626
    stderr: 0.007253044111535075
    samples: 151
  Z_s1_s1:
    mean: 1.5245298013245034
    stderr: 0.017285868748028968
    samples: 151
  Z_sliding:
    mean: 0.0209146997226467
    stderr: 0.0003621734708091135
    samples: 151
  Z_sticking:
    mean: 3.120684043697289
    stderr: 0.017054326109021925
    samples: 151
  Z_within_gap_min:
    mean: 3.963087960604517
    stderr: 0.004803329420895518
    samples: 151
  Z_without_rattlers:
    mean: 3.6327964730364837
    stderr: 0.009179654884311522
    samples: 151
  contacts:
    mean: 2940.53642384106
    stderr: 15.875596263057687
    samples: 151
  rattler_fraction:
    mean: 0.16541786947416082
    stderr: 0.0031017330903929476
    samples: 151
force_distribution:
  contacts:
    mean: 2938.8387096774195
    stderr: 17.403090961339924
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.006674812352799303
    stderr: 0.0003625068950161126
    samples: 31
  fraction_sticking:
    mean: 0.9933251876472008
    stderr: 0.0003625068950161235
    samples: 31
  mean_normal_force:
    mean: 4007.4898422119018
    stderr: 307.3954902724944
    samples: 31
  mean_tangential_force:
    mean: 1570.4452237695818
    stderr: 120.84916914574134
    samples: 31
  outside_fraction:
    mean: 0.001907255782834437
    stderr: 0.0002197837624814202
    samples: 31
  tangential_outside_fraction:
    mean: 0.000714721812045793
    stderr: 0.00011113269098812535
    samples: 31
  theta_second_moment:
    mean: 1.7601154638074785
    stderr: 0.006550295330344283
    samples: 31
  theta_second_moment_run: 1.9286448257652695
  underflow_fraction:
    mean: 0.0012486384756448833
    stderr: 0.00019456281155220474
    samples: 31
force_distribution_contact:
  contacts:
    mean: 2938.8387096774195
    stderr: 17.403090961339924
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.006674812352799303
    stderr: 0.0003625068950161126
    samples: 31
  fraction_sticking:
    mean: 0.9933251876472008
    stderr: 0.0003625068950161235
    samples: 31
  mean_normal_force:
    mean: 4007.5502440967393
    stderr: 307.35354548441893
    samples: 31
  mean_tangential_force:
    mean: 1570.4452237695818
    stderr: 120.84916914574134
    samples: 31
  outside_fraction:
    mean: 0.0006474707748757561
    stderr: 0.00010173400937468178
    samples: 31
  tangential_outside_fraction:
    mean: 0.000714721812045793
    stderr: 0.00011113269098812535
    samples: 31
  theta_second_moment:
    mean: 1.7602045971838964
    stderr: 0.006566503592603666
    samples: 31
  theta_second_moment_run: 1.9286333536396263
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 3709.8709677419356
    stderr: 8.501970174816888
    samples: 31
  fraction_frictionless:
    mean: 0.2078587833596205
    stderr: 0.003709977679861634
    samples: 31
  fraction_sliding:
    mean: 0.0052849691441744515
    stderr: 0.00028703328904156966
    samples: 31
  fraction_sticking:
    mean: 0.786856247496205
    stderr: 0.0037297006306201215
    samples: 31
  mean_normal_force:
    mean: 3184.9381443358434
    stderr: 253.70256263175816
    samples: 31
  mean_tangential_force:
    mean: 1248.0325127585206
    stderr: 99.77959365836904
    samples: 31
  outside_fraction:
    mean: 0.11756862803404235
    stderr: 0.0015995695426283781
    samples: 31
  tangential_outside_fraction:
    mean: 0.002773829552250712
    stderr: 0.00021212091331434366
    samples: 31
  theta_second_moment:
    mean: 2.223950961446291
    stderr: 0.012426406113524276
    samples: 31
  theta_second_moment_run: 2.4356597194211793
  underflow_fraction:
    mean: 0.11498806831988025
    stderr: 0.001542905542283074
    samples: 31
mobilization:
  contacts:
    mean: 2938.8387096774195
    stderr: 17.403090961339924
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.006674812352799303
    stderr: 0.0003625068950161126
    samples: 31
  sliding_fraction:
    mean: 0.006674812352799303
    stderr: 0.0003625068950161126
    samples: 31
  sticking_fraction:
    mean: 0.9933251876472008
    stderr: 0.0003625068950161235
    samples: 31
physics:
  box: 13.7723 x 13.7723 x 13.7723 (Lees-Edwards offset 6.82266e-06)
  contact_stiffness: 49217413.194972984
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.92174e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.35766e-05 d_s"
  contact_time: 1.14563e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 496 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.96105e-05 of a diameter
  particles: 1872 (1372 of d = 1, 500 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.14563e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.14563e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: -3.174909979000449
    stderr: 27.047712193880532
    samples: 151
  N2:
    mean: -295.98805345185735
    stderr: 38.180842539835
    samples: 151
  eta_s:
    mean: 844.2203848975323
    stderr: 72.7864997662863
    samples: 151
  eta_s_contact:
    mean: 837.4838425887283
    stderr: 72.75329408086353
    samples: 151
  eta_s_kinetic:
    mean: -0.0005099722641996612
    stderr: 2.1896551558751815e-05
    samples: 151
  eta_s_lubrication:
    mean: 4.362052281068759
    stderr: 0.08439419931176141
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.3750000000000002
    stderr: 8.973825869789965e-16
    samples: 151
  max_overlap:
    mean: 0.0005506511491120622
    stderr: 5.41887900912864e-05
    samples: 151
  mean_overlap:
    mean: 8.295958435596497e-05
    stderr: 6.624818525381243e-06
    samples: 151
  particle_pressure:
    mean: 1804.608009833841
    stderr: 153.9605604014738
    samples: 151
  shear_stress:
    mean: 844.2203848975323
    stderr: 72.7864997662863
    samples: 151
  stress_contact:
    xx:
      mean: -1904.6800149185565
      stderr: 164.70181884861793
      samples: 151
    xy:
      mean: 837.4838425887283
      stderr: 72.75329408086353
      samples: 151
    xz:
      mean: 0.2439429181594774
      stderr: 8.03889886611057
      samples: 151
    yy:
      mean: -1902.566130750983
      stderr: 167.0658310196777
      samples: 151
    yz:
      mean: 18.807471553866932
      stderr: 12.664851600692355
      samples: 151
    zz:
      mean: -1606.5104324303616
      stderr: 132.2179759930159
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0033267213293833218
      stderr: 0.0002436022651090407
      samples: 151
    xy:
      mean: -0.0005099722641996612
      stderr: 2.1896551558751815e-05
      samples: 151
    xz:
      mean: -3.790373309705458e-06
      stderr: 1.5385095671786776e-05
      samples: 151
    yy:
      mean: -0.003281742417769417
      stderr: 0.00012808254353873367
      samples: 151
    yz:
      mean: -4.292689627914605e-06
      stderr: 1.4472200185446371e-05
      samples: 151
    zz:
      mean: -0.002945514927666407
      stderr: 0.00011853827516763793
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.7039593305739182
      stderr: 0.14899039387893534
      samples: 151
    xy:
      mean: 4.362052281068759
      stderr: 0.08439419931176141
      samples: 151
    xz:
      mean: 0.012843609705032375
      stderr: 0.09045006287776643
      samples: 151
    yy:
      mean: 0.35702150194139476
      stderr: 0.14235271660047763
      samples: 151
    yz:
      mean: -0.03111172002127825
      stderr: 0.09060200391950161
      samples: 151
    zz:
      mean: 0.2890404056863278
      stderr: 0.15325354209671296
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
      stderr: 8.973825869789965e-16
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
      mean: -1905.3873009704596
      stderr: 164.86394070631988
      samples: 151
    xy:
      mean: 844.2203848975323
      stderr: 72.7864997662863
      samples: 151
    xz:
      mean: 0.2567827374911979
      stderr: 8.037512910107258
      samples: 151
    yy:
      mean: -1902.212390991459
      stderr: 167.03469085744712
      samples: 151
    yz:
      mean: 18.776355541156015
      stderr: 12.675964281428207
      samples: 151
    zz:
      mean: -1606.2243375396026
      stderr: 132.20994966272966
      samples: 151
run:
  dt: 1.1456311095179458e-06
  events: 151
  final_strain: 4.000000495340082
  output: results-finite-size/point-0004.h5
  particle_steps_per_second: 2432184.7240026733
  particles: 1872
  seed: 1
  status: complete
  steps: 3417701
  wall_seconds: 2630.53057149

