coordination:
  Z:
    mean: 3.675149501661129
    stderr: 0.023509017608871557
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1755532559954984
    stderr: 0.020521917874617365
    samples: 301
  Z_s0_s0:
    mean: 1.9939908864804023
    stderr: 0.013235930208064272
    samples: 301
  Z_s0_s1:
    mean: 1.1815623695150943
    stderr: 0.0207324610607465
    samples: 301
  Z_s1:
    mean: 5.039718351762776
    stderr: 0.032819891746784596
    samples: 301
  Z_s1_s0:
    mean: 3.227252442108394
    stderr: 0.05662746827039731
    samples: 301
  Z_s1_s1:
    mean: 1.8124659096543865
    stderr: 0.03249873022966075
    samples: 301
  Z_sliding:
    mean: 0.937009966777408
    stderr: 0.00794655231515806
    samples: 301
  Z_sticking:
    mean: 2.738139534883722
    stderr: 0.03986568216688671
    samples: 301
  Z_within_gap_min:
    mean: 4.480146179401994
    stderr: 0.014649242002689923
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 918.7873754152824
    stderr: 5.877254402217904
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.675149501661129
    stderr: 0.023509017608871557
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.1755532559954984
    stderr: 0.020521917874617365
    samples: 301
  Z_s0_s0:
    mean: 1.9939908864804023
    stderr: 0.013235930208064272
    samples: 301
  Z_s0_s1:
    mean: 1.1815623695150943
    stderr: 0.0207324610607465
    samples: 301
  Z_s1:
    mean: 5.039718351762776
    stderr: 0.032819891746784596
    samples: 301
  Z_s1_s0:
    mean: 3.227252442108394
    stderr: 0.05662746827039731
    samples: 301
  Z_s1_s1:
    mean: 1.8124659096543865
    stderr: 0.03249873022966075
    samples: 301
  Z_sliding:
    mean: 0.937009966777408
    stderr: 0.00794655231515806
    samples: 301
  Z_sticking:
    mean: 2.738139534883722
    stderr: 0.03986568216688671
    samples: 301
  Z_within_gap_min:
    mean: 4.480146179401994
    stderr: 0.014649242002689923
    samples: 301
  Z_without_rattlers:
    mean: 4.054834402059334
    stderr: 0.022534129022017204
    samples: 301
  contacts:
    mean: 918.7873754152824
    stderr: 5.877254402217904
    samples: 301
  rattler_fraction:
    mean: 0.11958803986710964
    stderr: 0.0017710897431490729
    samples: 301
force_distribution:
  contacts:
    mean: 918.6065573770492
    stderr: 6.715668332995807
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.25649503645166416
    stderr: 0.002607087399060863
    samples: 61
  fraction_sticking:
    mean: 0.7435049635483358
    stderr: 0.0026070873990608626
    samples: 61
  mean_normal_force:
    mean: 3200.2301216606475
    stderr: 297.87652336603753
    samples: 61
  mean_tangential_force:
    mean: 825.2088729932434
    stderr: 74.43909087938444
    samples: 61
  outside_fraction:
    mean: 0.0011699283513515498
    stderr: 0.00021885291007506214
    samples: 61
  tangential_outside_fraction:
    mean: 0.0008312371890427681
    stderr: 0.000146677299616068
    samples: 61
  theta_second_moment:
    mean: 1.803534724575967
    stderr: 0.010765246504588937
    samples: 61
  theta_second_moment_run: 2.215417215271326
  underflow_fraction:
    mean: 0.0005195300049162437
    stderr: 0.00010551359873393331
    samples: 61
force_distribution_contact:
  contacts:
    mean: 918.6065573770492
    stderr: 6.715668332995807
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.25649503645166416
    stderr: 0.002607087399060863
    samples: 61
  fraction_sticking:
    mean: 0.7435049635483358
    stderr: 0.0026070873990608626
    samples: 61
  mean_normal_force:
    mean: 3200.6266932518383
    stderr: 297.94171890769513
    samples: 61
  mean_tangential_force:
    mean: 825.2088729932434
    stderr: 74.43909087938444
    samples: 61
  outside_fraction:
    mean: 0.0006503983464353058
    stderr: 0.000186294407418572
    samples: 61
  tangential_outside_fraction:
    mean: 0.0008312371890427681
    stderr: 0.000146677299616068
    samples: 61
  theta_second_moment:
    mean: 1.8035168459196755
    stderr: 0.010753185394582388
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1119.360655737705
    stderr: 3.5234821048397396
    samples: 61
  fraction_frictionless:
    mean: 0.17948474845073634
    stderr: 0.0042159948218818645
    samples: 61
  fraction_sliding:
    mean: 0.21024120410955427
    stderr: 0.0018740940295022348
    samples: 61
  fraction_sticking:
    mean: 0.6102740474397094
    stderr: 0.0036472675550265187
    samples: 61
  mean_normal_force:
    mean: 2650.7894596217448
    stderr: 258.9941113416422
    samples: 61
  mean_tangential_force:
    mean: 683.5540984885928
    stderr: 64.82515993563086
    samples: 61
  outside_fraction:
    mean: 0.1097460341043037
    stderr: 0.0033600884105159916
    samples: 61
  tangential_outside_fraction:
    mean: 0.002661056738981557
    stderr: 0.000309873469669922
    samples: 61
  theta_second_moment:
    mean: 2.2030903897585565
    stderr: 0.029137994100192986
    samples: 61
  theta_second_moment_run: 2.7014557336323928
  underflow_fraction:
    mean: 0.10736244602246975
    stderr: 0.003083433922456779
    samples: 61
