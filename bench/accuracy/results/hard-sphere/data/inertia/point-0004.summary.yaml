coordination:
  Z:
    mean: 4.142732673267328
    stderr: 0.07339117944912876
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 3.605340042200943
    stderr: 0.0658007104244258
    samples: 101
  Z_s0_s0:
    mean: 2.2271817345668987
    stderr: 0.04761783177028142
    samples: 101
  Z_s0_s1:
    mean: 1.3781583076340422
    stderr: 0.021039029092276038
    samples: 101
  Z_s1:
    mean: 5.610536426777007
    stderr: 0.09971901737651905
    samples: 101
  Z_s1_s0:
    mean: 3.764223437269101
    stderr: 0.05746481080427631
    samples: 101
  Z_s1_s1:
    mean: 1.8463129895079056
    stderr: 0.04813632207751571
    samples: 101
  Z_sliding:
    mean: 0.036039603960396065
    stderr: 0.0011542363462419569
    samples: 101
  Z_sticking:
    mean: 4.106693069306932
    stderr: 0.07395770500254767
    samples: 101
  Z_within_gap_min:
    mean: 4.420118811881188
    stderr: 0.04958291549411137
    samples: 101
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 101
  contacts:
    mean: 1035.6831683168316
    stderr: 18.347794862282193
    samples: 101
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 101
coordination_frictional:
  Z:
    mean: 4.142732673267328
    stderr: 0.07339117944912876
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 3.605340042200943
    stderr: 0.0658007104244258
    samples: 101
  Z_s0_s0:
    mean: 2.2271817345668987
    stderr: 0.04761783177028142
    samples: 101
  Z_s0_s1:
    mean: 1.3781583076340422
    stderr: 0.021039029092276038
    samples: 101
  Z_s1:
    mean: 5.610536426777007
    stderr: 0.09971901737651905
    samples: 101
  Z_s1_s0:
    mean: 3.764223437269101
    stderr: 0.05746481080427631
    samples: 101
  Z_s1_s1:
    mean: 1.8463129895079056
    stderr: 0.04813632207751571
    samples: 101
  Z_sliding:
    mean: 0.036039603960396065
    stderr: 0.0011542363462419569
    samples: 101
  Z_sticking:
    mean: 4.106693069306932
    stderr: 0.07395770500254767
    samples: 101
  Z_within_gap_min:
    mean: 4.420118811881188
    stderr: 0.04958291549411137
    samples: 101
  Z_without_rattlers:
    mean: 4.3423225401722085
    stderr: 0.058665493133541254
    samples: 101
  contacts:
    mean: 1035.6831683168316
    stderr: 18.347794862282193
    samples: 101
  rattler_fraction:
    mean: 0.05269306930693071
    stderr: 0.00502723128248813
    samples: 101
force_distribution:
  contacts:
    mean: 1037.904761904762
    stderr: 20.067850822181114
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.008387897519716003
    stderr: 0.0005292085295318789
    samples: 21
  fraction_sticking:
    mean: 0.9916121024802842
    stderr: 0.00052920852953188
    samples: 21
  mean_normal_force:
    mean: 8782.724163012394
    stderr: 995.2941545703784
    samples: 21
  mean_tangential_force:
    mean: 3885.8189622217865
    stderr: 447.8637691051602
    samples: 21
  outside_fraction:
    mean: 0.0020898038344566955
    stderr: 0.00040645732896683277
    samples: 21
  tangential_outside_fraction:
    mean: 0.0003996347308797526
    stderr: 0.00026715866876343507
    samples: 21
  theta_second_moment:
    mean: 1.7094139703786493
    stderr: 0.011899683374833813
    samples: 21
  theta_second_moment_run: 1.8091100374459264
  underflow_fraction:
    mean: 0.0014551409896598807
    stderr: 0.00024608472836789956
    samples: 21
force_distribution_contact:
  contacts:
    mean: 1037.904761904762
    stderr: 20.067850822181114
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.008387897519716003
    stderr: 0.0005292085295318789
    samples: 21
  fraction_sticking:
    mean: 0.9916121024802842
    stderr: 0.00052920852953188
    samples: 21
  mean_normal_force:
    mean: 8782.474808429903
    stderr: 994.6470098088043
    samples: 21
  mean_tangential_force:
    mean: 3885.8189622217865
    stderr: 447.8637691051602
    samples: 21
  outside_fraction:
    mean: 0.0006346628447968149
    stderr: 0.0003532244677271478
    samples: 21
  tangential_outside_fraction:
    mean: 0.0003996347308797526
    stderr: 0.00026715866876343507
    samples: 21
  theta_second_moment:
    mean: 1.709434414896818
    stderr: 0.0117502596584407
    samples: 21
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 21
force_distribution_within_gap_min:
  contacts:
    mean: 1107
    stderr: 12.609148464507824
    samples: 21
  fraction_frictionless:
    mean: 0.06285404033152893
    stderr: 0.007585398098570999
    samples: 21
  fraction_sliding:
    mean: 0.007846374832134125
    stderr: 0.00048686634489094113
    samples: 21
  fraction_sticking:
    mean: 0.929299584836337
    stderr: 0.008068652567336987
    samples: 21
  mean_normal_force:
    mean: 8271.094657960188
    stderr: 996.9086626036898
    samples: 21
  mean_tangential_force:
    mean: 3659.3297699599075
    stderr: 447.94507517780505
    samples: 21
  outside_fraction:
    mean: 0.03582990139243826
    stderr: 0.005323515798979337
    samples: 21
  tangential_outside_fraction:
    mean: 0.0006199084641889266
    stderr: 0.0002701229038861006
    samples: 21
  theta_second_moment:
    mean: 1.8254992009267128
    stderr: 0.018594052766788525
    samples: 21
  theta_second_moment_run: 1.9295049012434609
  underflow_fraction:
    mean: 0.03496565412956057
    stderr: 0.0053002422533184315
    samples: 21
