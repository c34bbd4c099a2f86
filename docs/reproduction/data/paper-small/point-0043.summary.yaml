coordination:
  Z:
    mean: 2.5591495016611288
    stderr: 0.019467665428439442
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.2151934353611806
    stderr: 0.020917400169683496
    samples: 301
  Z_s0_s0:
    mean: 1.364849409073579
    stderr: 0.019042562962607583
    samples: 301
  Z_s0_s1:
    mean: 0.850344026287602
    stderr: 0.005519405023110514
    samples: 301
  Z_s1:
    mean: 3.4986115931968076
    stderr: 0.023372517060959056
    samples: 301
  Z_s1_s0:
    mean: 2.322581444934796
    stderr: 0.015075389839242136
    samples: 301
  Z_s1_s1:
    mean: 1.1760301482620115
    stderr: 0.03593602839778193
    samples: 301
  Z_sliding:
    mean: 0.022299003322259054
    stderr: 0.0005029380973843879
    samples: 301
  Z_sticking:
    mean: 2.5368504983388713
    stderr: 0.019555575541640287
    samples: 301
  Z_within_gap_min:
    mean: 3.27695681063123
    stderr: 0.02538136492455027
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 639.7873754152824
    stderr: 4.866916357109846
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.5591495016611288
    stderr: 0.019467665428439442
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.2151934353611806
    stderr: 0.020917400169683496
    samples: 301
  Z_s0_s0:
    mean: 1.364849409073579
    stderr: 0.019042562962607583
    samples: 301
  Z_s0_s1:
    mean: 0.850344026287602
    stderr: 0.005519405023110514
    samples: 301
  Z_s1:
    mean: 3.4986115931968076
    stderr: 0.023372517060959056
    samples: 301
  Z_s1_s0:
    mean: 2.322581444934796
    stderr: 0.015075389839242136
    samples: 301
  Z_s1_s1:
    mean: 1.1760301482620115
    stderr: 0.03593602839778193
    samples: 301
  Z_sliding:
    mean: 0.022299003322259054
    stderr: 0.0005029380973843879
    samples: 301
  Z_sticking:
    mean: 2.5368504983388713
    stderr: 0.019555575541640287
    samples: 301
  Z_within_gap_min:
    mean: 3.27695681063123
    stderr: 0.02538136492455027
    samples: 301
  Z_without_rattlers:
    mean: 3.0921044133320277
    stderr: 0.016988393020555808
    samples: 301
  contacts:
    mean: 639.7873754152824
    stderr: 4.866916357109846
    samples: 301
  rattler_fraction:
    mean: 0.2500730897009967
    stderr: 0.005413273211926583
    samples: 301
force_distribution:
  contacts:
    mean: 639.7704918032787
    stderr: 5.423183985690849
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.009405530817858072
    stderr: 0.00039647807382114697
    samples: 61
  fraction_sticking:
    mean: 0.9905944691821419
    stderr: 0.00039647807382114697
    samples: 61
  mean_normal_force:
    mean: 240.88651420615622
    stderr: 11.927128249336036
    samples: 61
  mean_tangential_force:
    mean: 107.34261184481653
    stderr: 5.017855922226622
    samples: 61
  outside_fraction:
    mean: 0.0030672745605328793
    stderr: 0.0003127784310270488
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007234971739538275
    stderr: 0.0001670427150394318
    samples: 61
  theta_second_moment:
    mean: 1.835146906880515
    stderr: 0.014740525442123368
    samples: 61
  theta_second_moment_run: 1.9420057768269094
  underflow_fraction:
    mean: 0.0016380957810940787
    stderr: 0.00017746272346007966
    samples: 61
force_distribution_contact:
  contacts:
    mean: 639.7704918032787
    stderr: 5.423183985690849
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.009405530817858072
    stderr: 0.00039647807382114697
    samples: 61
  fraction_sticking:
    mean: 0.9905944691821419
    stderr: 0.00039647807382114697
    samples: 61
  mean_normal_force:
    mean: 240.890962720419
    stderr: 11.894737089079479
    samples: 61
  mean_tangential_force:
    mean: 107.34261184481653
    stderr: 5.017855922226622
    samples: 61
  outside_fraction:
    mean: 0.0013542305528560473
    stderr: 0.00026291460281675685
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007234971739538275
    stderr: 0.0001670427150394318
    samples: 61
  theta_second_moment:
    mean: 1.835710375330312
    stderr: 0.014684447472607816
    samples: 61
  theta_second_moment_run: 1.9422934947575405
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 818.639344262295
    stderr: 6.012887874619203
    samples: 61
  fraction_frictionless:
    mean: 0.21857184286706957
    stderr: 0.002390230140686219
    samples: 61
  fraction_sliding:
    mean: 0.0073391819968598275
    stderr: 0.0003082874406276089
    samples: 61
  fraction_sticking:
    mean: 0.7740889751360708
    stderr: 0.002446040048548218
    samples: 61
  mean_normal_force:
    mean: 188.57412210708173
    stderr: 9.71670924212379
    samples: 61
  mean_tangential_force:
    mean: 84.08176429789786
    stderr: 4.10851700635158
    samples: 61
  outside_fraction:
    mean: 0.13994521046628097
    stderr: 0.0018448204176537317
    samples: 61
  tangential_outside_fraction:
    mean: 0.002990715628853026
    stderr: 0.0004024260683295779
    samples: 61
  theta_second_moment:
    mean: 2.36726597791762
    stderr: 0.021105896436273495
    samples: 61
  theta_second_moment_run: 2.501133828045025
  underflow_fraction:
    mean: 0.13505293755032136
    stderr: 0.001702995236242588
    samples: 61
