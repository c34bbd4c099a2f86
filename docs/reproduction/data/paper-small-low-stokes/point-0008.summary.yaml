coordination:
  Z:
    mean: 3.7249271523178833
    stderr: 0.024392797701043273
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.2403104983172297
    stderr: 0.022929326650161685
    samples: 151
  Z_s0_s0:
    mean: 2.0383599319654033
    stderr: 0.014678791136632743
    samples: 151
  Z_s0_s1:
    mean: 1.201950566351825
    stderr: 0.018060195504156638
    samples: 151
  Z_s1:
    mean: 5.048581595334585
    stderr: 0.03940989867704255
    samples: 151
  Z_s1_s0:
    mean: 3.282939606602749
    stderr: 0.04932859369045845
    samples: 151
  Z_s1_s1:
    mean: 1.7656419887318375
    stderr: 0.023482549288313115
    samples: 151
  Z_sliding:
    mean: 0.8795231788079472
    stderr: 0.008889987392624239
    samples: 151
  Z_sticking:
    mean: 2.8454039735099332
    stderr: 0.0304099070762015
    samples: 151
  Z_within_gap_min:
    mean: 4.589324503311256
    stderr: 0.02646958925571803
    samples: 151
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 151
  contacts:
    mean: 931.2317880794702
    stderr: 6.098199425260816
    samples: 151
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 151
coordination_frictional:
  Z:
    mean: 3.7249271523178833
    stderr: 0.024392797701043273
    samples: 151
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 151
  Z_s0:
    mean: 3.2403104983172297
    stderr: 0.022929326650161685
    samples: 151
  Z_s0_s0:
    mean: 2.0383599319654033
    stderr: 0.014678791136632743
    samples: 151
  Z_s0_s1:
    mean: 1.201950566351825
    stderr: 0.018060195504156638
    samples: 151
  Z_s1:
    mean: 5.048581595334585
    stderr: 0.03940989867704255
    samples: 151
  Z_s1_s0:
    mean: 3.282939606602749
    stderr: 0.04932859369045845
    samples: 151
  Z_s1_s1:
    mean: 1.7656419887318375
    stderr: 0.023482549288313115
    samples: 151
  Z_sliding:
    mean: 0.8795231788079472
    stderr: 0.008889987392624239
    samples: 151
  Z_sticking:
    mean: 2.8454039735099332
    stderr: 0.0304099070762015
    samples: 151
  Z_within_gap_min:
    mean: 4.589324503311256
    stderr: 0.02646958925571803
    samples: 151
  Z_without_rattlers:
    mean: 4.099977133001869
    stderr: 0.017658899350935182
    samples: 151
  contacts:
    mean: 931.2317880794702
    stderr: 6.098199425260816
    samples: 151
  rattler_fraction:
    mean: 0.11491390728476822
    stderr: 0.003292607326174104
    samples: 151
force_distribution:
  contacts:
    mean: 931.6774193548387
    stderr: 10.13045200994367
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.23190994451108896
    stderr: 0.004840615140322395
    samples: 31
  fraction_sticking:
    mean: 0.7680900554889112
    stderr: 0.0048406151403223956
    samples: 31
  mean_normal_force:
    mean: 7365.508231756521
    stderr: 1516.3914410560074
    samples: 31
  mean_tangential_force:
    mean: 1829.7359124198852
    stderr: 366.3091014606799
    samples: 31
  outside_fraction:
    mean: 0.0009707026951250969
    stderr: 0.00018003920769725244
    samples: 31
  tangential_outside_fraction:
    mean: 0.00045192876295883753
    stderr: 0.00014802899828051958
    samples: 31
  theta_second_moment:
    mean: 1.7659660845936205
    stderr: 0.01524810160145815
    samples: 31
  theta_second_moment_run: 3.7754766929409835
  underflow_fraction:
    mean: 0.0002485057210691346
    stderr: 9.846574250658275e-05
    samples: 31
force_distribution_contact:
  contacts:
    mean: 931.6774193548387
    stderr: 10.13045200994367
    samples: 31
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 31
  fraction_sliding:
    mean: 0.23190994451108896
    stderr: 0.004840615140322395
    samples: 31
  fraction_sticking:
    mean: 0.7680900554889112
    stderr: 0.0048406151403223956
    samples: 31
  mean_normal_force:
    mean: 7364.732204751569
    stderr: 1516.0688987225255
    samples: 31
  mean_tangential_force:
    mean: 1829.7359124198852
    stderr: 366.3091014606799
    samples: 31
  outside_fraction:
    mean: 0.0007221969740559623
    stderr: 0.00018623449156103352
    samples: 31
  tangential_outside_fraction:
    mean: 0.00045192876295883753
    stderr: 0.00014802899828051958
    samples: 31
  theta_second_moment:
    mean: 1.765964642087348
    stderr: 0.015245723102212397
    samples: 31
  theta_second_moment_run: 3.7751801684141664
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 31
force_distribution_within_gap_min:
  contacts:
    mean: 1146.774193548387
    stderr: 7.118328769245838
    samples: 31
  fraction_frictionless:
    mean: 0.18775142127096303
    stderr: 0.006571297698115974
    samples: 31
  fraction_sliding:
    mean: 0.18784303178711567
    stderr: 0.0032375372596241303
    samples: 31
  fraction_sticking:
    mean: 0.6244055469419213
    stderr: 0.008976475352484458
    samples: 31
  mean_normal_force:
    mean: 6162.859709147001
    stderr: 1375.2905264236515
    samples: 31
  mean_tangential_force:
    mean: 1529.8782611336123
    stderr: 332.51659293245075
    samples: 31
  outside_fraction:
    mean: 0.10765999409348523
    stderr: 0.004181613390638922
    samples: 31
  tangential_outside_fraction:
    mean: 0.0018059586305066541
    stderr: 0.00023273140164650508
    samples: 31
  theta_second_moment:
    mean: 2.1783908861216936
    stderr: 0.026673921865423347
    samples: 31
  theta_second_moment_run: 4.646867537849542
  underflow_fraction:
    mean: 0.10554757135491855
    stderr: 0.004179515477048741
    samples: 31
