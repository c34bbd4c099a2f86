coordination:
  Z:
    mean: 2.3523960396039607
    stderr: 0.02405659105386827
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.009197641075583
    stderr: 0.021919089282850215
    samples: 101
  Z_s0_s0:
    mean: 1.226099659146242
    stderr: 0.021203462386073093
    samples: 101
  Z_s0_s1:
    mean: 0.7830979819293405
    stderr: 0.012543991269549956
    samples: 101
  Z_s1:
    mean: 3.2897886803605725
    stderr: 0.0369366411953049
    samples: 101
  Z_s1_s0:
    mean: 2.1389094133293933
    stderr: 0.03426194630339763
    samples: 101
  Z_s1_s1:
    mean: 1.1508792670311807
    stderr: 0.03616513979187985
    samples: 101
  Z_sliding:
    mean: 0.008950495049504957
    stderr: 0.0007548324855015932
    samples: 101
  Z_sticking:
    mean: 2.3434455445544558
    stderr: 0.0238414064354546
    samples: 101
  Z_within_gap_min:
    mean: 3.3143366336633657
    stderr: 0.02395684610476984
    samples: 101
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 101
  contacts:
    mean: 588.0990099009902
    stderr: 6.014147763467073
    samples: 101
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 101
coordination_frictional:
  Z:
    mean: 2.3523960396039607
    stderr: 0.02405659105386827
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 2.009197641075583
    stderr: 0.021919089282850215
    samples: 101
  Z_s0_s0:
    mean: 1.226099659146242
    stderr: 0.021203462386073093
    samples: 101
  Z_s0_s1:
    mean: 0.7830979819293405
    stderr: 0.012543991269549956
    samples: 101
  Z_s1:
    mean: 3.2897886803605725
    stderr: 0.0369366411953049
    samples: 101
  Z_s1_s0:
    mean: 2.1389094133293933
    stderr: 0.03426194630339763
    samples: 101
  Z_s1_s1:
    mean: 1.1508792670311807
    stderr: 0.03616513979187985
    samples: 101
  Z_sliding:
    mean: 0.008950495049504957
    stderr: 0.0007548324855015932
    samples: 101
  Z_sticking:
    mean: 2.3434455445544558
    stderr: 0.0238414064354546
    samples: 101
  Z_within_gap_min:
    mean: 3.3143366336633657
    stderr: 0.02395684610476984
    samples: 101
  Z_without_rattlers:
    mean: 3.0067907739015145
    stderr: 0.019863161839492955
    samples: 101
  contacts:
    mean: 588.0990099009902
    stderr: 6.014147763467073
    samples: 101
  rattler_fraction:
    mean: 0.3088514851485148
    stderr: 0.006794515177497125
    samples: 101
force_distribution:
  contacts:
    mean: 589.0952380952381
    stderr: 7.242516837299997
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.0031510252645872935
    stderr: 0.0003947685941540337
    samples: 21
  fraction_sticking:
    mean: 0.9968489747354126
    stderr: 0.0003947685941540349
    samples: 21
  mean_normal_force:
    mean: 282.73769216702243
    stderr: 14.608234062639891
    samples: 21
  mean_tangential_force:
    mean: 119.73747096687768
    stderr: 6.1143125596846515
    samples: 21
  outside_fraction:
    mean: 0.0029344796145062565
    stderr: 0.0007600559592925273
    samples: 21
  tangential_outside_fraction:
    mean: 0.00024635869826467337
    stderr: 0.00017910756260224714
    samples: 21
  theta_second_moment:
    mean: 1.7358497838125169
    stderr: 0.025205536382533762
    samples: 21
  theta_second_moment_run: 1.788315018732021
  underflow_fraction:
    mean: 0.0021966599855838868
    stderr: 0.0005884460211116986
    samples: 21
force_distribution_contact:
  contacts:
    mean: 589.0952380952381
    stderr: 7.242516837299997
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.0031510252645872935
    stderr: 0.0003947685941540337
    samples: 21
  fraction_sticking:
    mean: 0.9968489747354126
    stderr: 0.0003947685941540349
    samples: 21
  mean_normal_force:
    mean: 282.6531548299167
    stderr: 14.675549433281876
    samples: 21
  mean_tangential_force:
    mean: 119.73747096687768
    stderr: 6.1143125596846515
    samples: 21
  outside_fraction:
    mean: 0.0007378196289223707
    stderr: 0.0002951071350265166
    samples: 21
  tangential_outside_fraction:
    mean: 0.00024635869826467337
    stderr: 0.00017910756260224714
    samples: 21
  theta_second_moment:
    mean: 1.735485675249623
    stderr: 0.025042223561558476
    samples: 21
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 21
force_distribution_within_gap_min:
  contacts:
    mean: 829
    stderr: 6.707582773746938
    samples: 21
  fraction_frictionless:
    mean: 0.2894812897640284
    stderr: 0.005081553300507797
    samples: 21
  fraction_sliding:
    mean: 0.00222799399320163
    stderr: 0.0002737582915071652
    samples: 21
  fraction_sticking:
    mean: 0.7082907162427698
    stderr: 0.0051464029612006456
    samples: 21
  mean_normal_force:
    mean: 201.28199842490903
    stderr: 10.69100306610378
    samples: 21
  mean_tangential_force:
    mean: 85.13765721012413
    stderr: 4.456213736768924
    samples: 21
  outside_fraction:
    mean: 0.173594816502041
    stderr: 0.004060850751584911
    samples: 21
  tangential_outside_fraction:
    mean: 0.003684471671974828
    stderr: 0.0005086922446765792
    samples: 21
  theta_second_moment:
    mean: 2.4574147082056856
    stderr: 0.041692050530897785
    samples: 21
  theta_second_moment_run: 2.5264203028369043
  underflow_fraction:
    mean: 0.16853851024837568
    stderr: 0.003922771883836512
    samples: 21
