coordination:
  Z:
    mean: 3.0560265780730904
    stderr: 0.018517716801923368
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.649719514187681
    stderr: 0.01607674315735816
    samples: 301
  Z_s0_s0:
    mean: 1.663798268068188
    stderr: 0.011737748302296762
    samples: 301
  Z_s0_s1:
    mean: 0.9859212461194917
    stderr: 0.008019454055035598
    samples: 301
  Z_s1:
    mean: 4.165790648088463
    stderr: 0.031949078844397134
    samples: 301
  Z_s1_s0:
    mean: 2.6928893737293595
    stderr: 0.021903881971216663
    samples: 301
  Z_s1_s1:
    mean: 1.472901274359102
    stderr: 0.022582395699095075
    samples: 301
  Z_sliding:
    mean: 1.0477607973421939
    stderr: 0.008033861419914986
    samples: 301
  Z_sticking:
    mean: 2.008265780730897
    stderr: 0.016249262717331896
    samples: 301
  Z_within_gap_min:
    mean: 3.9248372093023276
    stderr: 0.013148023669719748
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 764.0066445182724
    stderr: 4.629429200480838
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.0560265780730904
    stderr: 0.018517716801923368
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.649719514187681
    stderr: 0.01607674315735816
    samples: 301
  Z_s0_s0:
    mean: 1.663798268068188
    stderr: 0.011737748302296762
    samples: 301
  Z_s0_s1:
    mean: 0.9859212461194917
    stderr: 0.008019454055035598
    samples: 301
  Z_s1:
    mean: 4.165790648088463
    stderr: 0.031949078844397134
    samples: 301
  Z_s1_s0:
    mean: 2.6928893737293595
    stderr: 0.021903881971216663
    samples: 301
  Z_s1_s1:
    mean: 1.472901274359102
    stderr: 0.022582395699095075
    samples: 301
  Z_sliding:
    mean: 1.0477607973421939
    stderr: 0.008033861419914986
    samples: 301
  Z_sticking:
    mean: 2.008265780730897
    stderr: 0.016249262717331896
    samples: 301
  Z_within_gap_min:
    mean: 3.9248372093023276
    stderr: 0.013148023669719748
    samples: 301
  Z_without_rattlers:
    mean: 3.5133737999842207
    stderr: 0.014948966163516398
    samples: 301
  contacts:
    mean: 764.0066445182724
    stderr: 4.629429200480838
    samples: 301
  rattler_fraction:
    mean: 0.18364784053156155
    stderr: 0.0036879325178364535
    samples: 301
force_distribution:
  contacts:
    mean: 762.1475409836065
    stderr: 5.773050853908187
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.3439230270518748
    stderr: 0.0033468076016682597
    samples: 61
  fraction_sticking:
    mean: 0.6560769729481253
    stderr: 0.0033468076016682593
    samples: 61
  mean_normal_force:
    mean: 367.25904782972395
    stderr: 11.454957716122703
    samples: 61
  mean_tangential_force:
    mean: 101.9996118721398
    stderr: 4.395858623702504
    samples: 61
  outside_fraction:
    mean: 0.0021285558800479567
    stderr: 0.0003230465435131043
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007396017129814497
    stderr: 0.00017770517270457051
    samples: 61
  theta_second_moment:
    mean: 1.8856953205796612
    stderr: 0.014649126705655201
    samples: 61
  theta_second_moment_run: 1.97665511584024
  underflow_fraction:
    mean: 0.0004990252398875168
    stderr: 8.928748165695377e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 762.1475409836065
    stderr: 5.773050853908187
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.3439230270518748
    stderr: 0.0033468076016682597
    samples: 61
  fraction_sticking:
    mean: 0.6560769729481253
    stderr: 0.0033468076016682593
    samples: 61
  mean_normal_force:
    mean: 367.1615963409333
    stderr: 11.448822532389991
    samples: 61
  mean_tangential_force:
    mean: 101.9996118721398
    stderr: 4.395858623702504
    samples: 61
  outside_fraction:
    mean: 0.0016295306401604395
    stderr: 0.0003232113653104833
    samples: 61
  tangential_outside_fraction:
    mean: 0.0007396017129814497
    stderr: 0.00017770517270457051
    samples: 61
  theta_second_moment:
    mean: 1.8857725941779417
    stderr: 0.014649341803634712
    samples: 61
  theta_second_moment_run: 1.9766754181100092
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 981.7049180327868
    stderr: 3.788484386224144
    samples: 61
  fraction_frictionless:
    mean: 0.22375395847958598
    stderr: 0.0038645252074321792
    samples: 61
  fraction_sliding:
    mean: 0.26678241585774143
    stderr: 0.002467452598798535
    samples: 61
  fraction_sticking:
    mean: 0.5094636256626726
    stderr: 0.004264461617963217
    samples: 61
  mean_normal_force:
    mean: 286.00427801665813
    stderr: 13.902388394721555
    samples: 61
  mean_tangential_force:
    mean: 79.48353896130932
    stderr: 3.74003467794612
    samples: 61
  outside_fraction:
    mean: 0.14459574373359568
    stderr: 0.002577084799484492
    samples: 61
  tangential_outside_fraction:
    mean: 0.003828934924557869
    stderr: 0.00041855744276073423
    samples: 61
  theta_second_moment:
    mean: 2.445735611605668
    stderr: 0.02806732928708763
    samples: 61
  theta_second_moment_run: 2.5572568508410494
  underflow_fraction:
    mean: 0.13973556170110954
    stderr: 0.0022769903033187616
    samples: 61
