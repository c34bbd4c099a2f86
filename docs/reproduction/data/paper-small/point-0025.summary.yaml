coordination:
  Z:
    mean: 4.69914950166113
    stderr: 0.04336015568476365
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.130457672966254
    stderr: 0.038697986141962376
    samples: 301
  Z_s0_s0:
    mean: 2.617450029954797
    stderr: 0.029490502669428556
    samples: 301
  Z_s0_s1:
    mean: 1.5130076430114558
    stderr: 0.014584960737383931
    samples: 301
  Z_s1:
    mean: 6.252442108394899
    stderr: 0.05988420212214453
    samples: 301
  Z_s1_s0:
    mean: 4.132543263747705
    stderr: 0.03983653455136212
    samples: 301
  Z_s1_s1:
    mean: 2.1198988446471945
    stderr: 0.058678674233584006
    samples: 301
  Z_sliding:
    mean: 2.117036544850498
    stderr: 0.017676351102240265
    samples: 301
  Z_sticking:
    mean: 2.582112956810631
    stderr: 0.05899511469802021
    samples: 301
  Z_within_gap_min:
    mean: 5.388186046511629
    stderr: 0.020406210348461486
    samples: 301
  Z_without_rattlers:
    mean: 0.6865978907671919
    stderr: 0.24399529524798916
    samples: 301
  contacts:
    mean: 1174.7873754152824
    stderr: 10.840038921190919
    samples: 301
  rattler_fraction:
    mean: 0.8983920265780729
    stderr: 0.0362875169208677
    samples: 301
coordination_frictional:
  Z:
    mean: 4.69914950166113
    stderr: 0.04336015568476365
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.130457672966254
    stderr: 0.038697986141962376
    samples: 301
  Z_s0_s0:
    mean: 2.617450029954797
    stderr: 0.029490502669428556
    samples: 301
  Z_s0_s1:
    mean: 1.5130076430114558
    stderr: 0.014584960737383931
    samples: 301
  Z_s1:
    mean: 6.252442108394899
    stderr: 0.05988420212214453
    samples: 301
  Z_s1_s0:
    mean: 4.132543263747705
    stderr: 0.03983653455136212
    samples: 301
  Z_s1_s1:
    mean: 2.1198988446471945
    stderr: 0.058678674233584006
    samples: 301
  Z_sliding:
    mean: 2.117036544850498
    stderr: 0.017676351102240265
    samples: 301
  Z_sticking:
    mean: 2.582112956810631
    stderr: 0.05899511469802021
    samples: 301
  Z_within_gap_min:
    mean: 5.388186046511629
    stderr: 0.020406210348461486
    samples: 301
  Z_without_rattlers:
    mean: 4.949783548228171
    stderr: 0.038366823568674345
    samples: 301
  contacts:
    mean: 1174.7873754152824
    stderr: 10.840038921190919
    samples: 301
  rattler_fraction:
    mean: 0.06001993355481724
    stderr: 0.002480613242062264
    samples: 301
force_distribution:
  contacts:
    mean: 1172.7868852459017
    stderr: 10.339588117215092
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.4518177061729776
    stderr: 0.008811824539010202
    samples: 61
  fraction_sticking:
    mean: 0.5481822938270224
    stderr: 0.008811824539010204
    samples: 61
  mean_normal_force:
    mean: 150655.22233111196
    stderr: 33590.20473210749
    samples: 61
  mean_tangential_force:
    mean: 20622.950536265955
    stderr: 4614.80252766785
    samples: 61
  outside_fraction:
    mean: 0.0004157799549281751
    stderr: 0.00012136518522069059
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005545219518899605
    stderr: 0.00011810593284008469
    samples: 61
  theta_second_moment:
    mean: 1.7716899766192173
    stderr: 0.007940180225700746
    samples: 61
  theta_second_moment_run: 4.774553039445244
  underflow_fraction:
    mean: 4.3386305507860466e-05
    stderr: 2.4659111745798194e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1172.7868852459017
    stderr: 10.339588117215092
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.4518177061729776
    stderr: 0.008811824539010202
    samples: 61
  fraction_sticking:
    mean: 0.5481822938270224
    stderr: 0.008811824539010204
    samples: 61
  mean_normal_force:
    mean: 150654.600348658
    stderr: 33590.11338685353
    samples: 61
  mean_tangential_force:
    mean: 20622.950536265955
    stderr: 4614.80252766785
    samples: 61
  outside_fraction:
    mean: 0.00037239364942031467
    stderr: 0.00012301441261182208
    samples: 61
  tangential_outside_fraction:
    mean: 0.0005545219518899605
    stderr: 0.00011810593284008469
    samples: 61
  theta_second_moment:
    mean: 1.77170947705913
    stderr: 0.007943870411202715
    samples: 61
  theta_second_moment_run: 4.774577280103966
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1346.0983606557377
    stderr: 4.59511102324641
    samples: 61
  fraction_frictionless:
    mean: 0.12926432618459627
    stderr: 0.004900772625106187
    samples: 61
  fraction_sliding:
    mean: 0.39193856186417764
    stderr: 0.0057124192045508206
    samples: 61
  fraction_sticking:
    mean: 0.47879711195122615
    stderr: 0.010135471584539878
    samples: 61
  mean_normal_force:
    mean: 136334.88756382625
    stderr: 30870.06201736849
    samples: 61
  mean_tangential_force:
    mean: 18664.97362573264
    stderr: 4241.936013403509
    samples: 61
  outside_fraction:
    mean: 0.07631888395329701
    stderr: 0.003317594388043412
    samples: 61
  tangential_outside_fraction:
    mean: 0.0013614624861221863
    stderr: 0.00013646038317335633
    samples: 61
  theta_second_moment:
    mean: 2.038242690131731
    stderr: 0.016588768175250335
    samples: 61
  theta_second_moment_run: 5.480079797665575
  underflow_fraction:
    mean: 0.07475044715159568
    stderr: 0.0032509178882095162
    samples: 61
