coordination:
  Z:
    mean: 3.1607152317880813
    stderr: 0.024176377416995555
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.7278616147360037
    stderr: 0.02718846774828011
    samples: 151
  Z_s0_s0:
    mean: 1.6699598306372818
    stderr: 0.027744035509505556
    samples: 151
  Z_s0_s1:
    mean: 1.0579017840987226
    stderr: 0.005539587576553509
    samples: 151
  Z_s1:
    mean: 4.34298705149748
    stderr: 0.022585026852556072
    samples: 151
  Z_s1_s0:
    mean: 2.889492932687555
    stderr: 0.015130515321034188
    samples: 151
  Z_s1_s1:
    mean: 1.4534941188099244
    stderr: 0.031934585294452734
    samples: 151
  Z_sliding:
    mean: 0.01721854304635763
    stderr: 0.0006649798111251064
    samples: 151
  Z_sticking:
    mean: 3.1434966887417217
    stderr: 0.02390000593132468
    samples: 151
  Z_within_gap_min:
    mean: 4.011231788079469
    stderr: 0.01601094471728567
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 790.1788079470199
    stderr: 6.044094354248902
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.1607152317880813
    stderr: 0.024176377416995555
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.7278616147360037
    stderr: 0.02718846774828011
    samples: 151
  Z_s0_s0:
    mean: 1.6699598306372818
    stderr: 0.027744035509505556
    samples: 151
  Z_s0_s1:
    mean: 1.0579017840987226
    stderr: 0.005539587576553509
    samples: 151
  Z_s1:
    mean: 4.34298705149748
    stderr: 0.022585026852556072
    samples: 151
  Z_s1_s0:
    mean: 2.889492932687555
    stderr: 0.015130515321034188
    samples: 151
  Z_s1_s1:
    mean: 1.4534941188099244
    stderr: 0.031934585294452734
    samples: 151
  Z_sliding:
    mean: 0.01721854304635763
    stderr: 0.0006649798111251064
    samples: 151
  Z_sticking:
    mean: 3.1434966887417217
    stderr: 0.02390000593132468
    samples: 151
  Z_within_gap_min:
    mean: 4.011231788079469
    stderr: 0.01601094471728567
    samples: 151
  Z_without_rattlers:
    mean: 3.648298930756964
    stderr: 0.0187450795065587
    samples: 151
  contacts:
    mean: 790.1788079470199
    stderr: 6.044094354248902
    samples: 151
  rattler_fraction:
    mean: 0.1622913907284769
    stderr: 0.004192660366367345
    samples: 151
force_distribution:
  contacts:
    mean: 790.9354838709677
    stderr: 4.974544985702338
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.005677500057407294
    stderr: 0.00048190043177071223
    samples: 31
  fraction_sticking:
    mean: 0.9943224999425925
    stderr: 0.00048190043177071153
    samples: 31
  mean_normal_force:
    mean: 5991.933354428134
    stderr: 657.744577611345
    samples: 31
  mean_tangential_force:
    mean: 2276.813048925097
    stderr: 242.4794649900621
    samples: 31
  outside_fraction:
    mean: 0.0018172873143521414
    stderr: 0.00031675578151857647
    samples: 31
  tangential_outside_fraction:
    mean: 0.0004253596576906157
    stderr: 0.0002197120694934532
    samples: 31
  theta_second_moment:
    mean: 1.7623499116753079
    stderr: 0.03630543071054289
    samples: 31
  theta_second_moment_run: 2.3730596875991172
  underflow_fraction:
    mean: 0.0011485617730745837
    stderr: 0.00019852886993083853
    samples: 31
force_distribution_contact:
  contacts:
    mean: 790.9354838709677
    stderr: 4.974544985702338
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.005677500057407294
    stderr: 0.00048190043177071223
    samples: 31
  fraction_sticking:
    mean: 0.9943224999425925
    stderr: 0.00048190043177071153
    samples: 31
  mean_normal_force:
    mean: 5992.182121257023
    stderr: 657.8999273813473
    samples: 31
  mean_tangential_force:
    mean: 2276.813048925097
    stderr: 242.4794649900621
    samples: 31
  outside_fraction:
    mean: 0.0006687255412775576
    stderr: 0.00029833299546649244
    samples: 31
  tangential_outside_fraction:
    mean: 0.0004253596576906157
    stderr: 0.0002197120694934532
    samples: 31
  theta_second_moment:
    mean: 1.7621800983188702
    stderr: 0.03625152361304264
    samples: 31
  theta_second_moment_run: 2.3731943028549614
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1004.516129032258
    stderr: 4.8077773135921476
    samples: 31
  fraction_frictionless:
    mean: 0.21269532291194737
    stderr: 0.003950612230662562
    samples: 31
  fraction_sliding:
    mean: 0.004468451917635143
    stderr: 0.00038008164930901714
    samples: 31
  fraction_sticking:
    mean: 0.7828362251704176
    stderr: 0.003957451378264163
    samples: 31
  mean_normal_force:
    mean: 4769.7494202892985
    stderr: 544.0966275073489
    samples: 31
  mean_tangential_force:
    mean: 1811.9442781930172
    stderr: 200.88981266203427
    samples: 31
  outside_fraction:
    mean: 0.11940600924967013
    stderr: 0.0031505777561906955
    samples: 31
  tangential_outside_fraction:
    mean: 0.0019036110199802266
    stderr: 0.0005624231456720102
    samples: 31
  theta_second_moment:
    mean: 2.2423566673997084
    stderr: 0.05435575983881649
    samples: 31
  theta_second_moment_run: 3.014157549562422
  underflow_fraction:
    mean: 0.1162476462368493
    stderr: 0.002981687652963818
    samples: 31