mobilization:
  contacts:
    mean: 1037.904761904762
    stderr: 20.067850822181114
    samples: 21
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 21
  mobilized_fraction:
    mean: 0.008387897519716003
    stderr: 0.0005292085295318789
    samples: 21
  sliding_fraction:
    mean: 0.008387897519716003
    stderr: 0.0005292085295318789
    samples: 21
  sticking_fraction:
    mean: 0.9916121024802842
    stderr: 0.00052920852953188
    samples: 21
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 5.81727e-06)
  contact_stiffness: 1.0e+06
  contact_time: 8.03719e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 552 times so far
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
    mean: 382.29966584284136
    stderr: 190.77362933879837
    samples: 101
  N2:
    mean: -1010.8915081988665
    stderr: 180.4503169236918
    samples: 101
  eta_s:
    mean: 2189.119682968258
    stderr: 245.95033732581155
    samples: 101
  eta_s_contact:
    mean: 2181.7765044774774
    stderr: 245.75266122369652
    samples: 101
  eta_s_kinetic:
    mean: -0.0009427841563105264
    stderr: 0.00010980172616493492
    samples: 101
  eta_s_lubrication:
    mean: 4.9691212749367315
    stderr: 0.4403710832531386
    samples: 101
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 101
  eta_s_stresslet:
    mean: 1.3750000000000002
    stderr: 0
    samples: 101
  max_overlap:
    mean: 0.050781216954041614
    stderr: 0.005764951537904197
    samples: 101
  mean_overlap:
    mean: 0.00881958180194591
    stderr: 0.000948655148942866
    samples: 101
  particle_pressure:
    mean: 5080.8844684907945
    stderr: 612.3256403499694
    samples: 101
  shear_stress:
    mean: 2189.119682968258
    stderr: 245.95033732581155
    samples: 101
  stress_contact:
    xx:
      mean: -5161.831827337932
      stderr: 600.9853629710744
      samples: 101
    xy:
      mean: 2181.7765044774774
      stderr: 245.75266122369652
      samples: 101
    xz:
      mean: -5.921431111130328
      stderr: 49.98756306018645
      samples: 101
    yy:
      mean: -5545.7386515037815
      stderr: 687.0682537687464
      samples: 101
    yz:
      mean: 92.53205788840313
      stderr: 53.53854547859577
      samples: 101
    zz:
      mean: -4534.404665310776
      stderr: 568.5850597470429
      samples: 101
  stress_kinetic:
    xx:
      mean: -0.006311852962261272
      stderr: 0.0004109275008356024
      samples: 101
    xy:
      mean: -0.0009427841563105264
      stderr: 0.00010980172616493492
      samples: 101
    xz:
      mean: -3.765262046705836e-05
      stderr: 8.734012706699461e-05
      samples: 101
    yy:
      mean: -0.006364597686870666
      stderr: 0.0003997016204752525
      samples: 101
    yz:
      mean: -3.140905997349508e-05
      stderr: 6.456576593500077e-05
      samples: 101
    zz:
      mean: -0.005686616479593117
      stderr: 0.0003723712697677887
      samples: 101
  stress_lubrication:
    xx:
      mean: -1.1437214709602788
      stderr: 0.6498746824020181
      samples: 101
    xy:
      mean: 4.9691212749367315
      stderr: 0.4403710832531386
      samples: 101
    xz:
      mean: -0.10627627692263733
      stderr: 0.3105567917387041
      samples: 101
    yy:
      mean: 0.46348959677185386
      stderr: 1.1698156565770834
      samples: 101
    yz:
      mean: 0.3394488278041825
      stderr: 0.349630233248234
      samples: 101
    zz:
      mean: 0.020333621426519982
      stderr: 0.6389615385865186
      samples: 101
  stress_solvent:
    xx:
      mean: 0
      stderr: 0
      samples: 101
    xy:
      mean: 1
      stderr: 0
      samples: 101
    xz:
      mean: 0
      stderr: 0
      samples: 101
    yy:
      mean: 0
      stderr: 0
      samples: 101
    yz:
      mean: 0
      stderr: 0
      samples: 101
    zz:
      mean: 0
      stderr: 0
      samples: 101
  stress_stresslet:
    xx:
      mean: 0
      stderr: 0
      samples: 101
    xy:
      mean: 1.3750000000000002
      stderr: 0
      samples: 101
    xz:
      mean: 0
      stderr: 0
      samples: 101
    yy:
      mean: 0
      stderr: 0
      samples: 101
    yz:
      mean: 0
      stderr: 0
      samples: 101
    zz:
      mean: 0
      stderr: 0
      samples: 101
  stress_total:
    xx:
      mean: -5162.9818606618555
      stderr: 601.2062611153783
      samples: 101
    xy:
      mean: 2189.119682968258
      stderr: 245.95033732581155
      samples: 101
    xz:
      mean: -6.027745040673455
      stderr: 49.973809811876734
      samples: 101
    yy:
      mean: -5545.281526504696
      stderr: 687.2786469386316
      samples: 101
    yz:
      mean: 92.87147530714734
      stderr: 53.67740522466662
      samples: 101
    zz:
      mean: -4534.39001830583
      stderr: 568.484051973086
      samples: 101
run:
  dt: 1.3336151656835997e-06
  events: 101
  final_strain: 3.0000006555843997
  output: /work/runs/hs-work/inertia/point-0004.h5
  particle_steps_per_second: 1203876.3314630124
  particles: 500
  seed: 1
  status: complete
  steps: 2249525
  wall_seconds: 934.284087663

