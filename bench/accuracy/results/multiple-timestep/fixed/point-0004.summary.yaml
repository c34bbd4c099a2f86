coordination:
  Z:
    mean: 4.55849833887043
    stderr: 0.020441384303756808
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.9939818092696515
    stderr: 0.020306873412340977
    samples: 301
  Z_s0_s0:
    mean: 2.5392407820924765
    stderr: 0.0193459245363169
    samples: 301
  Z_s0_s1:
    mean: 1.4547410271771686
    stderr: 0.012115577416839354
    samples: 301
  Z_s1:
    mean: 6.100386770466604
    stderr: 0.027680066820853236
    samples: 301
  Z_s1_s0:
    mean: 3.9733971339316754
    stderr: 0.03309180100420327
    samples: 301
  Z_s1_s1:
    mean: 2.1269896365349346
    stderr: 0.024500644210311943
    samples: 301
  Z_sliding:
    mean: 4.55841860465116
    stderr: 0.020425974156891697
    samples: 301
  Z_sticking:
    mean: 7.973421926910299e-05
    stderr: 3.227895761193653e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.575760797342196
    stderr: 0.012487925312098953
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 1139.624584717608
    stderr: 5.110346075939205
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 4.55849833887043
    stderr: 0.020441384303756808
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.9939818092696515
    stderr: 0.020306873412340977
    samples: 301
  Z_s0_s0:
    mean: 2.5392407820924765
    stderr: 0.0193459245363169
    samples: 301
  Z_s0_s1:
    mean: 1.4547410271771686
    stderr: 0.012115577416839354
    samples: 301
  Z_s1:
    mean: 6.100386770466604
    stderr: 0.027680066820853236
    samples: 301
  Z_s1_s0:
    mean: 3.9733971339316754
    stderr: 0.03309180100420327
    samples: 301
  Z_s1_s1:
    mean: 2.1269896365349346
    stderr: 0.024500644210311943
    samples: 301
  Z_sliding:
    mean: 4.55841860465116
    stderr: 0.020425974156891697
    samples: 301
  Z_sticking:
    mean: 7.973421926910299e-05
    stderr: 3.227895761193653e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.575760797342196
    stderr: 0.012487925312098953
    samples: 301
  Z_without_rattlers:
    mean: 4.806259302325666
    stderr: 0.017212570563816906
    samples: 301
  contacts:
    mean: 1139.624584717608
    stderr: 5.110346075939205
    samples: 301
  rattler_fraction:
    mean: 0.06615946843853823
    stderr: 0.0016070449308349917
    samples: 301
force_distribution:
  contacts:
    mean: 1139.032786885246
    stderr: 5.978046904626615
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999585510124479
    stderr: 2.352981447107231e-05
    samples: 61
  fraction_sticking:
    mean: 4.1448987552138833e-05
    stderr: 2.3529814471072323e-05
    samples: 61
  mean_normal_force:
    mean: 789.8139531518123
    stderr: 43.91174009752558
    samples: 61
  mean_tangential_force:
    mean: 0.0792146032477443
    stderr: 0.0043892493459664365
    samples: 61
  outside_fraction:
    mean: 0.0014990198212944303
    stderr: 0.00016184396888979647
    samples: 61
  tangential_outside_fraction:
    mean: 0.0002764776132470128
    stderr: 8.246687443527987e-05
    samples: 61
  theta_second_moment:
    mean: 1.6254712428866132
    stderr: 0.009505758111068364
    samples: 61
  theta_second_moment_run: 1.7726003032072408
  underflow_fraction:
    mean: 0.0012225422080474177
    stderr: 0.00013261381413131896
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1139.032786885246
    stderr: 5.978046904626615
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9999585510124479
    stderr: 2.352981447107231e-05
    samples: 61
  fraction_sticking:
    mean: 4.1448987552138833e-05
    stderr: 2.3529814471072323e-05
    samples: 61
  mean_normal_force:
    mean: 792.1706737805455
    stderr: 43.89545977993447
    samples: 61
  mean_tangential_force:
    mean: 0.0792146032477443
    stderr: 0.0043892493459664365
    samples: 61
  outside_fraction:
    mean: 0.0002764776132470128
    stderr: 8.246687443527987e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0002764776132470128
    stderr: 8.246687443527987e-05
    samples: 61
  theta_second_moment:
    mean: 1.6253571349986817
    stderr: 0.00942644187754934
    samples: 61
  theta_second_moment_run: 1.7713326056320908
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1396.2459016393443
    stderr: 4.303170661444715
    samples: 61
  fraction_frictionless:
    mean: 0.18434343964023803
    stderr: 0.0026274003320835315
    samples: 61
  fraction_sliding:
    mean: 0.8156220373376641
    stderr: 0.0026191579548798284
    samples: 61
  fraction_sticking:
    mean: 3.4523022097605715e-05
    stderr: 1.9597591752865725e-05
    samples: 61
  mean_normal_force:
    mean: 648.7683387735201
    stderr: 37.7467204389002
    samples: 61
  mean_tangential_force:
    mean: 0.06489456984218891
    stderr: 0.003763089469896752
    samples: 61
  outside_fraction:
    mean: 0.10662925963279525
    stderr: 0.0019943091879048914
    samples: 61
  tangential_outside_fraction:
    mean: 0.0011670343500982977
    stderr: 0.00016451518302867038
    samples: 61
  theta_second_moment:
    mean: 1.993867374926717
    stderr: 0.01686992946510102
    samples: 61
  theta_second_moment_run: 2.170208513551314
  underflow_fraction:
    mean: 0.10548532019891461
    stderr: 0.0019400097676704157
    samples: 61
