coordination:
  Z:
    mean: 2.9161980198019797
    stderr: 0.019865780656381865
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.4954282313477254
    stderr: 0.0172958811188406
    samples: 101
  Z_s0_s0:
    mean: 1.5560785586755397
    stderr: 0.01498587100710333
    samples: 101
  Z_s0_s1:
    mean: 0.9393496726721857
    stderr: 0.008169126630020734
    samples: 101
  Z_s1:
    mean: 4.065464755430767
    stderr: 0.037476597937000436
    samples: 101
  Z_s1_s0:
    mean: 2.565686419388207
    stderr: 0.022312689153638723
    samples: 101
  Z_s1_s1:
    mean: 1.4997783360425594
    stderr: 0.02837071709333281
    samples: 101
  Z_sliding:
    mean: 0.017782178217821795
    stderr: 0.0008890537811746811
    samples: 101
  Z_sticking:
    mean: 2.898415841584159
    stderr: 0.019560389958816753
    samples: 101
  Z_within_gap_min:
    mean: 3.9627722772277223
    stderr: 0.027009936142280765
    samples: 101
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 101
  contacts:
    mean: 729.049504950495
    stderr: 4.966445164095461
    samples: 101
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 101
coordination_frictional:
  Z:
    mean: 2.9161980198019797
    stderr: 0.019865780656381865
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.4954282313477254
    stderr: 0.0172958811188406
    samples: 101
  Z_s0_s0:
    mean: 1.5560785586755397
    stderr: 0.01498587100710333
    samples: 101
  Z_s0_s1:
    mean: 0.9393496726721857
    stderr: 0.008169126630020734
    samples: 101
  Z_s1:
    mean: 4.065464755430767
    stderr: 0.037476597937000436
    samples: 101
  Z_s1_s0:
    mean: 2.565686419388207
    stderr: 0.022312689153638723
    samples: 101
  Z_s1_s1:
    mean: 1.4997783360425594
    stderr: 0.02837071709333281
    samples: 101
  Z_sliding:
    mean: 0.017782178217821795
    stderr: 0.0008890537811746811
    samples: 101
  Z_sticking:
    mean: 2.898415841584159
    stderr: 0.019560389958816753
    samples: 101
  Z_within_gap_min:
    mean: 3.9627722772277223
    stderr: 0.027009936142280765
    samples: 101
  Z_without_rattlers:
    mean: 3.4885265611196883
    stderr: 0.01780773333644066
    samples: 101
  contacts:
    mean: 729.049504950495
    stderr: 4.966445164095461
    samples: 101
  rattler_fraction:
    mean: 0.20132673267326728
    stderr: 0.007102038139326243
    samples: 101
force_distribution:
  contacts:
    mean: 728.2380952380952
    stderr: 7.558988649140386
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.005342062773596544
    stderr: 0.0004066685001734426
    samples: 21
  fraction_sticking:
    mean: 0.9946579372264036
    stderr: 0.0004066685001734421
    samples: 21
  mean_normal_force:
    mean: 4053.147308605191
    stderr: 754.9470941988245
    samples: 21
  mean_tangential_force:
    mean: 1523.5647847985983
    stderr: 276.47379474009506
    samples: 21
  outside_fraction:
    mean: 0.008481950580854178
    stderr: 0.001126270016852091
    samples: 21
  tangential_outside_fraction:
    mean: 0.0006724376781124551
    stderr: 0.00030603533747228717
    samples: 21
  theta_second_moment:
    mean: 1.7476800239396673
    stderr: 0.02580769189895136
    samples: 21
  theta_second_moment_run: 2.488880946677705
  underflow_fraction:
    mean: 0.007742856574975375
    stderr: 0.0008279863557588996
    samples: 21
force_distribution_contact:
  contacts:
    mean: 728.2380952380952
    stderr: 7.558988649140386
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.005342062773596544
    stderr: 0.0004066685001734426
    samples: 21
  fraction_sticking:
    mean: 0.9946579372264036
    stderr: 0.0004066685001734421
    samples: 21
  mean_normal_force:
    mean: 4053.540197898311
    stderr: 754.9792546972908
    samples: 21
  mean_tangential_force:
    mean: 1523.5647847985983
    stderr: 276.47379474009506
    samples: 21
  outside_fraction:
    mean: 0.007828870413396152
    stderr: 0.0012270255323206774
    samples: 21
  tangential_outside_fraction:
    mean: 0.0006724376781124551
    stderr: 0.00030603533747228717
    samples: 21
  theta_second_moment:
    mean: 1.7468567676002134
    stderr: 0.025785016708146185
    samples: 21
  underflow_fraction:
    mean: 0.007089776407517348
    stderr: 0.0010173842697258843
    samples: 21
force_distribution_within_gap_min:
  contacts:
    mean: 994.6666666666666
    stderr: 3.8187091644349778
    samples: 21
  fraction_frictionless:
    mean: 0.267899097809796
    stderr: 0.005330397373497466
    samples: 21
  fraction_sliding:
    mean: 0.003923125285819405
    stderr: 0.00030770321614616064
    samples: 21
  fraction_sticking:
    mean: 0.7281777769043847
    stderr: 0.005222751977866065
    samples: 21
  mean_normal_force:
    mean: 3019.538871539779
    stderr: 591.893514509516
    samples: 21
  mean_tangential_force:
    mean: 1134.8363250269335
    stderr: 217.133335428792
    samples: 21
  outside_fraction:
    mean: 0.15852421223361762
    stderr: 0.004884459919106779
    samples: 21
  tangential_outside_fraction:
    mean: 0.00401525586436018
    stderr: 0.0007436292835750642
    samples: 21
  theta_second_moment:
    mean: 2.394803242686445
    stderr: 0.051793775898062645
    samples: 21
  theta_second_moment_run: 3.4021361302044535
  underflow_fraction:
    mean: 0.1535336361920208
    stderr: 0.0037016865022640013
    samples: 21
