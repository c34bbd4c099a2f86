coordination:
  Z:
    mean: 2.3576345514950137
    stderr: 0.01932625322017946
    samples: 301
  Z_frictionless:
    mean: 2.357634551495014
    stderr: 0.019326253220179435
    samples: 301
  Z_s0:
    mean: 2.0629504565837014
    stderr: 0.01574428173200168
    samples: 301
  Z_s0_s0:
    mean: 1.3261804912586466
    stderr: 0.012868813713195683
    samples: 301
  Z_s0_s1:
    mean: 0.7367699653250551
    stderr: 0.012616312529798475
    samples: 301
  Z_s1:
    mean: 3.1625179749095045
    stderr: 0.03341339954030532
    samples: 301
  Z_s1_s0:
    mean: 2.0123716963355998
    stderr: 0.03445948049183768
    samples: 301
  Z_s1_s1:
    mean: 1.1501462785739076
    stderr: 0.017867108063909107
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.4632956810631237
    stderr: 0.01978864507270434
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 589.4086378737542
    stderr: 4.831563305044859
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.3576345514950137
    stderr: 0.01932625322017946
    samples: 301
  Z_frictionless:
    mean: 2.357634551495014
    stderr: 0.019326253220179435
    samples: 301
  Z_s0:
    mean: 2.0629504565837014
    stderr: 0.01574428173200168
    samples: 301
  Z_s0_s0:
    mean: 1.3261804912586466
    stderr: 0.012868813713195683
    samples: 301
  Z_s0_s1:
    mean: 0.7367699653250551
    stderr: 0.012616312529798475
    samples: 301
  Z_s1:
    mean: 3.1625179749095045
    stderr: 0.03341339954030532
    samples: 301
  Z_s1_s0:
    mean: 2.0123716963355998
    stderr: 0.03445948049183768
    samples: 301
  Z_s1_s1:
    mean: 1.1501462785739076
    stderr: 0.017867108063909107
    samples: 301
  Z_sliding:
    mean: 0
    stderr: 0
    samples: 301
  Z_sticking:
    mean: 0
    stderr: 0
    samples: 301
  Z_within_gap_min:
    mean: 3.4632956810631237
    stderr: 0.01978864507270434
    samples: 301
  Z_without_rattlers:
    mean: 2.924638334754508
    stderr: 0.015744078867012953
    samples: 301
  contacts:
    mean: 589.4086378737542
    stderr: 4.831563305044859
    samples: 301
  rattler_fraction:
    mean: 0.35516943521594696
    stderr: 0.0064668918526267685
    samples: 301
force_distribution:
  contacts:
    mean: 589.655737704918
    stderr: 7.4436398077801424
    samples: 61
  fraction_frictionless:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 34.101702121029035
    stderr: 0.5882371426301151
    samples: 61
  mean_tangential_force:
    mean: 0
    stderr: 0
    samples: 61
  outside_fraction:
    mean: 0.0036385004349375806
    stderr: 0.0004050505578609871
    samples: 61
  theta_second_moment:
    mean: 1.8629234077933654
    stderr: 0.01460072599081323
    samples: 61
  theta_second_moment_run: 1.8847194457212835
  underflow_fraction:
    mean: 0.0018894556476445306
    stderr: 0.00024824488284296405
    samples: 61
force_distribution_contact:
  contacts:
    mean: 589.655737704918
    stderr: 7.4436398077801424
    samples: 61
  fraction_frictionless:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 34.092185565801636
    stderr: 0.5862954245376197
    samples: 61
  mean_tangential_force:
    mean: 0
    stderr: 0
    samples: 61
  outside_fraction:
    mean: 0.0016939407784764082
    stderr: 0.00026641387617986245
    samples: 61
  theta_second_moment:
    mean: 1.8600305767334153
    stderr: 0.01496182508499662
    samples: 61
  theta_second_moment_run: 1.8818360438479886
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 864.1639344262295
    stderr: 7.5640191627050335
    samples: 61
  fraction_frictionless:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 23.275785005423643
    stderr: 0.49599237566220344
    samples: 61
  mean_tangential_force:
    mean: 0
    stderr: 0
    samples: 61
  outside_fraction:
    mean: 0.21712048132065898
    stderr: 0.0035892449549922703
    samples: 61
  theta_second_moment:
    mean: 2.9064575956336536
    stderr: 0.03621583726618955
    samples: 61
  theta_second_moment_run: 2.9241467806225243
  underflow_fraction:
    mean: 0.20731825157188247
    stderr: 0.003205004892312734
    samples: 61
