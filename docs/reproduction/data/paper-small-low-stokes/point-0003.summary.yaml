coordination:
  Z:
    mean: 3.1028609271523195
    stderr: 0.022713552972162366
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.657239532443093
    stderr: 0.034474603629922634
    samples: 151
  Z_s0_s0:
    mean: 1.6281257916259544
    stderr: 0.020609978543644835
    samples: 151
  Z_s0_s1:
    mean: 1.0291137408171394
    stderr: 0.006707412284597537
    samples: 151
  Z_s1:
    mean: 4.32000593061184
    stderr: 0.026070304204108437
    samples: 151
  Z_s1_s0:
    mean: 2.8108629040229314
    stderr: 0.01832024549375146
    samples: 151
  Z_s1_s1:
    mean: 1.5091430265889096
    stderr: 0.02511281854168518
    samples: 151
  Z_sliding:
    mean: 0.018437086092715244
    stderr: 0.0007699845077837914
    samples: 151
  Z_sticking:
    mean: 3.0844238410596043
    stderr: 0.023172181562938626
    samples: 151
  Z_within_gap_min:
    mean: 3.9380397350993377
    stderr: 0.02353467145500972
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 775.7152317880794
    stderr: 5.678388243040586
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.1028609271523195
    stderr: 0.022713552972162366
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 2.657239532443093
    stderr: 0.034474603629922634
    samples: 151
  Z_s0_s0:
    mean: 1.6281257916259544
    stderr: 0.020609978543644835
    samples: 151
  Z_s0_s1:
    mean: 1.0291137408171394
    stderr: 0.006707412284597537
    samples: 151
  Z_s1:
    mean: 4.32000593061184
    stderr: 0.026070304204108437
    samples: 151
  Z_s1_s0:
    mean: 2.8108629040229314
    stderr: 0.01832024549375146
    samples: 151
  Z_s1_s1:
    mean: 1.5091430265889096
    stderr: 0.02511281854168518
    samples: 151
  Z_sliding:
    mean: 0.018437086092715244
    stderr: 0.0007699845077837914
    samples: 151
  Z_sticking:
    mean: 3.0844238410596043
    stderr: 0.023172181562938626
    samples: 151
  Z_within_gap_min:
    mean: 3.9380397350993377
    stderr: 0.02353467145500972
    samples: 151
  Z_without_rattlers:
    mean: 3.611141010146484
    stderr: 0.016536676205674398
    samples: 151
  contacts:
    mean: 775.7152317880794
    stderr: 5.678388243040586
    samples: 151
  rattler_fraction:
    mean: 0.1729139072847682
    stderr: 0.003922822318889513
    samples: 151
force_distribution:
  contacts:
    mean: 776.9677419354839
    stderr: 5.279845076844482
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.0063705198007636766
    stderr: 0.0004389847882237859
    samples: 31
  fraction_sticking:
    mean: 0.9936294801992362
    stderr: 0.0004389847882237878
    samples: 31
  mean_normal_force:
    mean: 4178.256832878364
    stderr: 417.2231371688604
    samples: 31
  mean_tangential_force:
    mean: 1587.9995568844583
    stderr: 146.92628755735154
    samples: 31
  outside_fraction:
    mean: 0.0021270380056120594
    stderr: 0.0003442201913300731
    samples: 31
  tangential_outside_fraction:
    mean: 0.0008406690375057106
    stderr: 0.00041643799496530066
    samples: 31
  theta_second_moment:
    mean: 1.7957947632144584
    stderr: 0.026010678559376266
    samples: 31
  theta_second_moment_run: 2.2858098664689956
  underflow_fraction:
    mean: 0.0014614006968037734
    stderr: 0.00025467755541494285
    samples: 31
force_distribution_contact:
  contacts:
    mean: 776.9677419354839
    stderr: 5.279845076844482
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.0063705198007636766
    stderr: 0.0004389847882237859
    samples: 31
  fraction_sticking:
    mean: 0.9936294801992362
    stderr: 0.0004389847882237878
    samples: 31
  mean_normal_force:
    mean: 4178.930560033214
    stderr: 417.39895202651275
    samples: 31
  mean_tangential_force:
    mean: 1587.9995568844583
    stderr: 146.92628755735154
    samples: 31
  outside_fraction:
    mean: 0.0006656373088082863
    stderr: 0.00022266913049462885
    samples: 31
  tangential_outside_fraction:
    mean: 0.0008406690375057106
    stderr: 0.00041643799496530066
    samples: 31
  theta_second_moment:
    mean: 1.795622894379872
    stderr: 0.025974118433319964
    samples: 31
  theta_second_moment_run: 2.285723111614329
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 984.1935483870968
    stderr: 3.887880838248212
    samples: 31
  fraction_frictionless:
    mean: 0.2105881580387886
    stderr: 0.0035420338997387826
    samples: 31
  fraction_sliding:
    mean: 0.005018951001182807
    stderr: 0.0003396431590750053
    samples: 31
  fraction_sticking:
    mean: 0.7843928909600285
    stderr: 0.0036093913041469975
    samples: 31
  mean_normal_force:
    mean: 3324.941137063943
    stderr: 345.5911799723333
    samples: 31
  mean_tangential_force:
    mean: 1262.539817789949
    stderr: 121.77489567319532
    samples: 31
  outside_fraction:
    mean: 0.12111696426097568
    stderr: 0.003105956625527363
    samples: 31
  tangential_outside_fraction:
    mean: 0.003028027249443404
    stderr: 0.0008640857552389123
    samples: 31
  theta_second_moment:
    mean: 2.27788294859418
    stderr: 0.034314368449360616
    samples: 31
  theta_second_moment_run: 2.895231990850326
  underflow_fraction:
    mean: 0.11712025847141701
    stderr: 0.002825220107443805
    samples: 31
