coordination:
  Z:
    mean: 5.017169435215948
    stderr: 0.019108591660671633
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.42321587422617
    stderr: 0.01746286105107932
    samples: 301
  Z_s0_s0:
    mean: 2.7835085235008985
    stderr: 0.013944079974210193
    samples: 301
  Z_s0_s1:
    mean: 1.6397073507252682
    stderr: 0.02074521205504338
    samples: 301
  Z_s1:
    mean: 6.639460504785047
    stderr: 0.043060427127201074
    samples: 301
  Z_s1_s0:
    mean: 4.478603659443645
    stderr: 0.05666229561302898
    samples: 301
  Z_s1_s1:
    mean: 2.160856845341397
    stderr: 0.0332230861373128
    samples: 301
  Z_sliding:
    mean: 5.017156146179404
    stderr: 0.01910921374674979
    samples: 301
  Z_sticking:
    mean: 1.3289036544850499e-05
    stderr: 1.328903654485042e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.92013289036545
    stderr: 0.012438135466620289
    samples: 301
  Z_without_rattlers:
    mean: 2.514562681504865
    stderr: 0.2688814287285914
    samples: 301
  contacts:
    mean: 1254.2923588039866
    stderr: 4.7771479151679035
    samples: 301
  rattler_fraction:
    mean: 0.6319800664451826
    stderr: 0.04064339400425193
    samples: 301
coordination_frictional:
  Z:
    mean: 5.017169435215948
    stderr: 0.019108591660671633
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 4.42321587422617
    stderr: 0.01746286105107932
    samples: 301
  Z_s0_s0:
    mean: 2.7835085235008985
    stderr: 0.013944079974210193
    samples: 301
  Z_s0_s1:
    mean: 1.6397073507252682
    stderr: 0.02074521205504338
    samples: 301
  Z_s1:
    mean: 6.639460504785047
    stderr: 0.043060427127201074
    samples: 301
  Z_s1_s0:
    mean: 4.478603659443645
    stderr: 0.05666229561302898
    samples: 301
  Z_s1_s1:
    mean: 2.160856845341397
    stderr: 0.0332230861373128
    samples: 301
  Z_sliding:
    mean: 5.017156146179404
    stderr: 0.01910921374674979
    samples: 301
  Z_sticking:
    mean: 1.3289036544850499e-05
    stderr: 1.328903654485042e-05
    samples: 301
  Z_within_gap_min:
    mean: 5.92013289036545
    stderr: 0.012438135466620289
    samples: 301
  Z_without_rattlers:
    mean: 5.211934577750904
    stderr: 0.018305015230984708
    samples: 301
  contacts:
    mean: 1254.2923588039866
    stderr: 4.7771479151679035
    samples: 301
  rattler_fraction:
    mean: 0.04520930232558144
    stderr: 0.0010781183216203177
    samples: 301
force_distribution:
  contacts:
    mean: 1253.1475409836066
    stderr: 5.880971198366802
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 3151.6845988716414
    stderr: 316.59124132340804
    samples: 61
  mean_tangential_force:
    mean: 0.3151709712308612
    stderr: 0.03165680441562942
    samples: 61
  outside_fraction:
    mean: 0.0003761935245923473
    stderr: 9.072012292582036e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0001432657333743381
    stderr: 5.7271607694274046e-05
    samples: 61
  theta_second_moment:
    mean: 1.5867934025863144
    stderr: 0.007165417480555764
    samples: 61
  theta_second_moment_run: 2.5262396585342586
  underflow_fraction:
    mean: 0.00023292779121800928
    stderr: 6.248728465152568e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1253.1475409836066
    stderr: 5.880971198366802
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 1
    stderr: 0
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 3151.7097123086123
    stderr: 316.56804415629466
    samples: 61
  mean_tangential_force:
    mean: 0.3151709712308612
    stderr: 0.03165680441562942
    samples: 61
  outside_fraction:
    mean: 0.0001432657333743381
    stderr: 5.7271607694274046e-05
    samples: 61
  tangential_outside_fraction:
    mean: 0.0001432657333743381
    stderr: 5.7271607694274046e-05
    samples: 61
  theta_second_moment:
    mean: 1.586744430319644
    stderr: 0.007166706364482408
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1479.2622950819673
    stderr: 3.428988778151455
    samples: 61
  fraction_frictionless:
    mean: 0.15300405173236856
    stderr: 0.0023140750842378243
    samples: 61
  fraction_sliding:
    mean: 0.8469959482676311
    stderr: 0.002314075084237824
    samples: 61
  fraction_sticking:
    mean: 0
    stderr: 0
    samples: 61
  mean_normal_force:
    mean: 2696.9447104942756
    stderr: 281.3581971507009
    samples: 61
  mean_tangential_force:
    mean: 0.26966617628124245
    stderr: 0.028123526051877217
    samples: 61
  outside_fraction:
    mean: 0.09210386644131416
    stderr: 0.001790825637608781
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004906121631340361
    stderr: 0.00012363615000997142
    samples: 61
  theta_second_moment:
    mean: 1.8764193498905626
    stderr: 0.01143095277416725
    samples: 61
  theta_second_moment_run: 2.982790394330367
  underflow_fraction:
    mean: 0.09161325427818012
    stderr: 0.001779765396963566
    samples: 61
