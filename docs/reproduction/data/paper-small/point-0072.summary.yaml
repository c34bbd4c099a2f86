coordination:
  Z:
    mean: 3.2862059800664474
    stderr: 0.0297882719594261
    samples: 301
  Z_frictionless:
    mean: 0.41475083056478435
    stderr: 0.030401072402190664
    samples: 301
  Z_s0:
    mean: 2.8461866637619595
    stderr: 0.02846601628369674
    samples: 301
  Z_s0_s0:
    mean: 1.7786431385363908
    stderr: 0.020081425162741258
    samples: 301
  Z_s0_s1:
    mean: 1.0675435252255692
    stderr: 0.011010363102190796
    samples: 301
  Z_s1:
    mean: 4.488049784301084
    stderr: 0.035971808286748584
    samples: 301
  Z_s1_s0:
    mean: 2.9158278375564026
    stderr: 0.030073081308968904
    samples: 301
  Z_s1_s1:
    mean: 1.5722219467446805
    stderr: 0.01737771107331283
    samples: 301
  Z_sliding:
    mean: 0.6686378737541525
    stderr: 0.01582350934706096
    samples: 301
  Z_sticking:
    mean: 2.20281727574751
    stderr: 0.04418901890004031
    samples: 301
  Z_within_gap_min:
    mean: 4.220345514950166
    stderr: 0.017111883761732456
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 821.5514950166113
    stderr: 7.447067989856527
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.2862059800664474
    stderr: 0.0297882719594261
    samples: 301
  Z_frictionless:
    mean: 0.41475083056478435
    stderr: 0.030401072402190664
    samples: 301
  Z_s0:
    mean: 2.8461866637619595
    stderr: 0.02846601628369674
    samples: 301
  Z_s0_s0:
    mean: 1.7786431385363908
    stderr: 0.020081425162741258
    samples: 301
  Z_s0_s1:
    mean: 1.0675435252255692
    stderr: 0.011010363102190796
    samples: 301
  Z_s1:
    mean: 4.488049784301084
    stderr: 0.035971808286748584
    samples: 301
  Z_s1_s0:
    mean: 2.9158278375564026
    stderr: 0.030073081308968904
    samples: 301
  Z_s1_s1:
    mean: 1.5722219467446805
    stderr: 0.01737771107331283
    samples: 301
  Z_sliding:
    mean: 0.6686378737541525
    stderr: 0.01582350934706096
    samples: 301
  Z_sticking:
    mean: 2.20281727574751
    stderr: 0.04418901890004031
    samples: 301
  Z_within_gap_min:
    mean: 4.220345514950166
    stderr: 0.017111883761732456
    samples: 301
  Z_without_rattlers:
    mean: 3.7384107661993102
    stderr: 0.02485590475798471
    samples: 301
  contacts:
    mean: 821.5514950166113
    stderr: 7.447067989856527
    samples: 301
  rattler_fraction:
    mean: 0.16488372093023262
    stderr: 0.004202854250323989
    samples: 301
force_distribution:
  contacts:
    mean: 819.2950819672132
    stderr: 6.425583338580684
    samples: 61
  fraction_frictionless:
    mean: 0.1296789649633891
    stderr: 0.009093142177228413
    samples: 61
  fraction_sliding:
    mean: 0.20572905619243465
    stderr: 0.0033882253691328848
    samples: 61
  fraction_sticking:
    mean: 0.6645919788441762
    stderr: 0.007259579343108619
    samples: 61
  mean_normal_force:
    mean: 938.0986738906267
    stderr: 69.53119669416171
    samples: 61
  mean_tangential_force:
    mean: 247.3061915561474
    stderr: 17.890552788412332
    samples: 61
  outside_fraction:
    mean: 0.0017208423415187703
    stderr: 0.0002436872324425074
    samples: 61
  tangential_outside_fraction:
    mean: 0.0008184064020107235
    stderr: 0.0001903821005152903
    samples: 61
  theta_second_moment:
    mean: 1.8425571509824028
    stderr: 0.017639015266543673
    samples: 61
  theta_second_moment_run: 2.1630975738885474
  underflow_fraction:
    mean: 0.000613307724011786
    stderr: 0.00011685479404778163
    samples: 61
force_distribution_contact:
  contacts:
    mean: 819.2950819672132
    stderr: 6.425583338580684
    samples: 61
  fraction_frictionless:
    mean: 0.1296789649633891
    stderr: 0.009093142177228413
    samples: 61
  fraction_sliding:
    mean: 0.20572905619243465
    stderr: 0.0033882253691328848
    samples: 61
  fraction_sticking:
    mean: 0.6645919788441762
    stderr: 0.007259579343108619
    samples: 61
  mean_normal_force:
    mean: 938.1105371621445
    stderr: 69.51855490176771
    samples: 61
  mean_tangential_force:
    mean: 247.3061915561474
    stderr: 17.890552788412332
    samples: 61
  outside_fraction:
    mean: 0.0011075346175069844
    stderr: 0.0002139164017863693
    samples: 61
  tangential_outside_fraction:
    mean: 0.0008184064020107235
    stderr: 0.0001903821005152903
    samples: 61
  theta_second_moment:
    mean: 1.842329782819658
    stderr: 0.017653757209491024
    samples: 61
  theta_second_moment_run: 2.1628295350836666
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1055.4098360655737
    stderr: 4.370104050092299
    samples: 61
  fraction_frictionless:
    mean: 0.323323919190382
    stderr: 0.010179372614302941
    samples: 61
  fraction_sliding:
    mean: 0.15993299050385953
    stderr: 0.0031179789231640513
    samples: 61
  fraction_sticking:
    mean: 0.5167430903057583
    stderr: 0.007899275939097302
    samples: 61
  mean_normal_force:
    mean: 736.7140936539204
    stderr: 57.717789114408745
    samples: 61
  mean_tangential_force:
    mean: 194.24602291975583
    stderr: 14.872848134449686
    samples: 61
  outside_fraction:
    mean: 0.13954811805616918
    stderr: 0.0033512556308206085
    samples: 61
  tangential_outside_fraction:
    mean: 0.0034314499547930216
    stderr: 0.00045067012717788635
    samples: 61
  theta_second_moment:
    mean: 2.3879304509456087
    stderr: 0.03368258222644932
    samples: 61
  theta_second_moment_run: 2.790511386717141
  underflow_fraction:
    mean: 0.1351436331108259
    stderr: 0.0030572124436107025
    samples: 61
