coordination:
  Z:
    mean: 2.744514851485148
    stderr: 0.017312714058064626
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.365876751609587
    stderr: 0.019271009402665688
    samples: 101
  Z_s0_s0:
    mean: 1.4652383271113998
    stderr: 0.025231612557203638
    samples: 101
  Z_s0_s1:
    mean: 0.9006384244981874
    stderr: 0.005660607281508354
    samples: 101
  Z_s1:
    mean: 3.778705482488548
    stderr: 0.050759082200857356
    samples: 101
  Z_s1_s0:
    mean: 2.4599527116890796
    stderr: 0.0154610616793437
    samples: 101
  Z_s1_s1:
    mean: 1.318752770799468
    stderr: 0.045805659588345315
    samples: 101
  Z_sliding:
    mean: 0.030138613861386162
    stderr: 0.0010732600197040367
    samples: 101
  Z_sticking:
    mean: 2.714376237623763
    stderr: 0.016384649080748784
    samples: 101
  Z_within_gap_min:
    mean: 3.4199603960396012
    stderr: 0.014707620014227476
    samples: 101
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 101
  contacts:
    mean: 686.1287128712871
    stderr: 4.328178514516171
    samples: 101
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 101
coordination_frictional:
  Z:
    mean: 2.744514851485148
    stderr: 0.017312714058064626
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.365876751609587
    stderr: 0.019271009402665688
    samples: 101
  Z_s0_s0:
    mean: 1.4652383271113998
    stderr: 0.025231612557203638
    samples: 101
  Z_s0_s1:
    mean: 0.9006384244981874
    stderr: 0.005660607281508354
    samples: 101
  Z_s1:
    mean: 3.778705482488548
    stderr: 0.050759082200857356
    samples: 101
  Z_s1_s0:
    mean: 2.4599527116890796
    stderr: 0.0154610616793437
    samples: 101
  Z_s1_s1:
    mean: 1.318752770799468
    stderr: 0.045805659588345315
    samples: 101
  Z_sliding:
    mean: 0.030138613861386162
    stderr: 0.0010732600197040367
    samples: 101
  Z_sticking:
    mean: 2.714376237623763
    stderr: 0.016384649080748784
    samples: 101
  Z_within_gap_min:
    mean: 3.4199603960396012
    stderr: 0.014707620014227476
    samples: 101
  Z_without_rattlers:
    mean: 3.227702855764587
    stderr: 0.02156768697623706
    samples: 101
  contacts:
    mean: 686.1287128712871
    stderr: 4.328178514516171
    samples: 101
  rattler_fraction:
    mean: 0.21203960396039603
    stderr: 0.004729807903872856
    samples: 101
force_distribution:
  contacts:
    mean: 682.952380952381
    stderr: 3.7711159081555374
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.010216706491162216
    stderr: 0.0008909621966843713
    samples: 21
  fraction_sticking:
    mean: 0.989783293508838
    stderr: 0.0008909621966843725
    samples: 21
  mean_normal_force:
    mean: 329.84251774632423
    stderr: 23.975565854651933
    samples: 21
  mean_tangential_force:
    mean: 145.72812774753416
    stderr: 5.7980550735615894
    samples: 21
  outside_fraction:
    mean: 0.002022372774259746
    stderr: 0.0005946668434466246
    samples: 21
  tangential_outside_fraction:
    mean: 0.0004888107785509582
    stderr: 0.0002543726323958872
    samples: 21
  theta_second_moment:
    mean: 1.7982268737181804
    stderr: 0.02409261614315294
    samples: 21
  theta_second_moment_run: 1.8682020415977953
  underflow_fraction:
    mean: 0.0011105354484918105
    stderr: 0.00029986772543716866
    samples: 21
force_distribution_contact:
  contacts:
    mean: 682.952380952381
    stderr: 3.7711159081555374
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.010216706491162216
    stderr: 0.0008909621966843713
    samples: 21
  fraction_sticking:
    mean: 0.989783293508838
    stderr: 0.0008909621966843725
    samples: 21
  mean_normal_force:
    mean: 329.90691493169567
    stderr: 24.024435182448833
    samples: 21
  mean_tangential_force:
    mean: 145.72812774753416
    stderr: 5.7980550735615894
    samples: 21
  outside_fraction:
    mean: 0.0009118373257679354
    stderr: 0.0003997599346902619
    samples: 21
  tangential_outside_fraction:
    mean: 0.0004888107785509582
    stderr: 0.0002543726323958872
    samples: 21
  theta_second_moment:
    mean: 1.7983469944056583
    stderr: 0.024076572158741354
    samples: 21
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 21
force_distribution_within_gap_min:
  contacts:
    mean: 853.4761904761905
    stderr: 4.393605204369406
    samples: 21
  fraction_frictionless:
    mean: 0.19968065504351215
    stderr: 0.004291391744373787
    samples: 21
  fraction_sliding:
    mean: 0.008184219510015796
    stderr: 0.0007165146866787448
    samples: 21
  fraction_sticking:
    mean: 0.792135125446472
    stderr: 0.004242118835719779
    samples: 21
  mean_normal_force:
    mean: 264.60336767197106
    stderr: 20.480857612279994
    samples: 21
  mean_tangential_force:
    mean: 116.92152715248395
    stderr: 5.036390295777923
    samples: 21
  outside_fraction:
    mean: 0.1240824839885875
    stderr: 0.0035834319818399615
    samples: 21
  tangential_outside_fraction:
    mean: 0.002508616146977958
    stderr: 0.0005455421154041408
    samples: 21
  theta_second_moment:
    mean: 2.2597194905000997
    stderr: 0.03744570023986769
    samples: 21
  theta_second_moment_run: 2.343799971874809
  underflow_fraction:
    mean: 0.12022779428234974
    stderr: 0.0032109825769591144
    samples: 21