mobilization:
  contacts:
    mean: 1253.1475409836066
    stderr: 5.880971198366802
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sliding_fraction:
    mean: 1
    stderr: 0
    samples: 61
  sticking_fraction:
    mean: 0
    stderr: 0
    samples: 61
physics:
  box: 8.47991 x 8.47991 x 8.47991 (Lees-Edwards offset 6.12359e-07)
  contact_stiffness: 297340514.24479127
  contact_stiffness_jammed: 0
  contact_stiffness_response: 0.9784713646973934
  contact_stiffness_rule: "auto: k_n 2.97341e+08 holds the mean overlap at 1e-05 d_s (within 25%), set from 100000 in 5 changes over 10 windows of strain 0.1 until strain 1; the last window measured 6.26851e-06 d_s (0.626851 x the target; k_n was rescaled from it for the rest of the run); overlap ~ k_n^-0.978471 since the first window (hard spheres: k_n^-1)"
  contact_time: 0.00101663 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 920 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 0.00997097 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "8.53514e-06"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 2 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.63"
rheology:
  N1:
    mean: -12.82169756270732
    stderr: 34.42054583460879
    samples: 301
  N2:
    mean: -101.62741277534806
    stderr: 28.193145134185123
    samples: 301
  eta_s:
    mean: 562.2866707104369
    stderr: 46.87392080339784
    samples: 301
  eta_s_contact:
    mean: 550.7496625977258
    stderr: 46.852933790735094
    samples: 301
  eta_s_kinetic:
    mean: -0.006804931590810136
    stderr: 0.0009197900303903055
    samples: 301
  eta_s_lubrication:
    mean: 8.968813044301678
    stderr: 0.14331942924679028
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5749999999999922
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 5.214230107841648e-05
    stderr: 5.479436833687766e-06
    samples: 301
  mean_overlap:
    mean: 1.0454438186404652e-05
    stderr: 1.074813728085719e-06
    samples: 301
  particle_pressure:
    mean: 2523.0381389156255
    stderr: 277.3458668878714
    samples: 301
  shear_stress:
    mean: 562.2866707104369
    stderr: 46.87392080339784
    samples: 301
  stress_contact:
    xx:
      mean: -2564.849307590007
      stderr: 284.25375424011384
      samples: 301
    xy:
      mean: 550.7496625977258
      stderr: 46.852933790735094
      samples: 301
    xz:
      mean: -12.260818714601024
      stderr: 11.363838634336473
      samples: 301
    yy:
      mean: -2552.707744514165
      stderr: 267.4917031760596
      samples: 301
    yz:
      mean: 10.991756492745967
      stderr: 6.926381421786621
      samples: 301
    zz:
      mean: -2451.484096879723
      stderr: 281.08960150548745
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.06390369449408914
      stderr: 0.005062465508901212
      samples: 301
    xy:
      mean: -0.006804931590810136
      stderr: 0.0009197900303903055
      samples: 301
    xz:
      mean: 4.8732596604985196e-05
      stderr: 0.0003396361647727181
      samples: 301
    yy:
      mean: -0.06353724054886323
      stderr: 0.004692645267073037
      samples: 301
    yz:
      mean: -0.00031232103053250497
      stderr: 0.0003735857668975386
      samples: 301
    zz:
      mean: -0.05794656490834887
      stderr: 0.0045946454208302045
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5485302647116906
      stderr: 0.24463927966026017
      samples: 301
    xy:
      mean: 8.968813044301678
      stderr: 0.14331942924679028
      samples: 301
    xz:
      mean: 0.009731462484365136
      stderr: 0.145064289195459
      samples: 301
    yy:
      mean: 0.13123776820863145
      stderr: 0.2298926985046209
      samples: 301
    yz:
      mean: -0.14727925462918823
      stderr: 0.15624075955471867
      samples: 301
    zz:
      mean: 0.5294122334759774
      stderr: 0.23758285345903088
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
      mean: 1.5749999999999922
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
      mean: -2565.4617415492116
      stderr: 284.1639849084359
      samples: 301
    xy:
      mean: 562.2866707104369
      stderr: 46.87392080339784
      samples: 301
    xz:
      mean: -12.251038519520057
      stderr: 11.339971057268388
      samples: 301
    yy:
      mean: -2552.640043986501
      stderr: 267.5192703038525
      samples: 301
    yz:
      mean: 10.844164917086228
      stderr: 6.938818798927924
      samples: 301
    zz:
      mean: -2451.012631211158
      stderr: 281.0868389407527
      samples: 301
run:
  dt: 7.457566400483509e-07
  events: 301
  final_strain: 7.0000000723129245
  output: /work/runs/hs-work/presets/point-0002.h5
  particle_steps_per_second: 1355285.7804296666
  particles: 500
  seed: 1
  status: complete
  steps: 9015307
  wall_seconds: 3325.98007379