mobilization:
  contacts:
    mean: 790.9354838709677
    stderr: 4.974544985702338
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.005677500057407294
    stderr: 0.00048190043177071223
    samples: 31
  sliding_fraction:
    mean: 0.005677500057407294
    stderr: 0.00048190043177071223
    samples: 31
  sticking_fraction:
    mean: 0.9943224999425925
    stderr: 0.00048190043177071153
    samples: 31
physics:
  box: 8.84587 x 8.84587 x 8.84587 (Lees-Edwards offset 1.61135e-06)
  contact_stiffness: 84236204.51676556
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 8.42362e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 5.84773e-05 d_s (0.584773 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 8.75699e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 448 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.74127e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "8.75699e-07"
  timestep_changes: 0 changes
  timestep_limit: 8.75699e-07 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.555"
rheology:
  N1:
    mean: -77.64801882122393
    stderr: 37.40821110693368
    samples: 151
  N2:
    mean: -406.13074264758916
    stderr: 50.74457410645451
    samples: 151
  eta_s:
    mean: 1249.1033713530553
    stderr: 153.34855754294253
    samples: 151
  eta_s_contact:
    mean: 1242.0415519214455
    stderr: 153.29977917196211
    samples: 151
  eta_s_kinetic:
    mean: -0.000695275249810736
    stderr: 4.522196264304834e-05
    samples: 151
  eta_s_lubrication:
    mean: 4.6750147068593995
    stderr: 0.17693934069071085
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.3874999999999955
    stderr: 2.0511601988091347e-15
    samples: 151
  max_overlap:
    mean: 0.00040473124848031794
    stderr: 7.266891882926689e-05
    samples: 151
  mean_overlap:
    mean: 7.162765068181581e-05
    stderr: 9.412249372741817e-06
    samples: 151
  particle_pressure:
    mean: 2734.0895336863723
    stderr: 378.3680829218536
    samples: 151
  shear_stress:
    mean: 1249.1033713530553
    stderr: 153.34855754294253
    samples: 151
  stress_contact:
    xx:
      mean: -2920.379287059745
      stderr: 386.67980941990356
      samples: 151
    xy:
      mean: 1242.0415519214455
      stderr: 153.29977917196211
      samples: 151
    xz:
      mean: 12.407372158924902
      stderr: 26.538657170124363
      samples: 151
    yy:
      mean: -2843.417726576456
      stderr: 392.79952061916197
      samples: 151
    yz:
      mean: -11.162789126011788
      stderr: 28.902310892885296
      samples: 151
    zz:
      mean: -2437.4004883776256
      stderr: 450.7509735080941
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.004088844937466713
      stderr: 0.0004324859305075857
      samples: 151
    xy:
      mean: -0.000695275249810736
      stderr: 4.522196264304834e-05
      samples: 151
    xz:
      mean: -1.2012042812624792e-06
      stderr: 2.6335714453640995e-05
      samples: 151
    yy:
      mean: -0.004032553144118515
      stderr: 0.0004910727567456344
      samples: 151
    yz:
      mean: -1.1714921997590629e-05
      stderr: 3.31186274756703e-05
      samples: 151
    zz:
      mean: -0.003736541346857456
      stderr: 0.00032769290410775836
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.8484178783692593
      stderr: 0.3518323892371307
      samples: 151
    xy:
      mean: 4.6750147068593995
      stderr: 0.17693934069071085
      samples: 151
    xz:
      mean: 0.2705396419384745
      stderr: 0.22049115542818878
      samples: 151
    yy:
      mean: -0.16201583222890822
      stderr: 0.35093751596053024
      samples: 151
    yz:
      mean: -0.1794121736949476
      stderr: 0.19845154263081413
      samples: 151
    zz:
      mean: -0.048807395267644216
      stderr: 0.3451280287055177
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
      mean: 1.3874999999999955
      stderr: 2.0511601988091347e-15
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
      mean: -2921.231793783055
      stderr: 386.64346490943376
      samples: 151
    xy:
      mean: 1249.1033713530553
      stderr: 153.34855754294253
      samples: 151
    xz:
      mean: 12.677910599659095
      stderr: 26.634180793580775
      samples: 151
    yy:
      mean: -2843.5837749618286
      stderr: 392.80624474764244
      samples: 151
    yz:
      mean: -11.342213014628724
      stderr: 28.844613126764802
      samples: 151
    zz:
      mean: -2437.453032314239
      stderr: 450.5790802071781
      samples: 151
run:
  dt: 8.756988818717428e-07
  events: 151
  final_strain: 4.000000182123241
  output: results-low-stokes/point-0004.h5
  particle_steps_per_second: 1179140.7645001083
  particles: 500
  seed: 1
  status: complete
  steps: 4555771
  wall_seconds: 1931.818124332

