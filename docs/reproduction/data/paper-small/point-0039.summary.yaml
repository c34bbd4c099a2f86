coordination:
  Z:
    mean: 3.235588039867111
    stderr: 0.01943015706643766
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.766688451972478
    stderr: 0.022622094407418712
    samples: 301
  Z_s0_s0:
    mean: 1.709674491222337
    stderr: 0.022725306132180514
    samples: 301
  Z_s0_s1:
    mean: 1.0570139607501408
    stderr: 0.006268104608715658
    samples: 301
  Z_s1:
    mean: 4.516313779937522
    stderr: 0.024791722585212263
    samples: 301
  Z_s1_s0:
    mean: 2.8870679823473977
    stderr: 0.017120345423805444
    samples: 301
  Z_s1_s1:
    mean: 1.6292457975901227
    stderr: 0.03512805328276466
    samples: 301
  Z_sliding:
    mean: 0.2898870431893687
    stderr: 0.005107968455642276
    samples: 301
  Z_sticking:
    mean: 2.945700996677743
    stderr: 0.017584647178872634
    samples: 301
  Z_within_gap_min:
    mean: 4.229421926910297
    stderr: 0.00998191351275056
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 808.8970099667774
    stderr: 4.857539266609413
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.235588039867111
    stderr: 0.01943015706643766
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.766688451972478
    stderr: 0.022622094407418712
    samples: 301
  Z_s0_s0:
    mean: 1.709674491222337
    stderr: 0.022725306132180514
    samples: 301
  Z_s0_s1:
    mean: 1.0570139607501408
    stderr: 0.006268104608715658
    samples: 301
  Z_s1:
    mean: 4.516313779937522
    stderr: 0.024791722585212263
    samples: 301
  Z_s1_s0:
    mean: 2.8870679823473977
    stderr: 0.017120345423805444
    samples: 301
  Z_s1_s1:
    mean: 1.6292457975901227
    stderr: 0.03512805328276466
    samples: 301
  Z_sliding:
    mean: 0.2898870431893687
    stderr: 0.005107968455642276
    samples: 301
  Z_sticking:
    mean: 2.945700996677743
    stderr: 0.017584647178872634
    samples: 301
  Z_within_gap_min:
    mean: 4.229421926910297
    stderr: 0.00998191351275056
    samples: 301
  Z_without_rattlers:
    mean: 3.755868852935354
    stderr: 0.015076032740996698
    samples: 301
  contacts:
    mean: 808.8970099667774
    stderr: 4.857539266609413
    samples: 301
  rattler_fraction:
    mean: 0.1652491694352159
    stderr: 0.003316193046614901
    samples: 301
force_distribution:
  contacts:
    mean: 806.5737704918033
    stderr: 5.2165196841170225
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.09484738356856505
    stderr: 0.007802606736282327
    samples: 61
  fraction_sticking:
    mean: 0.905152616431435
    stderr: 0.007802606736282327
    samples: 61
  mean_normal_force:
    mean: 6156.564678311579
    stderr: 640.9342128455949
    samples: 61
  mean_tangential_force:
    mean: 1992.4450802692631
    stderr: 204.08095631661564
    samples: 61
  outside_fraction:
    mean: 0.001499463748300888
    stderr: 0.0002309126000299355
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005320706392366872
    stderr: 0.00013573196301911627
    samples: 61
  theta_second_moment:
    mean: 1.7037910296316843
    stderr: 0.009718161361534654
    samples: 61
  theta_second_moment_run: 2.3510863325662426
  underflow_fraction:
    mean: 0.0010883407272491835
    stderr: 0.00019490263532831578
    samples: 61
force_distribution_contact:
  contacts:
    mean: 806.5737704918033
    stderr: 5.2165196841170225
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.09484738356856505
    stderr: 0.007802606736282327
    samples: 61
  fraction_sticking:
    mean: 0.905152616431435
    stderr: 0.007802606736282327
    samples: 61
  mean_normal_force:
    mean: 6156.18061055299
    stderr: 640.8746704154404
    samples: 61
  mean_tangential_force:
    mean: 1992.4450802692631
    stderr: 204.08095631661564
    samples: 61
  outside_fraction:
    mean: 0.0004111230210517048
    stderr: 0.00011556791358357458
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005320706392366872
    stderr: 0.00013573196301911627
    samples: 61
  theta_second_moment:
    mean: 1.703694730378882
    stderr: 0.009728810521951011
    samples: 61
  theta_second_moment_run: 2.350821692941691
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1058.1803278688524
    stderr: 2.271889057352658
    samples: 61
  fraction_frictionless:
    mean: 0.23787522181542337
    stderr: 0.004199352570573251
    samples: 61
  fraction_sliding:
    mean: 0.0717511360479419
    stderr: 0.005506608372745739
    samples: 61
  fraction_sticking:
    mean: 0.6903736421366344
    stderr: 0.007414249630633637
    samples: 61
  mean_normal_force:
    mean: 4771.259896202436
    stderr: 527.4295107494178
    samples: 61
  mean_tangential_force:
    mean: 1542.9770103174117
    stderr: 167.80261973666057
    samples: 61
  outside_fraction:
    mean: 0.13328141333258203
    stderr: 0.002840458932710945
    samples: 61
  tangential_outside_fraction:
    mean: 0.0031630430021769764
    stderr: 0.00036269058005260934
    samples: 61
  theta_second_moment:
    mean: 2.240835730003997
    stderr: 0.01898363925342834
    samples: 61
  theta_second_moment_run: 3.0853644184974507
  underflow_fraction:
    mean: 0.13067549659098537
    stderr: 0.0026866011486216626
    samples: 61