mobilization:
  contacts:
    mean: 931.6774193548387
    stderr: 10.13045200994367
    samples: 31
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 31
  mobilized_fraction:
    mean: 0.23190994451108896
    stderr: 0.004840615140322395
    samples: 31
  sliding_fraction:
    mean: 0.23190994451108896
    stderr: 0.004840615140322395
    samples: 31
  sticking_fraction:
    mean: 0.7680900554889112
    stderr: 0.0048406151403223956
    samples: 31
physics:
  box: 8.7169 x 8.7169 x 8.7169 (Lees-Edwards offset 9.99619e-06)
  contact_stiffness: 44614321.506139874
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 4.46143e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000139667 d_s (1.39667 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 1.20328e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.0025"
  drag_time: 0.000138889 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 2.66723e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 320 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.96257e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.0025"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.20328e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.20328e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.58"
rheology:
  N1:
    mean: -146.8118136251504
    stderr: 66.9004328230008
    samples: 151
  N2:
    mean: -399.5434820113514
    stderr: 100.79765929558512
    samples: 151
  eta_s:
    mean: 1589.0726439969112
    stderr: 215.79738713549725
    samples: 151
  eta_s_contact:
    mean: 1580.6065531903196
    stderr: 215.81083966514504
    samples: 151
  eta_s_kinetic:
    mean: -0.00027048935758231636
    stderr: 2.839848621310546e-05
    samples: 151
  eta_s_lubrication:
    mean: 6.016361295950117
    stderr: 0.16346448612097697
    samples: 151
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 151
  eta_s_stresslet:
    mean: 1.4499999999999964
    stderr: 1.794765173957993e-15
    samples: 151
  max_overlap:
    mean: 0.0008445097633430377
    stderr: 0.00010471980251496916
    samples: 151
  mean_overlap:
    mean: 0.00015122315996854413
    stderr: 2.006155850835939e-05
    samples: 151
  particle_pressure:
    mean: 3808.364091805386
    stderr: 553.3662471751376
    samples: 151
  shear_stress:
    mean: 1589.0726439969112
    stderr: 215.79738713549725
    samples: 151
  stress_contact:
    xx:
      mean: -4038.6655726355048
      stderr: 567.9951535705569
      samples: 151
    xy:
      mean: 1580.6065531903196
      stderr: 215.81083966514504
      samples: 151
    xz:
      mean: -42.7454644831452
      stderr: 32.23730738308579
      samples: 151
    yy:
      mean: -3892.8659146439363
      stderr: 562.1674032407564
      samples: 151
    yz:
      mean: -2.156443485770947
      stderr: 39.82934048050003
      samples: 151
    zz:
      mean: -3493.5102997915656
      stderr: 531.0225802204168
      samples: 151
  stress_kinetic:
    xx:
      mean: -0.001936359061332868
      stderr: 9.642144352371629e-05
      samples: 151
    xy:
      mean: -0.00027048935758231636
      stderr: 2.839848621310546e-05
      samples: 151
    xz:
      mean: 1.3327993744531252e-05
      stderr: 1.496229385450056e-05
      samples: 151
    yy:
      mean: -0.0018898891939503448
      stderr: 9.831580320025592e-05
      samples: 151
    yz:
      mean: 9.443034020548183e-06
      stderr: 1.463613892471093e-05
      samples: 151
    zz:
      mean: -0.001618766321982778
      stderr: 8.687228001466829e-05
      samples: 151
  stress_lubrication:
    xx:
      mean: -0.7522858980371679
      stderr: 0.27186166131110273
      samples: 151
    xy:
      mean: 6.016361295950117
      stderr: 0.16346448612097697
      samples: 151
    xz:
      mean: 0.05952667182560144
      stderr: 0.1520083212692658
      samples: 151
    yy:
      mean: 0.25982326567755626
      stderr: 0.27545886150596244
      samples: 151
    yz:
      mean: -0.05413201470974903
      stderr: 0.13482411015029097
      samples: 151
    zz:
      mean: 0.44741930178861394
      stderr: 0.2549560058186225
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
      mean: 1.4499999999999964
      stderr: 1.794765173957993e-15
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
      mean: -4039.4197948926026
      stderr: 567.9642746589703
      samples: 151
    xy:
      mean: 1589.0726439969112
      stderr: 215.79738713549725
      samples: 151
    xz:
      mean: -42.68592448332585
      stderr: 32.25005518076029
      samples: 151
    yy:
      mean: -3892.607981267453
      stderr: 562.1800200913409
      samples: 151
    yz:
      mean: -2.2105660574466848
      stderr: 39.874058623638845
      samples: 151
    zz:
      mean: -3493.0644992561015
      stderr: 531.025277290642
      samples: 151
run:
  dt: 1.2032809580605736e-06
  events: 151
  final_strain: 4.000001146748784
  output: results-low-stokes/point-0008.h5
  particle_steps_per_second: 1787253.5697608355
  particles: 500
  seed: 1
  status: complete
  steps: 3267391
  wall_seconds: 914.081542564