mobilization:
  contacts:
    mean: 728.2380952380952
    stderr: 7.558988649140386
    samples: 21
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 21
  mobilized_fraction:
    mean: 0.005342062773596544
    stderr: 0.0004066685001734426
    samples: 21
  sliding_fraction:
    mean: 0.005342062773596544
    stderr: 0.0004066685001734426
    samples: 21
  sticking_fraction:
    mean: 0.9946579372264036
    stderr: 0.0004066685001734421
    samples: 21
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 1.39784e-05)
  contact_stiffness: 1.0e+08
  contact_time: 3.21488e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  dashpot_time: 5.11663e-06 (dashpot time m_eff/gamma_n = sqrt(m_eff/k_n)/(2 zeta))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.56885e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min + contact dashpot gamma_n) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 263 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.84329e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.28442e-06"
  timestep_changes: 0 changes
  timestep_limit: 2.28442e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min + contact dashpot gamma_n) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min + contact dashpot gamma_n) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: -70.99729191940139
    stderr: 26.75365689842541
    samples: 101
  N2:
    mean: -301.60893624512306
    stderr: 61.1088962359372
    samples: 101
  eta_s:
    mean: 774.9580490173859
    stderr: 117.15754237673802
    samples: 101
  eta_s_contact:
    mean: 768.1013685391744
    stderr: 117.29162619512387
    samples: 101
  eta_s_kinetic:
    mean: -0.007698742017562291
    stderr: 0.001469459522460193
    samples: 101
  eta_s_lubrication:
    mean: 4.489379220229557
    stderr: 0.2352670265771013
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
    mean: 0.00020266869418552472
    stderr: 2.8286150466015942e-05
    samples: 101
  mean_overlap:
    mean: 3.7764560563274035e-05
    stderr: 5.947552787581666e-06
    samples: 101
  particle_pressure:
    mean: 1581.9554401151318
    stderr: 266.45333169851307
    samples: 101
  shear_stress:
    mean: 774.9580490173859
    stderr: 117.15754237673802
    samples: 101
  stress_contact:
    xx:
      mean: -1729.1672715033033
      stderr: 283.5360957505418
      samples: 101
    xy:
      mean: 768.1013685391744
      stderr: 117.29162619512387
      samples: 101
    xz:
      mean: -11.091950168472735
      stderr: 13.027566794567113
      samples: 101
    yy:
      mean: -1659.1912803345474
      stderr: 286.1190865616105
      samples: 101
    yz:
      mean: -13.116308634689801
      stderr: 16.161420009176698
      samples: 101
    zz:
      mean: -1357.6705208520632
      stderr: 230.98168251849205
      samples: 101
  stress_kinetic:
    xx:
      mean: -0.04350813168154425
      stderr: 0.00487935318102848
      samples: 101
    xy:
      mean: -0.007698742017562291
      stderr: 0.001469459522460193
      samples: 101
    xz:
      mean: 0.00024432836255903134
      stderr: 0.00045810605805834395
      samples: 101
    yy:
      mean: -0.043277939302449754
      stderr: 0.004890352787696186
      samples: 101
    yz:
      mean: 0.00044655792394419355
      stderr: 0.0005162034126366961
      samples: 101
    zz:
      mean: -0.04010558937549702
      stderr: 0.004608838171665426
      samples: 101
  stress_lubrication:
    xx:
      mean: -0.61250050812204
      stderr: 0.4225140644158958
      samples: 101
    xy:
      mean: 4.489379220229557
      stderr: 0.2352670265771013
      samples: 101
    xz:
      mean: -0.012895050663148434
      stderr: 0.1843224378496178
      samples: 101
    yy:
      mean: 0.4085700501446267
      stderr: 0.3811622956322795
      samples: 101
    yz:
      mean: -0.03167519622531177
      stderr: 0.1601058739445778
      samples: 101
    zz:
      mean: 0.4935744628560983
      stderr: 0.43525857583236466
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
      mean: -1729.8232801431075
      stderr: 283.5786017497763
      samples: 101
    xy:
      mean: 774.9580490173859
      stderr: 117.15754237673802
      samples: 101
    xz:
      mean: -11.104600890773328
      stderr: 13.092352216960135
      samples: 101
    yy:
      mean: -1658.8259882237057
      stderr: 286.09410226463245
      samples: 101
    yz:
      mean: -13.147537272991167
      stderr: 16.223437301973245
      samples: 101
    zz:
      mean: -1357.217051978582
      stderr: 230.7891551104792
      samples: 101
run:
  dt: 2.2844240250228503e-06
  events: 101
  final_strain: 3.000001575469058
  output: /work/runs/hs-work/inertia/point-0007.h5
  particle_steps_per_second: 2038618.3029855532
  particles: 500
  seed: 1
  status: complete
  steps: 1313242
  wall_seconds: 322.091192372