mobilization:
  contacts:
    mean: 918.6065573770492
    stderr: 6.715668332995807
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.25649503645166416
    stderr: 0.002607087399060863
    samples: 61
  sliding_fraction:
    mean: 0.25649503645166416
    stderr: 0.002607087399060863
    samples: 61
  sticking_fraction:
    mean: 0.7435049635483358
    stderr: 0.0026070873990608626
    samples: 61
physics:
  box: 8.7421 x 8.7421 x 8.7421 (Lees-Edwards offset 6.68516e-06)
  contact_stiffness: 1.0e+07
  contact_time: 5.08316e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.01"
  drag_time: 0.000555556 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 1.06689e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 512 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.00098e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.01"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "5.08316e-06"
  timestep_changes: 0 changes
  timestep_limit: 5.08316e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.575"
rheology:
  N1:
    mean: -18.10170474322205
    stderr: 22.393657771334528
    samples: 301
  N2:
    mean: -242.18802846095895
    stderr: 24.27029495713354
    samples: 301
  eta_s:
    mean: 788.1864412171211
    stderr: 70.21626446904787
    samples: 301
  eta_s_contact:
    mean: 780.0523833090854
    stderr: 70.24183759255357
    samples: 301
  eta_s_kinetic:
    mean: -0.0005952515408889705
    stderr: 7.234263792305405e-05
    samples: 301
  eta_s_lubrication:
    mean: 5.69715315957695
    stderr: 0.08152088654853747
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4374999999999998
    stderr: 3.8459253727671276e-16
    samples: 301
  max_overlap:
    mean: 0.0018425400694223229
    stderr: 0.0001566309433661552
    samples: 301
  mean_overlap:
    mean: 0.0003237150306584128
    stderr: 2.9659699669366442e-05
    samples: 301
  particle_pressure:
    mean: 1762.3122840370604
    stderr: 170.96752725269585
    samples: 301
  shear_stress:
    mean: 788.1864412171211
    stderr: 70.21626446904787
    samples: 301
  stress_contact:
    xx:
      mean: -1854.376790748519
      stderr: 174.8466782451138
      samples: 301
    xy:
      mean: 780.0523833090854
      stderr: 70.24183759255357
      samples: 301
    xz:
      mean: 4.004611940199331
      stderr: 17.91542329659394
      samples: 301
    yy:
      mean: -1837.2075766190983
      stderr: 181.91993764102452
      samples: 301
    yz:
      mean: -3.969036230111058
      stderr: 17.062434992712138
      samples: 301
    zz:
      mean: -1595.2632982339242
      stderr: 156.85122444129362
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.005919836721616976
      stderr: 0.00043430642733105533
      samples: 301
    xy:
      mean: -0.0005952515408889705
      stderr: 7.234263792305405e-05
      samples: 301
    xz:
      mean: 5.487877327962703e-05
      stderr: 3.8777759029827196e-05
      samples: 301
    yy:
      mean: -0.005618378477319961
      stderr: 0.00023664965646018587
      samples: 301
    yz:
      mean: 1.600859519101246e-05
      stderr: 4.1312326837611134e-05
      samples: 301
    zz:
      mean: -0.004793862763509845
      stderr: 0.0003660455524280076
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7267194342883136
      stderr: 0.13480564643663637
      samples: 301
    xy:
      mean: 5.69715315957695
      stderr: 0.08152088654853747
      samples: 301
    xz:
      mean: 0.003349063523616864
      stderr: 0.07393048768388748
      samples: 301
    yy:
      mean: 0.20546972126936366
      stderr: 0.12889608812474534
      samples: 301
    yz:
      mean: 0.06303456868088189
      stderr: 0.08673963754812966
      samples: 301
    zz:
      mean: 0.4483952813400841
      stderr: 0.12461368281333284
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
      mean: 1.4374999999999998
      stderr: 3.8459253727671276e-16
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
      mean: -1855.1094300195286
      stderr: 174.84656433332796
      samples: 301
    xy:
      mean: 788.1864412171211
      stderr: 70.21626446904787
      samples: 301
    xz:
      mean: 4.008015882496231
      stderr: 17.91385009215189
      samples: 301
    yy:
      mean: -1837.0077252763056
      stderr: 181.96287992988476
      samples: 301
    yz:
      mean: -3.9059856528349743
      stderr: 17.12903173146143
      samples: 301
    zz:
      mean: -1594.8196968153477
      stderr: 156.85121172023395
      samples: 301
run:
  dt: 5.083164752420469e-06
  events: 301
  final_strain: 7.000000764734465
  output: /work/runs/hs-work/knobs/point-0007.h5
  particle_steps_per_second: 2264821.2578750453
  particles: 500
  seed: 1
  status: complete
  steps: 1377095
  wall_seconds: 304.018472807