mobilization:
  contacts:
    mean: 762.1475409836065
    stderr: 5.773050853908187
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.3439230270518748
    stderr: 0.0033468076016682597
    samples: 61
  sliding_fraction:
    mean: 0.3439230270518748
    stderr: 0.0033468076016682597
    samples: 61
  sticking_fraction:
    mean: 0.6560769729481253
    stderr: 0.0033468076016682593
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 0.000105466)
  contact_stiffness: 3398473.1272179154
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 3.39847e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000110046 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 336 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.64998e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.54"
rheology:
  N1:
    mean: -7.336942500023088
    stderr: 3.196389716390718
    samples: 301
  N2:
    mean: -36.74868099671669
    stderr: 2.707905905150408
    samples: 301
  eta_s:
    mean: 100.01682587862308
    stderr: 3.269742226341835
    samples: 301
  eta_s_contact:
    mean: 93.04083016304992
    stderr: 3.275804575834027
    samples: 301
  eta_s_kinetic:
    mean: 0.000426625033157446
    stderr: 0.00010057241470024964
    samples: 301
  eta_s_lubrication:
    mean: 4.625569090540054
    stderr: 0.04988244257945232
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3500000000000059
    stderr: 3.589530347915986e-15
    samples: 301
  max_overlap:
    mean: 0.000664044656041012
    stderr: 2.3067826610932394e-05
    samples: 301
  mean_overlap:
    mean: 0.00010950867829501797
    stderr: 3.508540119311592e-06
    samples: 301
  particle_pressure:
    mean: 157.15561882221914
    stderr: 5.676659835906105
    samples: 301
  shear_stress:
    mean: 100.01682587862308
    stderr: 3.269742226341835
    samples: 301
  stress_contact:
    xx:
      mean: -173.60124961110694
      stderr: 6.275947611481077
      samples: 301
    xy:
      mean: 93.04083016304992
      stderr: 3.275804575834027
      samples: 301
    xz:
      mean: 2.6046284208449455
      stderr: 0.9379671471703181
      samples: 301
    yy:
      mean: -167.26459007221013
      stderr: 6.911518231353104
      samples: 301
    yz:
      mean: -2.775350780499242
      stderr: 1.3454589202259524
      samples: 301
    zz:
      mean: -130.59616987476855
      stderr: 4.957595651502923
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.00874454967850207
      stderr: 0.00020670765469883495
      samples: 301
    xy:
      mean: 0.000426625033157446
      stderr: 0.00010057241470024964
      samples: 301
    xz:
      mean: -5.1765506382467875e-05
      stderr: 9.034491524942941e-05
      samples: 301
    yy:
      mean: -0.009300443645877265
      stderr: 0.00031708328839684033
      samples: 301
    yz:
      mean: -2.6716661895434827e-05
      stderr: 0.0001475114099880109
      samples: 301
    zz:
      mean: -0.006614204770505023
      stderr: 0.0002594744289707619
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6864799936879586
      stderr: 0.07250020465477276
      samples: 301
    xy:
      mean: 4.625569090540054
      stderr: 0.04988244257945232
      samples: 301
    xz:
      mean: 0.016721145949931585
      stderr: 0.04927573787464332
      samples: 301
    yy:
      mean: 0.31435886140587743
      stderr: 0.10382085387235994
      samples: 301
    yz:
      mean: -0.0053915234135956565
      stderr: 0.047741090137421956
      samples: 301
    zz:
      mean: 0.39193342180559115
      stderr: 0.07319180551131799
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
      mean: 1.3500000000000059
      stderr: 3.589530347915986e-15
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
      mean: -174.2964741544731
      stderr: 6.293903980665992
      samples: 301
    xy:
      mean: 100.01682587862308
      stderr: 3.269742226341835
      samples: 301
    xz:
      mean: 2.6212978012884944
      stderr: 0.8423491249461147
      samples: 301
    yy:
      mean: -166.95953165445027
      stderr: 6.917489699831369
      samples: 301
    yz:
      mean: -2.7807690205747333
      stderr: 1.36091651631718
      samples: 301
    zz:
      mean: -130.21085065773346
      stderr: 4.9604243036351034
      samples: 301
run:
  dt: 1.7439027462681286e-05
  events: 301
  final_strain: 7.000011814202252
  output: results/point-0028.h5
  particle_steps_per_second: 2884176.2407454946
  particles: 500
  seed: 1
  status: complete
  steps: 394459
  wall_seconds: 68.383303771

