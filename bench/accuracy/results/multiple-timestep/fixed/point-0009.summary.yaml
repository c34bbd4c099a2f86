coordination:
  Z:
    mean: 3.647282392026577
    stderr: 0.014219216720272172
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1727030118185287
    stderr: 0.015416688161664756
    samples: 301
  Z_s0_s0:
    mean: 1.9844235063449691
    stderr: 0.011671268983057287
    samples: 301
  Z_s0_s1:
    mean: 1.1882795054735582
    stderr: 0.015188224754289754
    samples: 301
  Z_s1:
    mean: 4.943521594684386
    stderr: 0.01966681280836183
    samples: 301
  Z_s1_s0:
    mean: 3.245599246293451
    stderr: 0.04148425567216453
    samples: 301
  Z_s1_s1:
    mean: 1.6979223483909347
    stderr: 0.046193713944448135
    samples: 301
  Z_sliding:
    mean: 0.8794551495016617
    stderr: 0.006767943455002868
    samples: 301
  Z_sticking:
    mean: 2.767827242524917
    stderr: 0.019558878548943948
    samples: 301
  Z_within_gap_min:
    mean: 4.568584717607971
    stderr: 0.007535850862398003
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 911.8205980066446
    stderr: 3.554804180068039
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.647282392026577
    stderr: 0.014219216720272172
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1727030118185287
    stderr: 0.015416688161664756
    samples: 301
  Z_s0_s0:
    mean: 1.9844235063449691
    stderr: 0.011671268983057287
    samples: 301
  Z_s0_s1:
    mean: 1.1882795054735582
    stderr: 0.015188224754289754
    samples: 301
  Z_s1:
    mean: 4.943521594684386
    stderr: 0.01966681280836183
    samples: 301
  Z_s1_s0:
    mean: 3.245599246293451
    stderr: 0.04148425567216453
    samples: 301
  Z_s1_s1:
    mean: 1.6979223483909347
    stderr: 0.046193713944448135
    samples: 301
  Z_sliding:
    mean: 0.8794551495016617
    stderr: 0.006767943455002868
    samples: 301
  Z_sticking:
    mean: 2.767827242524917
    stderr: 0.019558878548943948
    samples: 301
  Z_within_gap_min:
    mean: 4.568584717607971
    stderr: 0.007535850862398003
    samples: 301
  Z_without_rattlers:
    mean: 4.053615881841974
    stderr: 0.012504815790889096
    samples: 301
  contacts:
    mean: 911.8205980066446
    stderr: 3.554804180068039
    samples: 301
  rattler_fraction:
    mean: 0.12354152823920266
    stderr: 0.0020125009441884114
    samples: 301
force_distribution:
  contacts:
    mean: 912.344262295082
    stderr: 3.926293963444146
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.23947660076133914
    stderr: 0.0035129224981124527
    samples: 61
  fraction_sticking:
    mean: 0.7605233992386606
    stderr: 0.0035129224981124522
    samples: 61
  mean_normal_force:
    mean: 5645.417342614402
    stderr: 418.5083428458208
    samples: 61
  mean_tangential_force:
    mean: 1412.1859367861116
    stderr: 99.87771805480877
    samples: 61
  outside_fraction:
    mean: 0.0011567722181379198
    stderr: 0.00018213676233068537
    samples: 61
  tangential_outside_fraction:
    mean: 0.00048481668525647705
    stderr: 0.0001321837159826913
    samples: 61
  theta_second_moment:
    mean: 1.77617623654977
    stderr: 0.0100199973762268
    samples: 61
  theta_second_moment_run: 2.329722637178696
  underflow_fraction:
    mean: 0.0003640266370924607
    stderr: 8.079451915235661e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 912.344262295082
    stderr: 3.926293963444146
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.23947660076133914
    stderr: 0.0035129224981124527
    samples: 61
  fraction_sticking:
    mean: 0.7605233992386606
    stderr: 0.0035129224981124522
    samples: 61
  mean_normal_force:
    mean: 5645.0990119119515
    stderr: 418.47388756868054
    samples: 61
  mean_tangential_force:
    mean: 1412.1859367861116
    stderr: 99.87771805480877
    samples: 61
  outside_fraction:
    mean: 0.000792745581045459
    stderr: 0.00015082787884071827
    samples: 61
  tangential_outside_fraction:
    mean: 0.00048481668525647705
    stderr: 0.0001321837159826913
    samples: 61
  theta_second_moment:
    mean: 1.7762176489020558
    stderr: 0.01002016484842228
    samples: 61
  theta_second_moment_run: 2.3296986155704067
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1141
    stderr: 2.974750061943773
    samples: 61
  fraction_frictionless:
    mean: 0.2004231786828647
    stderr: 0.0028424295872009537
    samples: 61
  fraction_sliding:
    mean: 0.19113410031373534
    stderr: 0.0024863200828906997
    samples: 61
  fraction_sticking:
    mean: 0.6084427210034001
    stderr: 0.004432244309898525
    samples: 61
  mean_normal_force:
    mean: 4556.354779683986
    stderr: 347.54289745497465
    samples: 61
  mean_tangential_force:
    mean: 1139.3843354466856
    stderr: 83.04878057594759
    samples: 61
  outside_fraction:
    mean: 0.11511985086882817
    stderr: 0.0022104032263725064
    samples: 61
  tangential_outside_fraction:
    mean: 0.0024847514474499086
    stderr: 0.00023770495207832244
    samples: 61
  theta_second_moment:
    mean: 2.2239788941759024
    stderr: 0.016140783844121643
    samples: 61
  theta_second_moment_run: 2.913618643336232
  underflow_fraction:
    mean: 0.11203819180642395
    stderr: 0.0021045307644681492
    samples: 61
