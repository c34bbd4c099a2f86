coordination:
  Z:
    mean: 3.2765315614617925
    stderr: 0.024669958505637156
    samples: 301
  Z_frictionless:
    mean: 0.6480664451827243
    stderr: 0.0434473015901881
    samples: 301
  Z_s0:
    mean: 2.8331154802752203
    stderr: 0.021421060575726396
    samples: 301
  Z_s0_s0:
    mean: 1.7508850280485806
    stderr: 0.015415504269301484
    samples: 301
  Z_s0_s1:
    mean: 1.0822304522266406
    stderr: 0.010795600763790587
    samples: 301
  Z_s1:
    mean: 4.487653096643031
    stderr: 0.04044364561186065
    samples: 301
  Z_s1_s0:
    mean: 2.955942876977237
    stderr: 0.02948649163841315
    samples: 301
  Z_s1_s1:
    mean: 1.5317102196657917
    stderr: 0.0588727179824324
    samples: 301
  Z_sliding:
    mean: 0.5216877076411963
    stderr: 0.020033772272751393
    samples: 301
  Z_sticking:
    mean: 2.106777408637874
    stderr: 0.046901644434369026
    samples: 301
  Z_within_gap_min:
    mean: 4.232332225913618
    stderr: 0.015618610306342307
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 819.1328903654485
    stderr: 6.167489626409285
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.2765315614617925
    stderr: 0.024669958505637156
    samples: 301
  Z_frictionless:
    mean: 0.6480664451827243
    stderr: 0.0434473015901881
    samples: 301
  Z_s0:
    mean: 2.8331154802752203
    stderr: 0.021421060575726396
    samples: 301
  Z_s0_s0:
    mean: 1.7508850280485806
    stderr: 0.015415504269301484
    samples: 301
  Z_s0_s1:
    mean: 1.0822304522266406
    stderr: 0.010795600763790587
    samples: 301
  Z_s1:
    mean: 4.487653096643031
    stderr: 0.04044364561186065
    samples: 301
  Z_s1_s0:
    mean: 2.955942876977237
    stderr: 0.02948649163841315
    samples: 301
  Z_s1_s1:
    mean: 1.5317102196657917
    stderr: 0.0588727179824324
    samples: 301
  Z_sliding:
    mean: 0.5216877076411963
    stderr: 0.020033772272751393
    samples: 301
  Z_sticking:
    mean: 2.106777408637874
    stderr: 0.046901644434369026
    samples: 301
  Z_within_gap_min:
    mean: 4.232332225913618
    stderr: 0.015618610306342307
    samples: 301
  Z_without_rattlers:
    mean: 3.739400715246144
    stderr: 0.022383368784844006
    samples: 301
  contacts:
    mean: 819.1328903654485
    stderr: 6.167489626409285
    samples: 301
  rattler_fraction:
    mean: 0.17007973421926917
    stderr: 0.003469074201647245
    samples: 301
force_distribution:
  contacts:
    mean: 820.5737704918033
    stderr: 9.622927380491623
    samples: 61
  fraction_frictionless:
    mean: 0.20206535317019797
    stderr: 0.013379939635714927
    samples: 61
  fraction_sliding:
    mean: 0.1574033339447078
    stderr: 0.004584306865878213
    samples: 61
  fraction_sticking:
    mean: 0.640531312885094
    stderr: 0.009389518339393246
    samples: 61
  mean_normal_force:
    mean: 990.0810172052428
    stderr: 84.28258390898563
    samples: 61
  mean_tangential_force:
    mean: 253.1739501119293
    stderr: 21.96308941247709
    samples: 61
  outside_fraction:
    mean: 0.0022006985267397513
    stderr: 0.00031565879384064813
    samples: 61
  tangential_outside_fraction:
    mean: 0.0014998091121371864
    stderr: 0.00038826429983715514
    samples: 61
  theta_second_moment:
    mean: 1.8755313647763063
    stderr: 0.021139312762284635
    samples: 61
  theta_second_moment_run: 2.5975310116234653
  underflow_fraction:
    mean: 0.0009324981216526163
    stderr: 0.00014129583748201575
    samples: 61
force_distribution_contact:
  contacts:
    mean: 820.5737704918033
    stderr: 9.622927380491623
    samples: 61
  fraction_frictionless:
    mean: 0.20206535317019797
    stderr: 0.013379939635714927
    samples: 61
  fraction_sliding:
    mean: 0.1574033339447078
    stderr: 0.004584306865878213
    samples: 61
  fraction_sticking:
    mean: 0.640531312885094
    stderr: 0.009389518339393246
    samples: 61
  mean_normal_force:
    mean: 990.0510655710677
    stderr: 84.26321516719344
    samples: 61
  mean_tangential_force:
    mean: 253.1739501119293
    stderr: 21.96308941247709
    samples: 61
  outside_fraction:
    mean: 0.0012483955504758988
    stderr: 0.0003170596075748786
    samples: 61
  tangential_outside_fraction:
    mean: 0.0014998091121371864
    stderr: 0.00038826429983715514
    samples: 61
  theta_second_moment:
    mean: 1.8755594911805675
    stderr: 0.021157338671052257
    samples: 61
  theta_second_moment_run: 2.5970579142822277
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1059.360655737705
    stderr: 5.825748503155332
    samples: 61
  fraction_frictionless:
    mean: 0.3800000921323759
    stderr: 0.012506545395394838
    samples: 61
  fraction_sliding:
    mean: 0.12263192816650803
    stderr: 0.003954434393039137
    samples: 61
  fraction_sticking:
    mean: 0.497367979701116
    stderr: 0.008928052417688848
    samples: 61
  mean_normal_force:
    mean: 779.4129217592663
    stderr: 70.49518889596392
    samples: 61
  mean_tangential_force:
    mean: 199.42498118988243
    stderr: 18.35884930095483
    samples: 61
  outside_fraction:
    mean: 0.13886025049054065
    stderr: 0.00293893741196267
    samples: 61
  tangential_outside_fraction:
    mean: 0.005710864985064904
    stderr: 0.0008971932738037163
    samples: 61
  theta_second_moment:
    mean: 2.4363545351990448
    stderr: 0.03777294579562451
    samples: 61
  theta_second_moment_run: 3.3565868334771922
  underflow_fraction:
    mean: 0.1341423812664427
    stderr: 0.0026302142210126037
    samples: 61