mobilization:
  contacts:
    mean: 1139.032786885246
    stderr: 5.978046904626615
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9999585510124479
    stderr: 2.352981447107231e-05
    samples: 61
  sliding_fraction:
    mean: 0.9999585510124479
    stderr: 2.352981447107231e-05
    samples: 61
  sticking_fraction:
    mean: 4.1448987552138833e-05
    stderr: 2.3529814471072323e-05
    samples: 61
physics:
  box: 8.52526 x 8.52526 x 8.52526 (Lees-Edwards offset 6.23086e-05)
  contact_damping: "damping ratio 0.407327, restitution 0.24631 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 9.0e+06
  contact_time: 0.000107163 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact on 2 substeps of 1.06689e-05 (at most 1.07163e-05) per step of 2.13378e-05; drag, lubrication once per step"
  neighbour_list: Verlet list, skin 0.15, built 538 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.70801e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of the terms on the substeps: contact)"
  substeps: 2
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.62"
rheology:
  N1:
    mean: -4.976465831213512
    stderr: 6.73235734003805
    samples: 301
  N2:
    mean: -37.74606525195517
    stderr: 3.6088590794271496
    samples: 301
  eta_s:
    mean: 179.47757144349768
    stderr: 5.713158718745747
    samples: 301
  eta_s_contact:
    mean: 170.00908875182435
    stderr: 5.714643205822376
    samples: 301
  eta_s_kinetic:
    mean: -0.0016178243209800797
    stderr: 0.00031113324412429744
    samples: 301
  eta_s_lubrication:
    mean: 6.92010051599438
    stderr: 0.09530840844420142
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5500000000000076
    stderr: 4.6151104473205536e-15
    samples: 301
  max_overlap:
    mean: 0.0004644879410912833
    stderr: 2.1717658005554655e-05
    samples: 301
  mean_overlap:
    mean: 8.763861553022448e-05
    stderr: 3.1582689451591374e-06
    samples: 301
  particle_pressure:
    mean: 567.3226047400987
    stderr: 22.909476058258143
    samples: 301
  shear_stress:
    mean: 179.47757144349768
    stderr: 5.713158718745747
    samples: 301
  stress_contact:
    xx:
      mean: -582.7643208753104
      stderr: 24.454356714897834
      samples: 301
    xy:
      mean: 170.00908875182435
      stderr: 5.714643205822376
      samples: 301
    xz:
      mean: 1.3595193041824147
      stderr: 2.6987608459136867
      samples: 301
    yy:
      mean: -578.7162787933567
      stderr: 23.21780291555415
      samples: 301
    yz:
      mean: -1.1388499316674892
      stderr: 2.0368207353459007
      samples: 301
    zz:
      mean: -540.9028680050545
      stderr: 21.393882708557545
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.02252732572278414
      stderr: 0.0006762961432779283
      samples: 301
    xy:
      mean: -0.0016178243209800797
      stderr: 0.00031113324412429744
      samples: 301
    xz:
      mean: -0.00014063611083110485
      stderr: 0.00017702060453642915
      samples: 301
    yy:
      mean: -0.022474070674890864
      stderr: 0.000666074507473156
      samples: 301
    yz:
      mean: -0.00016505295038329512
      stderr: 0.0001536088937020844
      samples: 301
    zz:
      mean: -0.019968797324510627
      stderr: 0.0006527146253396738
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.435422177192617
      stderr: 0.1616245565091412
      samples: 301
    xy:
      mean: 6.92010051599438
      stderr: 0.09530840844420142
      samples: 301
    xz:
      mean: 0.06922194890861581
      stderr: 0.09559796471294062
      samples: 301
    yy:
      mean: 0.4929483170191342
      stderr: 0.15105901441421993
      samples: 301
    yz:
      mean: 0.013503731299108873
      stderr: 0.08529697442234385
      samples: 301
    zz:
      mean: 0.423097507322884
      stderr: 0.15150726217682237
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
      mean: 1.5500000000000076
      stderr: 4.6151104473205536e-15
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
      mean: -583.2222703782256
      stderr: 24.50124122243351
      samples: 301
    xy:
      mean: 179.47757144349768
      stderr: 5.713158718745747
      samples: 301
    xz:
      mean: 1.4286006169801966
      stderr: 2.7260745626891967
      samples: 301
    yy:
      mean: -578.2458045470124
      stderr: 23.23354467381519
      samples: 301
    yz:
      mean: -1.1255112533187626
      stderr: 2.058860076563228
      samples: 301
    zz:
      mean: -540.4997392950572
      stderr: 21.442627698456096
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-fixed/point-0004.h5
  particle_steps_per_second: 1444549.284658886
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 113.549604532