mobilization:
  contacts:
    mean: 806.5737704918033
    stderr: 5.2165196841170225
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.09484738356856505
    stderr: 0.007802606736282327
    samples: 61
  sliding_fraction:
    mean: 0.09484738356856505
    stderr: 0.007802606736282327
    samples: 61
  sticking_fraction:
    mean: 0.905152616431435
    stderr: 0.007802606736282327
    samples: 61
physics:
  box: 8.79337 x 8.79337 x 8.79337 (Lees-Edwards offset 4.2843e-06)
  contact_stiffness: 42558347.598555855
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.25583e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 3.21888e-05 d_s (0.321888 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 660 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.31521e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.565"
rheology:
  N1:
    mean: -72.42918098258431
    stderr: 42.35220116228424
    samples: 301
  N2:
    mean: -421.00804867713094
    stderr: 48.38509265920012
    samples: 301
  eta_s:
    mean: 1251.3557179181942
    stderr: 107.6690680377255
    samples: 301
  eta_s_contact:
    mean: 1243.9290296369456
    stderr: 107.66841813171042
    samples: 301
  eta_s_kinetic:
    mean: -0.007145353995397893
    stderr: 0.0006563554144919311
    samples: 301
  eta_s_lubrication:
    mean: 5.021333635245097
    stderr: 0.13093189327925886
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4125000000000068
    stderr: 3.845925372767128e-15
    samples: 301
  max_overlap:
    mean: 0.0007797905653715326
    stderr: 6.834054104055738e-05
    samples: 301
  mean_overlap:
    mean: 0.00014173215546187703
    stderr: 1.2033598027423587e-05
    samples: 301
  particle_pressure:
    mean: 2861.680160110782
    stderr: 260.1722507995458
    samples: 301
  shear_stress:
    mean: 1251.3557179181942
    stderr: 107.6690680377255
    samples: 301
  stress_contact:
    xx:
      mean: -3049.4271375790745
      stderr: 286.91969669381785
      samples: 301
    xy:
      mean: 1243.9290296369456
      stderr: 107.66841813171042
      samples: 301
    xz:
      mean: -9.118002820670593
      stderr: 15.6489893565531
      samples: 301
    yy:
      mean: -2977.9142503265066
      stderr: 265.2846621971692
      samples: 301
    yz:
      mean: 7.107702878661996
      stderr: 19.280578296361732
      samples: 301
    zz:
      mean: -2557.02127280053
      stderr: 230.48344038205653
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.04706670150454189
      stderr: 0.0023642724218745598
      samples: 301
    xy:
      mean: -0.007145353995397893
      stderr: 0.0006563554144919311
      samples: 301
    xz:
      mean: 0.000377955197484798
      stderr: 0.0002676013886885351
      samples: 301
    yy:
      mean: -0.04447592696159163
      stderr: 0.0024232200736875043
      samples: 301
    yz:
      mean: -0.00017179582284220995
      stderr: 0.00027436016337409374
      samples: 301
    zz:
      mean: -0.040395398843726144
      stderr: 0.0024540734675199236
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.8280927109694005
      stderr: 0.2344463834607031
      samples: 301
    xy:
      mean: 5.021333635245097
      stderr: 0.13093189327925886
      samples: 301
    xz:
      mean: 0.1441612757155987
      stderr: 0.11688331361022322
      samples: 301
    yy:
      mean: 0.08561024450751809
      stderr: 0.22783961903735953
      samples: 301
    yz:
      mean: -0.04236898658219572
      stderr: 0.11862320707839025
      samples: 301
    zz:
      mean: 0.19660086754338982
      stderr: 0.20894101563496204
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
      mean: 1.4125000000000068
      stderr: 3.845925372767128e-15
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
      mean: -3050.302296991547
      stderr: 286.90682231718796
      samples: 301
    xy:
      mean: 1251.3557179181942
      stderr: 107.6690680377255
      samples: 301
    xz:
      mean: -8.973463589757513
      stderr: 15.603317730871458
      samples: 301
    yy:
      mean: -2977.873116008962
      stderr: 265.3580493733786
      samples: 301
    yz:
      mean: 7.065162096256964
      stderr: 19.257484795952706
      samples: 301
    zz:
      mean: -2556.865067331833
      stderr: 230.49247270264075
      samples: 301
run:
  dt: 4.928012525385331e-06
  events: 301
  final_strain: 7.000000487225494
  output: results/point-0039.h5
  particle_steps_per_second: 1406226.2882496426
  particles: 500
  seed: 1
  status: complete
  steps: 1438578
  wall_seconds: 511.503024805