mobilization:
  contacts:
    mean: 589.0952380952381
    stderr: 7.242516837299997
    samples: 21
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 21
  mobilized_fraction:
    mean: 0.0031510252645872935
    stderr: 0.0003947685941540337
    samples: 21
  sliding_fraction:
    mean: 0.0031510252645872935
    stderr: 0.0003947685941540337
    samples: 21
  sticking_fraction:
    mean: 0.9968489747354126
    stderr: 0.0003947685941540349
    samples: 21
physics:
  box: 9.159 x 9.159 x 9.159 (Lees-Edwards offset 1.2964e-05)
  contact_stiffness: 1.0e+08
  contact_time: 1.60744e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.01"
  drag_time: 0.000555556 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 1.06689e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 145 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.11084e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.01"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "1.60744e-06"
  timestep_changes: 0 changes
  timestep_limit: 1.60744e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.5"
rheology:
  N1:
    mean: 3.7984078814684614
    stderr: 2.2792494040575617
    samples: 101
  N2:
    mean: -31.64743979169612
    stderr: 2.6344872346576866
    samples: 101
  eta_s:
    mean: 66.5056635463413
    stderr: 2.413942901374744
    samples: 101
  eta_s_contact:
    mean: 61.009736769686434
    stderr: 2.454260986814495
    samples: 101
  eta_s_kinetic:
    mean: 0.00017656547564832788
    stderr: 2.675663308093373e-05
    samples: 101
  eta_s_lubrication:
    mean: 3.2457502111792236
    stderr: 0.07247068750204315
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
    mean: 1.5940474873432423e-05
    stderr: 8.868373977232468e-07
    samples: 101
  mean_overlap:
    mean: 2.881866235462532e-06
    stderr: 1.2689554669461442e-07
    samples: 101
  particle_pressure:
    mean: 86.8343076685858
    stderr: 4.532163165644926
    samples: 101
  shear_stress:
    mean: 66.5056635463413
    stderr: 2.413942901374744
    samples: 101
  stress_contact:
    xx:
      mean: -94.28694916790852
      stderr: 4.79464432972871
      samples: 101
    xy:
      mean: 61.009736769686434
      stderr: 2.454260986814495
      samples: 101
    xz:
      mean: 3.279117757348188
      stderr: 0.8347028514522755
      samples: 101
    yy:
      mean: -98.92643832477863
      stderr: 5.396315599842931
      samples: 101
    yz:
      mean: -3.398819441481887
      stderr: 1.034908873994646
      samples: 101
    zz:
      mean: -67.23808746640246
      stderr: 3.7498483183441556
      samples: 101
  stress_kinetic:
    xx:
      mean: -0.0022137960901020336
      stderr: 9.487139676988972e-05
      samples: 101
    xy:
      mean: 0.00017656547564832788
      stderr: 2.675663308093373e-05
      samples: 101
    xz:
      mean: -1.1216565968557457e-05
      stderr: 3.994788983129537e-05
      samples: 101
    yy:
      mean: -0.0022387756172432484
      stderr: 0.00015653919277072633
      samples: 101
    yz:
      mean: -4.071094432504438e-05
      stderr: 2.7723865902939746e-05
      samples: 101
    zz:
      mean: -0.0016869554353843663
      stderr: 0.0001004613299501096
      samples: 101
  stress_lubrication:
    xx:
      mean: -0.56201938084029
      stderr: 0.06542684412346679
      samples: 101
    xy:
      mean: 3.2457502111792236
      stderr: 0.07247068750204315
      samples: 101
    xz:
      mean: -0.053849419863098685
      stderr: 0.07362060495935953
      samples: 101
    yy:
      mean: 0.2790868740885576
      stderr: 0.12152581888627632
      samples: 101
    yz:
      mean: 0.018818052974049006
      stderr: 0.05355337153006487
      samples: 101
    zz:
      mean: 0.2376239872266214
      stderr: 0.16291645173865438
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
      mean: -94.85118234483885
      stderr: 4.8309868860522185
      samples: 101
    xy:
      mean: 66.5056635463413
      stderr: 2.413942901374744
      samples: 101
    xz:
      mean: 3.225257120919122
      stderr: 0.8792795354725013
      samples: 101
    yy:
      mean: -98.64959022630735
      stderr: 5.408234191973182
      samples: 101
    yz:
      mean: -3.3800420994521647
      stderr: 1.0465685657416606
      samples: 101
    zz:
      mean: -67.00215043461122
      stderr: 3.765277730493815
      samples: 101
run:
  dt: 1.607437833953458e-06
  events: 101
  final_strain: 3.0000014154531875
  output: /work/runs/hs-work/inertia/point-0003.h5
  particle_steps_per_second: 1873292.113052501
  particles: 500
  seed: 1
  status: complete
  steps: 1866325
  wall_seconds: 498.140409335

