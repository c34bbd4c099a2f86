coordination:
  Z:
    mean: 2.3780199335548162
    stderr: 0.01646015567062315
    samples: 301
  Z_frictionless:
    mean: 2.318152823920267
    stderr: 0.01969205385298672
    samples: 301
  Z_s0:
    mean: 2.093123105132255
    stderr: 0.01576198395714188
    samples: 301
  Z_s0_s0:
    mean: 1.3412486611114123
    stderr: 0.021978592019578348
    samples: 301
  Z_s0_s1:
    mean: 0.7518744440208419
    stderr: 0.01687358123803024
    samples: 301
  Z_s1:
    mean: 3.1561709723806204
    stderr: 0.023403841941100866
    samples: 301
  Z_s1_s0:
    mean: 2.0536272127733417
    stderr: 0.04608754278447028
    samples: 301
  Z_s1_s1:
    mean: 1.102543759607279
    stderr: 0.03151600269951451
    samples: 301
  Z_sliding:
    mean: 0.00022591362126245858
    stderr: 7.728117516950827e-05
    samples: 301
  Z_sticking:
    mean: 0.05964119601328895
    stderr: 0.019001767823467016
    samples: 301
  Z_within_gap_min:
    mean: 3.4695946843853833
    stderr: 0.01381413144760558
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 594.5049833887043
    stderr: 4.11503891765579
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.3780199335548162
    stderr: 0.01646015567062315
    samples: 301
  Z_frictionless:
    mean: 2.318152823920267
    stderr: 0.01969205385298672
    samples: 301
  Z_s0:
    mean: 2.093123105132255
    stderr: 0.01576198395714188
    samples: 301
  Z_s0_s0:
    mean: 1.3412486611114123
    stderr: 0.021978592019578348
    samples: 301
  Z_s0_s1:
    mean: 0.7518744440208419
    stderr: 0.01687358123803024
    samples: 301
  Z_s1:
    mean: 3.1561709723806204
    stderr: 0.023403841941100866
    samples: 301
  Z_s1_s0:
    mean: 2.0536272127733417
    stderr: 0.04608754278447028
    samples: 301
  Z_s1_s1:
    mean: 1.102543759607279
    stderr: 0.03151600269951451
    samples: 301
  Z_sliding:
    mean: 0.00022591362126245858
    stderr: 7.728117516950827e-05
    samples: 301
  Z_sticking:
    mean: 0.05964119601328895
    stderr: 0.019001767823467016
    samples: 301
  Z_within_gap_min:
    mean: 3.4695946843853833
    stderr: 0.01381413144760558
    samples: 301
  Z_without_rattlers:
    mean: 2.9313808537247925
    stderr: 0.010309750327191544
    samples: 301
  contacts:
    mean: 594.5049833887043
    stderr: 4.11503891765579
    samples: 301
  rattler_fraction:
    mean: 0.34274418604651136
    stderr: 0.0053599613132829455
    samples: 301
force_distribution:
  contacts:
    mean: 593.7213114754098
    stderr: 5.665883008255827
    samples: 61
  fraction_frictionless:
    mean: 0.9755281327108452
    stderr: 0.0037149746124232846
    samples: 61
  fraction_sliding:
    mean: 5.5016028938431224e-05
    stderr: 3.864491299365559e-05
    samples: 61
  fraction_sticking:
    mean: 0.024416851260216428
    stderr: 0.0036840820111640657
    samples: 61
  mean_normal_force:
    mean: 38.31181736273434
    stderr: 1.316393159132067
    samples: 61
  mean_tangential_force:
    mean: 0.9540015372512088
    stderr: 0.1913855694947706
    samples: 61
  outside_fraction:
    mean: 0.008457668136236019
    stderr: 0.0014358817506324028
    samples: 61
  tangential_outside_fraction:
    mean: 0.02343586384799787
    stderr: 0.0034126713573595434
    samples: 60
  theta_second_moment:
    mean: 2.0800398028805525
    stderr: 0.062249860228669365
    samples: 61
  theta_second_moment_run: 2.206012338459175
  underflow_fraction:
    mean: 0.0019634805013942287
    stderr: 0.00022225108448861724
    samples: 61
force_distribution_contact:
  contacts:
    mean: 593.7213114754098
    stderr: 5.665883008255827
    samples: 61
  fraction_frictionless:
    mean: 0.9755281327108452
    stderr: 0.0037149746124232846
    samples: 61
  fraction_sliding:
    mean: 5.5016028938431224e-05
    stderr: 3.864491299365559e-05
    samples: 61
  fraction_sticking:
    mean: 0.024416851260216428
    stderr: 0.0036840820111640657
    samples: 61
  mean_normal_force:
    mean: 38.275334326641975
    stderr: 1.2958962812939825
    samples: 61
  mean_tangential_force:
    mean: 0.9540015372512088
    stderr: 0.1913855694947706
    samples: 61
  outside_fraction:
    mean: 0.0063531202913230615
    stderr: 0.0010449841862818548
    samples: 61
  tangential_outside_fraction:
    mean: 0.02343586384799787
    stderr: 0.0034126713573595434
    samples: 60
  theta_second_moment:
    mean: 2.0782210947126907
    stderr: 0.06237788052339486
    samples: 61
  theta_second_moment_run: 2.201390890430393
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 867.7049180327868
    stderr: 5.416450414329791
    samples: 61
  fraction_frictionless:
    mean: 0.9833245842317478
    stderr: 0.002448487350958335
    samples: 61
  fraction_sliding:
    mean: 3.732154904183242e-05
    stderr: 2.616951646838011e-05
    samples: 61
  fraction_sticking:
    mean: 0.01663809421921043
    stderr: 0.002428099730686088
    samples: 61
  mean_normal_force:
    mean: 26.172545362903726
    stderr: 0.8606754539226411
    samples: 61
  mean_tangential_force:
    mean: 0.6485211401867436
    stderr: 0.1268671110982627
    samples: 61
  outside_fraction:
    mean: 0.21991079604060096
    stderr: 0.0034315079634125965
    samples: 61
  tangential_outside_fraction:
    mean: 0.01647561129194136
    stderr: 0.002453668100958915
    samples: 60
  theta_second_moment:
    mean: 3.2040786153267167
    stderr: 0.10313895697005625
    samples: 61
  theta_second_moment_run: 3.3713489641283876
  underflow_fraction:
    mean: 0.20598270699999682
    stderr: 0.003025909439287986
    samples: 61