mobilization:
  contacts:
    mean: 912.344262295082
    stderr: 3.926293963444146
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.23947660076133914
    stderr: 0.0035129224981124527
    samples: 61
  sliding_fraction:
    mean: 0.23947660076133914
    stderr: 0.0035129224981124527
    samples: 61
  sticking_fraction:
    mean: 0.7605233992386606
    stderr: 0.0035129224981124522
    samples: 61
physics:
  box: 8.7169 x 8.7169 x 8.7169 (Lees-Edwards offset 3.11369e-05)
  contact_damping: "damping ratio 0.184221, restitution 0.554979 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 4.4e+07
  contact_time: 4.84661e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 551 times so far
  packing: growth from random insertion with FIRE relaxation, seed 2, largest overlap 8.06218e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "4.84661e-06"
  timestep_changes: 0 changes
  timestep_limit: 4.84661e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.58"
rheology:
  N1:
    mean: -12.260979487881604
    stderr: 39.0195025555048
    samples: 301
  N2:
    mean: -471.5100786577872
    stderr: 41.023181299738646
    samples: 301
  eta_s:
    mean: 1328.3122194199486
    stderr: 98.58014801869803
    samples: 301
  eta_s_contact:
    mean: 1319.9780861263475
    stderr: 98.61363984738293
    samples: 301
  eta_s_kinetic:
    mean: -0.003978103635313186
    stderr: 0.00027942092057628383
    samples: 301
  eta_s_lubrication:
    mean: 5.88811139723738
    stderr: 0.1150647401624538
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4499999999999926
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0007441518692144313
    stderr: 5.1027340425308336e-05
    samples: 301
  mean_overlap:
    mean: 0.00012996770324764898
    stderr: 9.346628308113347e-06
    samples: 301
  particle_pressure:
    mean: 3116.514341247836
    stderr: 237.03847445368945
    samples: 301
  shear_stress:
    mean: 1328.3122194199486
    stderr: 98.58014801869803
    samples: 301
  stress_contact:
    xx:
      mean: -3280.910073023919
      stderr: 253.0349575906311
      samples: 301
    xy:
      mean: 1319.9780861263475
      stderr: 98.61363984738293
      samples: 301
    xz:
      mean: 5.578158446094528
      stderr: 24.521453529184058
      samples: 301
    yy:
      mean: -3269.553605720439
      stderr: 245.03380044931006
      samples: 301
    yz:
      mean: -32.75536391018558
      stderr: 51.830409912149825
      samples: 301
    zz:
      mean: -2798.3783550633934
      stderr: 215.42348182193683
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.030246019548722757
      stderr: 0.0014341568130474026
      samples: 301
    xy:
      mean: -0.003978103635313186
      stderr: 0.00027942092057628383
      samples: 301
    xz:
      mean: -0.00027083556000409554
      stderr: 0.0002246080178809151
      samples: 301
    yy:
      mean: -0.028778146883963008
      stderr: 0.0013483845277577852
      samples: 301
    yz:
      mean: 0.00031452674323132905
      stderr: 0.00016951074995381657
      samples: 301
    zz:
      mean: -0.024912501329178743
      stderr: 0.0010786728469864605
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.9180347488856417
      stderr: 0.16449635425342
      samples: 301
    xy:
      mean: 5.88811139723738
      stderr: 0.1150647401624538
      samples: 301
    xz:
      mean: -0.11289237926711314
      stderr: 0.08747006965854182
      samples: 301
    yy:
      mean: -0.014990437146102206
      stderr: 0.17593088760379327
      samples: 301
    yz:
      mean: 0.06360610081620433
      stderr: 0.09345398437601328
      samples: 301
    zz:
      mean: 0.31597191803734
      stderr: 0.1739587603661209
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
      mean: 1.4499999999999926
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
      mean: -3281.858353792354
      stderr: 253.10149295506113
      samples: 301
    xy:
      mean: 1328.3122194199486
      stderr: 98.58014801869803
      samples: 301
    xz:
      mean: 5.464995231267393
      stderr: 24.528527675347366
      samples: 301
    yy:
      mean: -3269.5973743044733
      stderr: 245.0522901788887
      samples: 301
    yz:
      mean: -32.69144328262616
      stderr: 51.909055688374764
      samples: 301
    zz:
      mean: -2798.087295646685
      stderr: 215.47165016668473
      samples: 301
run:
  dt: 4.84660742640475e-06
  events: 301
  final_strain: 7.000003572030645
  output: build/multiple-timestep-fixed/point-0009.h5
  particle_steps_per_second: 2286001.9162010537
  particles: 500
  seed: 2
  status: complete
  steps: 1444310
  wall_seconds: 315.903059784