mobilization:
  contacts:
    mean: 589.655737704918
    stderr: 7.4436398077801424
    samples: 61
  frictional_fraction:
    mean: 0
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0
    stderr: 0
    samples: 61
  sliding_fraction:
    mean: 0
    stderr: 0
    samples: 61
  sticking_fraction:
    mean: 0
    stderr: 0
    samples: 61
physics:
  box: 9.04004 x 9.04004 x 9.04004 (Lees-Edwards offset 6.60709e-05)
  contact_stiffness: 358755.8274789375
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 358756 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.48951e-05 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 217 times so far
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
    mean: -1.4896962762826502
    stderr: 0.21818667424617924
    samples: 301
  N2:
    mean: -2.8527827224806375
    stderr: 0.20610026823868235
    samples: 301
  eta_s:
    mean: 13.632602635078246
    stderr: 0.33280740042281076
    samples: 301
  eta_s_contact:
    mean: 6.687384762130949
    stderr: 0.3163486268084514
    samples: 301
  eta_s_kinetic:
    mean: 0.0005181081194039855
    stderr: 1.559550124059399e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.6446997648279
    stderr: 0.034986768337375906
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
    mean: 0.0005911888127820215
    stderr: 2.9345153681550048e-05
    samples: 301
  mean_overlap:
    mean: 9.504946924249105e-05
    stderr: 3.3686464962488773e-06
    samples: 301
  particle_pressure:
    mean: 10.685484993590995
    stderr: 0.3945305537384719
    samples: 301
  shear_stress:
    mean: 13.632602635078246
    stderr: 0.33280740042281076
    samples: 301
  stress_contact:
    xx:
      mean: -11.980298373017972
      stderr: 0.5205811618782138
      samples: 301
    xy:
      mean: 6.687384762130949
      stderr: 0.3163486268084514
      samples: 301
    xz:
      mean: -0.13065352082819895
      stderr: 0.1994159691711495
      samples: 301
    yy:
      mean: -11.332048233466306
      stderr: 0.5316657337612246
      samples: 301
    yz:
      mean: -0.20441938732095719
      stderr: 0.09509436491980847
      samples: 301
    zz:
      mean: -8.70577811432643
      stderr: 0.3090212734349684
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.002261498783898718
      stderr: 8.85535727673772e-05
      samples: 301
    xy:
      mean: 0.0005181081194039855
      stderr: 1.559550124059399e-05
      samples: 301
    xz:
      mean: -2.6498277870275037e-05
      stderr: 3.238240483528513e-05
      samples: 301
    yy:
      mean: -0.002481893203726361
      stderr: 8.20319756665428e-05
      samples: 301
    yz:
      mean: -1.4785528912086949e-05
      stderr: 1.8238796566093208e-05
      samples: 301
    zz:
      mean: -0.0015656398139309495
      stderr: 5.7383853959419016e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6469835468044259
      stderr: 0.06169026692688834
      samples: 301
    xy:
      mean: 4.6446997648279
      stderr: 0.034986768337375906
      samples: 301
    xz:
      mean: 0.004511470983758835
      stderr: 0.03330235820890812
      samples: 301
    yy:
      mean: 0.19468298434637657
      stderr: 0.05011900901164751
      samples: 301
    yz:
      mean: 0.00965131763857307
      stderr: 0.04825167783370073
      samples: 301
    zz:
      mean: 0.42027933429734987
      stderr: 0.05510003465758003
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
      mean: -12.629543418606298
      stderr: 0.45629039884718586
      samples: 301
    xy:
      mean: 13.632602635078246
      stderr: 0.33280740042281076
      samples: 301
    xz:
      mean: -0.12616854812231038
      stderr: 0.22284534986987958
      samples: 301
    yy:
      mean: -11.13984714232366
      stderr: 0.5662270979265469
      samples: 301
    yz:
      mean: -0.194782855211296
      stderr: 0.12898666537827413
      samples: 301
    zz:
      mean: -8.287064419843016
      stderr: 0.33248698441071106
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0061.h5
  particle_steps_per_second: 1552008.959912778
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 105.687534181