mobilization:
  contacts:
    mean: 593.7213114754098
    stderr: 5.665883008255827
    samples: 61
  frictional_fraction:
    mean: 0.024471867289154858
    stderr: 0.003714974612423278
    samples: 61
  mobilized_fraction:
    mean: 5.5016028938431224e-05
    stderr: 3.864491299365559e-05
    samples: 61
  sliding_fraction:
    mean: 5.5016028938431224e-05
    stderr: 3.864491299365559e-05
    samples: 61
  sticking_fraction:
    mean: 0.024416851260216428
    stderr: 0.0036840820111640657
    samples: 61
physics:
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 6.60709e-05)
  contact_stiffness: 366500.65107348823
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 366501 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 9.48921e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 229 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.31809e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.52"
rheology:
  N1:
    mean: -1.5592169698955127
    stderr: 0.4056559522038324
    samples: 301
  N2:
    mean: -3.6723968745505413
    stderr: 0.686284481358503
    samples: 301
  eta_s:
    mean: 14.598912871623092
    stderr: 0.29788560486710436
    samples: 301
  eta_s_contact:
    mean: 7.6873466022354835
    stderr: 0.29958704020167526
    samples: 301
  eta_s_kinetic:
    mean: 0.0005540667987668741
    stderr: 1.6638303357219955e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.611012202588848
    stderr: 0.03189202815759038
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.300000000000007
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0007887997971564972
    stderr: 0.0001082863434637078
    samples: 301
  mean_overlap:
    mean: 0.0001047666574343135
    stderr: 3.579814898034303e-06
    samples: 301
  particle_pressure:
    mean: 12.062989446390228
    stderr: 0.4214852582306691
    samples: 301
  shear_stress:
    mean: 14.598912871623092
    stderr: 0.29788560486710436
    samples: 301
  stress_contact:
    xx:
      mean: -13.663011305591723
      stderr: 1.1299419440009622
      samples: 301
    xy:
      mean: 7.6873466022354835
      stderr: 0.29958704020167526
      samples: 301
    xz:
      mean: -0.4522910334096215
      stderr: 0.1947228963519442
      samples: 301
    yy:
      mean: -12.958682052320462
      stderr: 0.48428305178836734
      samples: 301
    yz:
      mean: 0.09273914873432308
      stderr: 0.12585374566289817
      samples: 301
    zz:
      mean: -9.515748649602296
      stderr: 0.23347350714349202
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.002505346588488286
      stderr: 8.410719300468335e-05
      samples: 301
    xy:
      mean: 0.0005540667987668741
      stderr: 1.6638303357219955e-05
      samples: 301
    xz:
      mean: -1.0894844043447293e-05
      stderr: 1.7997919411711668e-05
      samples: 301
    yy:
      mean: -0.002664386793327973
      stderr: 7.623151083359287e-05
      samples: 301
    yz:
      mean: -4.056900897281202e-05
      stderr: 3.8461198619950195e-05
      samples: 301
    zz:
      mean: -0.0016777301083097463
      stderr: 5.56809851086139e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6610830656571943
      stderr: 0.07682782620290281
      samples: 301
    xy:
      mean: 4.611012202588848
      stderr: 0.03189202815759038
      samples: 301
    xz:
      mean: -0.007292354569034785
      stderr: 0.0311255672934401
      samples: 301
    yy:
      mean: 0.19396369117189782
      stderr: 0.058757758255363085
      samples: 301
    yz:
      mean: 0.02435176859760616
      stderr: 0.04520110781436208
      samples: 301
    zz:
      mean: 0.42244050631925717
      stderr: 0.0576912227968351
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
      mean: 1.300000000000007
      stderr: 3.9741228851926985e-15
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
      mean: -14.326599717837409
      stderr: 1.122706337177803
      samples: 301
    xy:
      mean: 14.598912871623092
      stderr: 0.29788560486710436
      samples: 301
    xz:
      mean: -0.4595942828226995
      stderr: 0.217567366249854
      samples: 301
    yy:
      mean: -12.767382747941904
      stderr: 0.49427967808655493
      samples: 301
    yz:
      mean: 0.11705034832295645
      stderr: 0.1457696078042002
      samples: 301
    zz:
      mean: -9.094985873391357
      stderr: 0.25617346111740286
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0070.h5
  particle_steps_per_second: 2892656.535593654
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 56.704969284