mobilization:
  contacts:
    mean: 819.2950819672132
    stderr: 6.425583338580684
    samples: 61
  frictional_fraction:
    mean: 0.8703210350366108
    stderr: 0.009093142177228416
    samples: 61
  mobilized_fraction:
    mean: 0.20572905619243465
    stderr: 0.0033882253691328848
    samples: 61
  sliding_fraction:
    mean: 0.20572905619243465
    stderr: 0.0033882253691328848
    samples: 61
  sticking_fraction:
    mean: 0.6645919788441762
    stderr: 0.007259579343108619
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 4.04853e-05)
  contact_stiffness: 11627611.198793178
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.16276e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 6 changes over 10 windows of strain 0.1 until strain 1; the last window measured 3.82133e-05 d_s (0.382133 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 397 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.51816e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.56"
rheology:
  N1:
    mean: -22.26136593489584
    stderr: 10.645326277978839
    samples: 301
  N2:
    mean: -72.20846262229352
    stderr: 6.805678472641197
    samples: 301
  eta_s:
    mean: 234.43782995538422
    stderr: 17.44664563668146
    samples: 301
  eta_s_contact:
    mean: 226.6663353996168
    stderr: 17.494024848055417
    samples: 301
  eta_s_kinetic:
    mean: -0.00038900716075027943
    stderr: 0.00020063269134800577
    samples: 301
  eta_s_lubrication:
    mean: 5.371883562928289
    stderr: 0.062127126689560615
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3999999999999937
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.00047160935131647483
    stderr: 3.526614680796899e-05
    samples: 301
  mean_overlap:
    mean: 8.161873292462158e-05
    stderr: 6.695749080344506e-06
    samples: 301
  particle_pressure:
    mean: 451.2357969911725
    stderr: 40.2873671127963
    samples: 301
  shear_stress:
    mean: 234.43782995538422
    stderr: 17.44664563668146
    samples: 301
  stress_contact:
    xx:
      mean: -489.36474271781384
      stderr: 43.925888352940255
      samples: 301
    xy:
      mean: 226.6663353996168
      stderr: 17.494024848055417
      samples: 301
    xz:
      mean: -4.010085469673176
      stderr: 2.6031169680689357
      samples: 301
    yy:
      mean: -468.09497941555475
      stderr: 40.53573316436198
      samples: 301
    yz:
      mean: 2.6334718027274198
      stderr: 3.5141191316402884
      samples: 301
    zz:
      mean: -396.0915044044915
      stderr: 36.832854442105806
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.013929219584730469
      stderr: 0.0006963262440274807
      samples: 301
    xy:
      mean: -0.00038900716075027943
      stderr: 0.00020063269134800577
      samples: 301
    xz:
      mean: 5.2610063092965015e-05
      stderr: 9.537644208832862e-05
      samples: 301
    yy:
      mean: -0.013458167304533883
      stderr: 0.0005276716116118113
      samples: 301
    yz:
      mean: -8.985837551687159e-05
      stderr: 0.00010364734298106688
      samples: 301
    zz:
      mean: -0.01050453761500896
      stderr: 0.00046943548261525915
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7675232178020542
      stderr: 0.10918682534563863
      samples: 301
    xy:
      mean: 5.371883562928289
      stderr: 0.062127126689560615
      samples: 301
    xz:
      mean: 0.03456653749037996
      stderr: 0.0547235679178987
      samples: 301
    yy:
      mean: 0.22360836255445898
      stderr: 0.10519966337393748
      samples: 301
    yz:
      mean: -0.003955264411115925
      stderr: 0.05841163597099682
      samples: 301
    zz:
      mean: 0.4256423440944799
      stderr: 0.10022502564789076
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
      mean: 1.3999999999999937
      stderr: 4.3587154224694115e-15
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
      mean: -490.1461951552012
      stderr: 43.931452260447216
      samples: 301
    xy:
      mean: 234.43782995538422
      stderr: 17.44664563668146
      samples: 301
    xz:
      mean: -3.9754663221196953
      stderr: 2.6107347897477164
      samples: 301
    yy:
      mean: -467.8848292203053
      stderr: 40.52398127151642
      samples: 301
    yz:
      mean: 2.6294266799407833
      stderr: 3.5241026281830865
      samples: 301
    zz:
      mean: -395.67636659801184
      stderr: 36.84907248363222
      samples: 301
run:
  dt: 9.427986042889139e-06
  events: 301
  final_strain: 7.000004590446041
  output: results/point-0072.h5
  particle_steps_per_second: 2628861.9683604278
  particles: 500
  seed: 1
  status: complete
  steps: 722397
  wall_seconds: 137.397286106