mobilization:
  contacts:
    mean: 820.5737704918033
    stderr: 9.622927380491623
    samples: 61
  frictional_fraction:
    mean: 0.7979346468298023
    stderr: 0.01337993963571493
    samples: 61
  mobilized_fraction:
    mean: 0.1574033339447078
    stderr: 0.004584306865878213
    samples: 61
  sliding_fraction:
    mean: 0.1574033339447078
    stderr: 0.004584306865878213
    samples: 61
  sticking_fraction:
    mean: 0.640531312885094
    stderr: 0.009389518339393246
    samples: 61
physics:
  box: 8.81947 x 8.81947 x 8.81947 (Lees-Edwards offset 5.26205e-05)
  contact_stiffness: 9009436.972591653
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 9.00944e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 6 changes over 10 windows of strain 0.1 until strain 1; the last window measured 6.02075e-05 d_s (0.602075 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 399 times so far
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
    mean: -20.240625192477687
    stderr: 10.776015663906001
    samples: 301
  N2:
    mean: -74.84322892120136
    stderr: 10.232617034839
    samples: 301
  eta_s:
    mean: 235.47673088576758
    stderr: 20.786944742906925
    samples: 301
  eta_s_contact:
    mean: 227.75113695822552
    stderr: 20.803651406574566
    samples: 301
  eta_s_kinetic:
    mean: -0.000315147978317962
    stderr: 0.00016815056660142867
    samples: 301
  eta_s_lubrication:
    mean: 5.325909075520041
    stderr: 0.05674853468578566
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
    mean: 0.0006452791013762633
    stderr: 6.372220447492245e-05
    samples: 301
  mean_overlap:
    mean: 0.00010692487375166733
    stderr: 9.598427034529252e-06
    samples: 301
  particle_pressure:
    mean: 460.230919372973
    stderr: 45.269130494353895
    samples: 301
  shear_stress:
    mean: 235.47673088576758
    stderr: 20.786944742906925
    samples: 301
  stress_contact:
    xx:
      mean: -497.85017887614566
      stderr: 47.77112934278128
      samples: 301
    xy:
      mean: 227.75113695822552
      stderr: 20.803651406574566
      samples: 301
    xz:
      mean: -1.118213139291263
      stderr: 3.9145809007326613
      samples: 301
    yy:
      mean: -478.70544478451137
      stderr: 47.21826386352068
      samples: 301
    yz:
      mean: 4.075367967124807
      stderr: 4.795312742426933
      samples: 301
    zz:
      mean: -404.0032607056353
      stderr: 41.27777214034839
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.014336486477743498
      stderr: 0.0007957158781238431
      samples: 301
    xy:
      mean: -0.000315147978317962
      stderr: 0.00016815056660142867
      samples: 301
    xz:
      mean: -0.0003926239949396701
      stderr: 0.00017443667508869074
      samples: 301
    yy:
      mean: -0.013370644985459897
      stderr: 0.000610464533324824
      samples: 301
    yz:
      mean: -0.00012433263250012994
      stderr: 0.00014100691270616496
      samples: 301
    zz:
      mean: -0.011298149339126628
      stderr: 0.0005505608157575932
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.807897112401784
      stderr: 0.0937574580997825
      samples: 301
    xy:
      mean: 5.325909075520041
      stderr: 0.05674853468578566
      samples: 301
    xz:
      mean: -0.05918345029782594
      stderr: 0.0514726734106026
      samples: 301
    yy:
      mean: 0.2870281469496561
      stderr: 0.09732808327835354
      samples: 301
    yz:
      mean: -0.017271201318595993
      stderr: 0.06757909841108226
      samples: 301
    zz:
      mean: 0.42600049362859527
      stderr: 0.11031170449331738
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
      mean: -498.67241247502494
      stderr: 47.779798905130605
      samples: 301
    xy:
      mean: 235.47673088576758
      stderr: 20.786944742906925
      samples: 301
    xz:
      mean: -1.1777892135840278
      stderr: 3.924703830783753
      samples: 301
    yy:
      mean: -478.43178728254736
      stderr: 47.23797996789197
      samples: 301
    yz:
      mean: 4.057972433173711
      stderr: 4.816491096680848
      samples: 301
    zz:
      mean: -403.58855836134575
      stderr: 41.30904686160877
      samples: 301
run:
  dt: 1.0710638364206908e-05
  events: 301
  final_strain: 7.00000596639411
  output: results/point-0073.h5
  particle_steps_per_second: 2651216.642713411
  particles: 500
  seed: 1
  status: complete
  steps: 634346
  wall_seconds: 119.632999767