mobilization:
  contacts:
    mean: 1172.7868852459017
    stderr: 10.339588117215092
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.4518177061729776
    stderr: 0.008811824539010202
    samples: 61
  sliding_fraction:
    mean: 0.4518177061729776
    stderr: 0.008811824539010202
    samples: 61
  sticking_fraction:
    mean: 0.5481822938270224
    stderr: 0.008811824539010204
    samples: 61
physics:
  box: 8.5716 x 8.5716 x 8.5716 (Lees-Edwards offset 3.86453e-06)
  contact_stiffness: 3.0e+08
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3e+08 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.00101036 d_s (10.1036 x the target, k_n at its bound: widen forces.contact.auto_stiffness.smallest/largest)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 732 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.20332e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.61"
rheology:
  N1:
    mean: -745.6946113105337
    stderr: 1697.383350697227
    samples: 301
  N2:
    mean: -12101.91318016494
    stderr: 3056.36236022764
    samples: 301
  eta_s:
    mean: 38655.01717327907
    stderr: 9180.104079389881
    samples: 301
  eta_s_contact:
    mean: 38644.74767779142
    stderr: 9180.069524699826
    samples: 301
  eta_s_kinetic:
    mean: -0.002905825616570997
    stderr: 0.00029188333102417936
    samples: 301
  eta_s_lubrication:
    mean: 7.7474013132285995
    stderr: 0.15639336438738172
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5249999999999921
    stderr: 4.7433079597461246e-15
    samples: 301
  max_overlap:
    mean: 0.0026914471493035817
    stderr: 0.0006414320724969848
    samples: 301
  mean_overlap:
    mean: 0.0004886305627837794
    stderr: 0.00011882841550528126
    samples: 301
  particle_pressure:
    mean: 112874.9374608948
    stderr: 28276.992478357522
    samples: 301
  shear_stress:
    mean: 38655.01717327907
    stderr: 9180.104079389881
    samples: 301
  stress_contact:
    xx:
      mean: -117405.22257563271
      stderr: 29397.350645617003
      samples: 301
    xy:
      mean: 38644.74767779142
      stderr: 9180.069524699826
      samples: 301
    xz:
      mean: 331.9067376292736
      stderr: 424.1515404671479
      samples: 301
    yy:
      mean: -116660.39726707191
      stderr: 29174.15244233115
      samples: 301
    yz:
      mean: 1241.9784076583555
      stderr: 563.8724264804221
      samples: 301
    zz:
      mean: -104558.65686830608
      stderr: 26297.28054633702
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.03358772274842107
      stderr: 0.001172481726856327
      samples: 301
    xy:
      mean: -0.002905825616570997
      stderr: 0.00029188333102417936
      samples: 301
    xz:
      mean: -0.00017332823195904875
      stderr: 0.0002635405713998744
      samples: 301
    yy:
      mean: -0.032991582347018614
      stderr: 0.0013508385128480232
      samples: 301
    yz:
      mean: -0.00021456494873766763
      stderr: 0.00031034909856674604
      samples: 301
    zz:
      mean: -0.028898989322611233
      stderr: 0.0010003561126585674
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7820984680544939
      stderr: 0.30499193080223
      samples: 301
    xy:
      mean: 7.7474013132285995
      stderr: 0.15639336438738172
      samples: 301
    xz:
      mean: 0.06313048492568123
      stderr: 0.11059258862629912
      samples: 301
    yy:
      mean: 0.0866081412864324
      stderr: 0.343055033239784
      samples: 301
    yz:
      mean: -0.06484538429368361
      stderr: 0.11211894400361651
      samples: 301
    zz:
      mean: 0.2552969473748053
      stderr: 0.2921101225491397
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
      mean: 1.5249999999999921
      stderr: 4.7433079597461246e-15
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
      mean: -117406.0382618235
      stderr: 29397.29703362925
      samples: 301
    xy:
      mean: 38655.01717327907
      stderr: 9180.104079389881
      samples: 301
    xz:
      mean: 331.9696947859673
      stderr: 424.1505272247477
      samples: 301
    yy:
      mean: -116660.34365051292
      stderr: 29174.06394432877
      samples: 301
    yz:
      mean: 1241.9133477091127
      stderr: 563.8654627672552
      samples: 301
    zz:
      mean: -104558.43047034802
      stderr: 26297.217280328852
      samples: 301
run:
  dt: 1.8561093322772359e-06
  events: 301
  final_strain: 7.000000450857117
  output: results/point-0025.h5
  particle_steps_per_second: 1685945.296260161
  particles: 500
  seed: 1
  status: complete
  steps: 3650831
  wall_seconds: 1082.725224863

