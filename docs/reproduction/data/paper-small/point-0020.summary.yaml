coordination:
  Z:
    mean: 3.3489700996677723
    stderr: 0.02687271160129781
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.9480692772724812
    stderr: 0.02633363740262413
    samples: 301
  Z_s0_s0:
    mean: 1.873318446707695
    stderr: 0.021154092574880705
    samples: 301
  Z_s0_s1:
    mean: 1.074750830564785
    stderr: 0.018580838017976865
    samples: 301
  Z_s1:
    mean: 4.443967868299701
    stderr: 0.035957840517983355
    samples: 301
  Z_s1_s0:
    mean: 2.9355134625873927
    stderr: 0.05075064712372874
    samples: 301
  Z_s1_s1:
    mean: 1.5084544057123024
    stderr: 0.018496618797775432
    samples: 301
  Z_sliding:
    mean: 2.3873621262458453
    stderr: 0.012441573615142287
    samples: 301
  Z_sticking:
    mean: 0.9616079734219256
    stderr: 0.02000079395109768
    samples: 301
  Z_within_gap_min:
    mean: 4.277328903654481
    stderr: 0.020505527014121314
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 837.2425249169435
    stderr: 6.71817790032445
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.3489700996677723
    stderr: 0.02687271160129781
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.9480692772724812
    stderr: 0.02633363740262413
    samples: 301
  Z_s0_s0:
    mean: 1.873318446707695
    stderr: 0.021154092574880705
    samples: 301
  Z_s0_s1:
    mean: 1.074750830564785
    stderr: 0.018580838017976865
    samples: 301
  Z_s1:
    mean: 4.443967868299701
    stderr: 0.035957840517983355
    samples: 301
  Z_s1_s0:
    mean: 2.9355134625873927
    stderr: 0.05075064712372874
    samples: 301
  Z_s1_s1:
    mean: 1.5084544057123024
    stderr: 0.018496618797775432
    samples: 301
  Z_sliding:
    mean: 2.3873621262458453
    stderr: 0.012441573615142287
    samples: 301
  Z_sticking:
    mean: 0.9616079734219256
    stderr: 0.02000079395109768
    samples: 301
  Z_within_gap_min:
    mean: 4.277328903654481
    stderr: 0.020505527014121314
    samples: 301
  Z_without_rattlers:
    mean: 3.715148011421354
    stderr: 0.02178647093907078
    samples: 301
  contacts:
    mean: 837.2425249169435
    stderr: 6.71817790032445
    samples: 301
  rattler_fraction:
    mean: 0.14539534883720934
    stderr: 0.004019727746299359
    samples: 301
force_distribution:
  contacts:
    mean: 838.3770491803278
    stderr: 7.254051571714306
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.7136980048224358
    stderr: 0.004134475590315336
    samples: 61
  fraction_sticking:
    mean: 0.2863019951775637
    stderr: 0.004134475590315332
    samples: 61
  mean_normal_force:
    mean: 184.6708004028617
    stderr: 7.0019358805075
    samples: 61
  mean_tangential_force:
    mean: 29.705542594533334
    stderr: 1.0603344815523306
    samples: 61
  outside_fraction:
    mean: 0.003102008422987038
    stderr: 0.0003281540247138963
    samples: 61
  tangential_outside_fraction:
    mean: 0.0014692519509197134
    stderr: 0.00023296025495671922
    samples: 61
  theta_second_moment:
    mean: 1.9443980552365485
    stderr: 0.02045361910942459
    samples: 61
  theta_second_moment_run: 2.0302343079018956
  underflow_fraction:
    mean: 0.000910131413609445
    stderr: 0.00015062391121193716
    samples: 61
force_distribution_contact:
  contacts:
    mean: 838.3770491803278
    stderr: 7.254051571714306
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.7136980048224358
    stderr: 0.004134475590315336
    samples: 61
  fraction_sticking:
    mean: 0.2863019951775637
    stderr: 0.004134475590315332
    samples: 61
  mean_normal_force:
    mean: 184.57852339769343
    stderr: 6.989469181689836
    samples: 61
  mean_tangential_force:
    mean: 29.705542594533334
    stderr: 1.0603344815523306
    samples: 61
  outside_fraction:
    mean: 0.002152245218597138
    stderr: 0.0003113211178468776
    samples: 61
  tangential_outside_fraction:
    mean: 0.0014692519509197134
    stderr: 0.00023296025495671922
    samples: 61
  theta_second_moment:
    mean: 1.9435431476569427
    stderr: 0.020220882658340465
    samples: 61
  theta_second_moment_run: 2.028968229563852
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1069.7704918032787
    stderr: 5.229603397548683
    samples: 61
  fraction_frictionless:
    mean: 0.21654364617623292
    stderr: 0.003916214722369946
    samples: 61
  fraction_sliding:
    mean: 0.5588457165157106
    stderr: 0.002586479080897518
    samples: 61
  fraction_sticking:
    mean: 0.22461063730805628
    stderr: 0.004040174643083902
    samples: 61
  mean_normal_force:
    mean: 145.19146224337277
    stderr: 6.164806103078429
    samples: 61
  mean_tangential_force:
    mean: 23.371944509039597
    stderr: 0.9308320685538801
    samples: 61
  outside_fraction:
    mean: 0.14965352567841397
    stderr: 0.0035804084566199057
    samples: 61
  tangential_outside_fraction:
    mean: 0.00537677805868482
    stderr: 0.0005297659364213058
    samples: 61
  theta_second_moment:
    mean: 2.5132661101481193
    stderr: 0.03544535789001043
    samples: 61
  theta_second_moment_run: 2.613443174257568
  underflow_fraction:
    mean: 0.1427572288335975
    stderr: 0.003200314550113413
    samples: 61