mobilization:
  contacts:
    mean: 682.952380952381
    stderr: 3.7711159081555374
    samples: 21
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 21
  mobilized_fraction:
    mean: 0.010216706491162216
    stderr: 0.0008909621966843713
    samples: 21
  sliding_fraction:
    mean: 0.010216706491162216
    stderr: 0.0008909621966843713
    samples: 21
  sticking_fraction:
    mean: 0.989783293508838
    stderr: 0.0008909621966843725
    samples: 21
physics:
  box: 9.159 x 9.159 x 9.159 (Lees-Edwards offset 4.26483e-05)
  contact_stiffness: 1.0e+06
  contact_time: 0.000160744 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.01"
  drag_time: 0.000555556 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 1.06689e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 159 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.11084e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.01"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "5.33446e-06"
  timestep_changes: 0 changes
  timestep_limit: 5.33446e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.5"
rheology:
  N1:
    mean: -1.3450286688904354
    stderr: 5.725546714776369
    samples: 101
  N2:
    mean: -34.614831495127106
    stderr: 3.136981821566948
    samples: 101
  eta_s:
    mean: 82.44769611895619
    stderr: 5.001018253707706
    samples: 101
  eta_s_contact:
    mean: 77.12744435618461
    stderr: 5.0216033866269
    samples: 101
  eta_s_kinetic:
    mean: 5.9792702426838327e-05
    stderr: 2.922457127332694e-05
    samples: 101
  eta_s_lubrication:
    mean: 3.070191970069148
    stderr: 0.08088944931566158
    samples: 101
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 101
  eta_s_stresslet:
    mean: 1.2499999999999998
    stderr: 9.930136612989092e-17
    samples: 101
  max_overlap:
    mean: 0.0018894377232466094
    stderr: 0.00014473225066837008
    samples: 101
  mean_overlap:
    mean: 0.000331779853943611
    stderr: 2.3473370413229468e-05
    samples: 101
  particle_pressure:
    mean: 116.27155386227156
    stderr: 9.182963905889263
    samples: 101
  shear_stress:
    mean: 82.44769611895619
    stderr: 5.001018253707706
    samples: 101
  stress_contact:
    xx:
      mean: -128.1156058039816
      stderr: 12.091121867738877
      samples: 101
    xy:
      mean: 77.12744435618461
      stderr: 5.0216033866269
      samples: 101
    xz:
      mean: 0.3881525225878824
      stderr: 1.6215735487747354
      samples: 101
    yy:
      mean: -127.64376315039831
      stderr: 8.48440514015096
      samples: 101
    yz:
      mean: -1.5483774437730575
      stderr: 2.1095014595361063
      samples: 101
    zz:
      mean: -92.90833593073663
      stderr: 7.465303584818805
      samples: 101
  stress_kinetic:
    xx:
      mean: -0.00256793842542973
      stderr: 0.00022120946544939768
      samples: 101
    xy:
      mean: 5.9792702426838327e-05
      stderr: 2.922457127332694e-05
      samples: 101
    xz:
      mean: 1.7440844545080943e-05
      stderr: 4.3287552744215044e-05
      samples: 101
    yy:
      mean: -0.0024990258036771246
      stderr: 0.00013027757403129354
      samples: 101
    yz:
      mean: -3.606664718509041e-05
      stderr: 6.090874835327457e-05
      samples: 101
    zz:
      mean: -0.001914409081762444
      stderr: 7.99898004076923e-05
      samples: 101
  stress_lubrication:
    xx:
      mean: -0.5883430641672459
      stderr: 0.1548794973957266
      samples: 101
    xy:
      mean: 3.070191970069148
      stderr: 0.08088944931566158
      samples: 101
    xz:
      mean: 6.445834228066412e-05
      stderr: 0.04293033053281344
      samples: 101
    yy:
      mean: 0.2847740385182032
      stderr: 0.09598739604434474
      samples: 101
    yz:
      mean: -0.045102761798060144
      stderr: 0.06632374093784255
      samples: 101
    zz:
      mean: 0.16359369726169565
      stderr: 0.10624285160345859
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
      mean: 1.2499999999999998
      stderr: 9.930136612989092e-17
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
      mean: -128.70651680657423
      stderr: 12.125447068305204
      samples: 101
    xy:
      mean: 82.44769611895619
      stderr: 5.001018253707706
      samples: 101
    xz:
      mean: 0.3882344217747082
      stderr: 1.6661626418744149
      samples: 101
    yy:
      mean: -127.36148813768386
      stderr: 8.53164161077662
      samples: 101
    yz:
      mean: -1.593516272218303
      stderr: 2.0959550920534995
      samples: 101
    zz:
      mean: -92.74665664255673
      stderr: 7.464177210709958
      samples: 101
run:
  dt: 5.334460662734399e-06
  events: 101
  final_strain: 3.0000046564298968
  output: /work/runs/hs-work/inertia/point-0002.h5
  particle_steps_per_second: 1773075.078170046
  particles: 500
  seed: 1
  status: complete
  steps: 562382
  wall_seconds: 158.589449179