mobilization:
  contacts:
    mean: 639.7704918032787
    stderr: 5.423183985690849
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.009405530817858072
    stderr: 0.00039647807382114697
    samples: 61
  sliding_fraction:
    mean: 0.009405530817858072
    stderr: 0.00039647807382114697
    samples: 61
  sticking_fraction:
    mean: 0.9905944691821419
    stderr: 0.00039647807382114697
    samples: 61
physics:
  box: 9.22089 x 9.22089 x 9.22089 (Lees-Edwards offset 6.73927e-05)
  contact_stiffness: 1381092.4557628133
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.38109e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 3 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000150277 d_s (1.50277 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 326 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.01131e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.49"
rheology:
  N1:
    mean: -1.6496521914643898
    stderr: 1.5711656810855827
    samples: 301
  N2:
    mean: -24.759961015423166
    stderr: 1.5091261834028646
    samples: 301
  eta_s:
    mean: 58.99851166879398
    stderr: 3.277838885760445
    samples: 301
  eta_s_contact:
    mean: 53.89675971791537
    stderr: 3.31117572519322
    samples: 301
  eta_s_kinetic:
    mean: 0.0005396832970486318
    stderr: 0.0001106397702852368
    samples: 301
  eta_s_lubrication:
    mean: 2.8762122675816144
    stderr: 0.04556710115032595
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.2250000000000043
    stderr: 2.4357527360858474e-15
    samples: 301
  max_overlap:
    mean: 0.001063668270308274
    stderr: 6.256429345542976e-05
    samples: 301
  mean_overlap:
    mean: 0.00017413884452167707
    stderr: 1.1744172429224158e-05
    samples: 301
  particle_pressure:
    mean: 77.02441721511836
    stderr: 5.753763505762729
    samples: 301
  shear_stress:
    mean: 58.99851166879398
    stderr: 3.277838885760445
    samples: 301
  stress_contact:
    xx:
      mean: -85.83830883953512
      stderr: 6.475153236684492
      samples: 301
    xy:
      mean: 53.89675971791537
      stderr: 3.31117572519322
      samples: 301
    xz:
      mean: 0.5644433559890338
      stderr: 0.5623394194641189
      samples: 301
    yy:
      mean: -84.99566892951334
      stderr: 3.21518490068057
      samples: 301
    yz:
      mean: -0.5281929813067302
      stderr: 0.6778512804786323
      samples: 301
    zz:
      mean: -60.18830455417635
      stderr: 5.450767862216379
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.008268950410852726
      stderr: 0.00023646781575425822
      samples: 301
    xy:
      mean: 0.0005396832970486318
      stderr: 0.0001106397702852368
      samples: 301
    xz:
      mean: 0.00013392964623782982
      stderr: 9.143243832458044e-05
      samples: 301
    yy:
      mean: -0.008127412630343238
      stderr: 0.0001900742411962976
      samples: 301
    yz:
      mean: -0.00010825641010408227
      stderr: 7.371420135031552e-05
      samples: 301
    zz:
      mean: -0.005779867701600548
      stderr: 0.0002100291394627905
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5309278912897897
      stderr: 0.056979596800274125
      samples: 301
    xy:
      mean: 2.8762122675816144
      stderr: 0.04556710115032595
      samples: 301
    xz:
      mean: 0.0017466676456771482
      stderr: 0.04151452984232362
      samples: 301
    yy:
      mean: 0.27594285237236726
      stderr: 0.06422030365662916
      samples: 301
    yz:
      mean: 0.004749229608127473
      stderr: 0.031097484062495205
      samples: 301
    zz:
      mean: 0.22619194752976748
      stderr: 0.053917819525684495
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
      mean: 1.2250000000000043
      stderr: 2.4357527360858474e-15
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
      mean: -86.37750568123568
      stderr: 6.47306179252613
      samples: 301
    xy:
      mean: 58.99851166879398
      stderr: 3.277838885760445
      samples: 301
    xz:
      mean: 0.566323953280949
      stderr: 0.5659004078255653
      samples: 301
    yy:
      mean: -84.72785348977135
      stderr: 3.22620444655519
      samples: 301
    yz:
      mean: -0.5235520081087067
      stderr: 0.6774654154905462
      samples: 301
    zz:
      mean: -59.96789247434811
      stderr: 5.449697899187152
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0043.h5
  particle_steps_per_second: 1658583.4609548077
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 98.896440162