mobilization:
  contacts:
    mean: 838.3770491803278
    stderr: 7.254051571714306
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.7136980048224358
    stderr: 0.004134475590315336
    samples: 61
  sliding_fraction:
    mean: 0.7136980048224358
    stderr: 0.004134475590315336
    samples: 61
  sticking_fraction:
    mean: 0.2863019951775637
    stderr: 0.004134475590315332
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 6.44588e-05)
  contact_stiffness: 1393563.348121014
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.39356e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000118587 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 302 times so far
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
    mean: -4.561847381121463
    stderr: 1.8157762687829178
    samples: 301
  N2:
    mean: -18.780483370476894
    stderr: 1.7156039762333286
    samples: 301
  eta_s:
    mean: 60.69075992639678
    stderr: 2.561465788848904
    samples: 301
  eta_s_contact:
    mean: 52.46650368489221
    stderr: 2.577095793015437
    samples: 301
  eta_s_kinetic:
    mean: 0.0009215599666329339
    stderr: 6.575009616925424e-05
    samples: 301
  eta_s_lubrication:
    mean: 5.823334681537925
    stderr: 0.0488631136465428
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
    mean: 0.000867374208749546
    stderr: 3.878357876576819e-05
    samples: 301
  mean_overlap:
    mean: 0.00013480410122461913
    stderr: 6.407888156754133e-06
    samples: 301
  particle_pressure:
    mean: 90.11508843342133
    stderr: 4.982122953128114
    samples: 301
  shear_stress:
    mean: 60.69075992639678
    stderr: 2.561465788848904
    samples: 301
  stress_contact:
    xx:
      mean: -98.58477403353663
      stderr: 5.117498883150672
      samples: 301
    xy:
      mean: 52.46650368489221
      stderr: 2.577095793015437
      samples: 301
    xz:
      mean: -0.32048109687137977
      stderr: 0.5679156983647673
      samples: 301
    yy:
      mean: -95.1200151791526
      stderr: 5.547610627579677
      samples: 301
    yz:
      mean: 0.050633590345299524
      stderr: 0.4646862086877074
      samples: 301
    zz:
      mean: -76.57672380285815
      stderr: 4.385792229466218
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.006543751492912448
      stderr: 0.0002818441203302528
      samples: 301
    xy:
      mean: 0.0009215599666329339
      stderr: 6.575009616925424e-05
      samples: 301
    xz:
      mean: -2.4604252408058577e-06
      stderr: 6.571385993746847e-05
      samples: 301
    yy:
      mean: -0.0064211242337376215
      stderr: 0.00019341429306668685
      samples: 301
    yz:
      mean: -5.007889789452947e-05
      stderr: 5.869748747550953e-05
      samples: 301
    zz:
      mean: -0.004501105551973314
      stderr: 0.00015121911731360424
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.8251633592984368
      stderr: 0.0808681582405329
      samples: 301
    xy:
      mean: 5.823334681537925
      stderr: 0.0488631136465428
      samples: 301
    xz:
      mean: -0.00771891786084092
      stderr: 0.04716370019725228
      samples: 301
    yy:
      mean: 0.27180254017995437
      stderr: 0.07723602844229097
      samples: 301
    yz:
      mean: 0.006459660268081004
      stderr: 0.04691721893854054
      samples: 301
    zz:
      mean: 0.5070745156804983
      stderr: 0.07958025872768526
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
      mean: -99.416481144328
      stderr: 5.1229827920254385
      samples: 301
    xy:
      mean: 60.69075992639678
      stderr: 2.561465788848904
      samples: 301
    xz:
      mean: -0.3282024751574614
      stderr: 0.5797418879984497
      samples: 301
    yy:
      mean: -94.85463376320646
      stderr: 5.560597048936125
      samples: 301
    yz:
      mean: 0.05704317171548608
      stderr: 0.48332880909267306
      samples: 301
    zz:
      mean: -76.0741503927296
      stderr: 4.415620777091386
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0020.h5
  particle_steps_per_second: 2355798.077294703
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 69.627359654