mobilization:
  contacts:
    mean: 776.9677419354839
    stderr: 5.279845076844482
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.0063705198007636766
    stderr: 0.0004389847882237859
    samples: 31
  sliding_fraction:
    mean: 0.0063705198007636766
    stderr: 0.0004389847882237859
    samples: 31
  sticking_fraction:
    mean: 0.9936294801992362
    stderr: 0.0004389847882237878
    samples: 31
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 4.49433e-07)
  contact_stiffness: 65196925.89997899
  contact_stiffness_jammed: 0
  contact_stiffness_response: 0.7141247219473472
  contact_stiffness_rule: "auto: k_n 6.51969e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000140524 d_s (1.40524 x the target; k_n was rescaled from it for the rest of the run); overlap ~ k_n^-0.714125 since the first window (hard spheres: k_n^-1)"
  contact_time: 9.95384e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 422 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.84329e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "9.95384e-07"
  timestep_changes: 0 changes
  timestep_limit: 9.95384e-07 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: -2.1111977908924655
    stderr: 24.372453537442752
    samples: 151
  N2:
    mean: -365.9947778775502
    stderr: 63.88699327742076
    samples: 151
  eta_s:
    mean: 850.1385847126014
    stderr: 92.51073682440122
    samples: 151
  eta_s_contact:
    mean: 843.3861645689581
    stderr: 92.52015660074899
    samples: 151
  eta_s_kinetic:
    mean: -0.0005395051719643072
    stderr: 4.4195514657543605e-05
    samples: 151
  eta_s_lubrication:
    mean: 4.377959648815347
    stderr: 0.1669509713809581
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
    mean: 0.0003631548250185276
    stderr: 4.120281559528492e-05
    samples: 151
  mean_overlap:
    mean: 6.318030182773365e-05
    stderr: 6.9006242817770705e-06
    samples: 151
  particle_pressure:
    mean: 1813.0292753786757
    stderr: 210.96767272992417
    samples: 151
  shear_stress:
    mean: 850.1385847126014
    stderr: 92.51073682440122
    samples: 151
  stress_contact:
    xx:
      mean: -1935.7892363640947
      stderr: 241.44249533852295
      samples: 151
    xy:
      mean: 843.3861645689581
      stderr: 92.52015660074899
      samples: 151
    xz:
      mean: -2.0359660622948925
      stderr: 18.14775967126071
      samples: 151
    yy:
      mean: -1934.8874842753694
      stderr: 223.46291789993668
      samples: 151
    yz:
      mean: -21.348145925682076
      stderr: 8.26921336863328
      samples: 151
    zz:
      mean: -1568.9199685423296
      stderr: 170.24617798466554
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.0032377411517765247
      stderr: 0.0002634567484104306
      samples: 151
    xy:
      mean: -0.0005395051719643072
      stderr: 4.4195514657543605e-05
      samples: 151
    xz:
      mean: -2.2694517172713536e-05
      stderr: 2.7398381167549683e-05
      samples: 151
    yy:
      mean: -0.003083989091487872
      stderr: 0.00024062620148078748
      samples: 151
    yz:
      mean: 5.4471659539337e-05
      stderr: 2.462924080482275e-05
      samples: 151
    zz:
      mean: -0.0029073190747877747
      stderr: 0.00028313712795622513
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.6425257598743316
      stderr: 0.303564725374429
      samples: 151
    xy:
      mean: 4.377959648815347
      stderr: 0.1669509713809581
      samples: 151
    xz:
      mean: -0.09995490887060386
      stderr: 0.1592679198239029
      samples: 151
    yy:
      mean: 0.5667661902315945
      stderr: 0.2823681633367819
      samples: 151
    yz:
      mean: -0.036971708992363864
      stderr: 0.12971681211500619
      samples: 151
    zz:
      mean: 0.5938516647262124
      stderr: 0.30316735673047435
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
      mean: -1936.4349998651232
      stderr: 241.59540162320488
      samples: 151
    xy:
      mean: 850.1385847126014
      stderr: 92.51073682440122
      samples: 151
    xz:
      mean: -2.1359436656826554
      stderr: 18.2098302203869
      samples: 151
    yy:
      mean: -1934.323802074227
      stderr: 223.49698970616944
      samples: 151
    yz:
      mean: -21.385063163014916
      stderr: 9.232640108159238
      samples: 151
    zz:
      mean: -1568.329024196679
      stderr: 170.18604571000444
      samples: 151
run:
  dt: 9.953839436785125e-07
  events: 151
  final_strain: 4.000000050627171
  output: results-low-stokes/point-0003.h5
  particle_steps_per_second: 1663613.4962928933
  particles: 500
  seed: 1
  status: complete
  steps: 3926279
  wall_seconds: 1180.045427844

