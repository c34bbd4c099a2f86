coordination:
  Z:
    mean: 2.3830830564784042
    stderr: 0.020005103878572794
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.006054499573371
    stderr: 0.02017799260484027
    samples: 301
  Z_s0_s0:
    mean: 1.2077047364885711
    stderr: 0.01578667237805784
    samples: 301
  Z_s0_s1:
    mean: 0.798349763084799
    stderr: 0.00636397273340362
    samples: 301
  Z_s1:
    mean: 3.4128774730996208
    stderr: 0.02398467884244092
    samples: 301
  Z_s1_s0:
    mean: 2.1805672633510196
    stderr: 0.017382194182281496
    samples: 301
  Z_s1_s1:
    mean: 1.2323102097485998
    stderr: 0.013806078354140777
    samples: 301
  Z_sliding:
    mean: 0.012863787375415292
    stderr: 0.000403959024521935
    samples: 301
  Z_sticking:
    mean: 2.3702192691029893
    stderr: 0.020227030764843446
    samples: 301
  Z_within_gap_min:
    mean: 4.035269102990032
    stderr: 0.011405359306732915
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 595.7707641196014
    stderr: 5.001275969643196
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.3830830564784042
    stderr: 0.020005103878572794
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.006054499573371
    stderr: 0.02017799260484027
    samples: 301
  Z_s0_s0:
    mean: 1.2077047364885711
    stderr: 0.01578667237805784
    samples: 301
  Z_s0_s1:
    mean: 0.798349763084799
    stderr: 0.00636397273340362
    samples: 301
  Z_s1:
    mean: 3.4128774730996208
    stderr: 0.02398467884244092
    samples: 301
  Z_s1_s0:
    mean: 2.1805672633510196
    stderr: 0.017382194182281496
    samples: 301
  Z_s1_s1:
    mean: 1.2323102097485998
    stderr: 0.013806078354140777
    samples: 301
  Z_sliding:
    mean: 0.012863787375415292
    stderr: 0.000403959024521935
    samples: 301
  Z_sticking:
    mean: 2.3702192691029893
    stderr: 0.020227030764843446
    samples: 301
  Z_within_gap_min:
    mean: 4.035269102990032
    stderr: 0.011405359306732915
    samples: 301
  Z_without_rattlers:
    mean: 3.1927882337645648
    stderr: 0.012322776775158702
    samples: 301
  contacts:
    mean: 595.7707641196014
    stderr: 5.001275969643196
    samples: 301
  rattler_fraction:
    mean: 0.3116079734219269
    stderr: 0.0050234717329298495
    samples: 301
force_distribution:
  contacts:
    mean: 598.639344262295
    stderr: 6.184282204714028
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.005405268077274667
    stderr: 0.0005136693774402257
    samples: 61
  fraction_sticking:
    mean: 0.9945947319227254
    stderr: 0.0005136693774402256
    samples: 61
  mean_normal_force:
    mean: 2173.3278110757688
    stderr: 120.37264618895358
    samples: 61
  mean_tangential_force:
    mean: 867.9030753682966
    stderr: 43.66908063567545
    samples: 61
  outside_fraction:
    mean: 0.004873840319852953
    stderr: 0.0004210386013365187
    samples: 61
  tangential_outside_fraction:
    mean: 7.985408966130813e-05
    stderr: 4.535921247306877e-05
    samples: 61
  theta_second_moment:
    mean: 1.6111906732296926
    stderr: 0.008442306702040717
    samples: 61
  theta_second_moment_run: 1.825029528372094
  underflow_fraction:
    mean: 0.0046847042921923905
    stderr: 0.00041622695310504184
    samples: 61
force_distribution_contact:
  contacts:
    mean: 598.639344262295
    stderr: 6.184282204714028
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.005405268077274667
    stderr: 0.0005136693774402257
    samples: 61
  fraction_sticking:
    mean: 0.9945947319227254
    stderr: 0.0005136693774402256
    samples: 61
  mean_normal_force:
    mean: 2173.3142137568057
    stderr: 120.40100678369114
    samples: 61
  mean_tangential_force:
    mean: 867.9030753682966
    stderr: 43.66908063567545
    samples: 61
  outside_fraction:
    mean: 0.00016087147141409546
    stderr: 7.505902225469935e-05
    samples: 61
  tangential_outside_fraction:
    mean: 7.985408966130813e-05
    stderr: 4.535921247306877e-05
    samples: 61
  theta_second_moment:
    mean: 1.6097905434403441
    stderr: 0.008433855576367092
    samples: 61
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1007.2950819672132
    stderr: 2.605984453154473
    samples: 61
  fraction_frictionless:
    mean: 0.40593637256461473
    stderr: 0.004674915317140873
    samples: 61
  fraction_sliding:
    mean: 0.003177359140388608
    stderr: 0.00029384597897960386
    samples: 61
  fraction_sticking:
    mean: 0.5908862682949966
    stderr: 0.005161072499379328
    samples: 61
  mean_normal_force:
    mean: 1309.89027837955
    stderr: 81.02749440508401
    samples: 61
  mean_tangential_force:
    mean: 522.0603462741174
    stderr: 29.36915835260803
    samples: 61
  outside_fraction:
    mean: 0.2279468236031958
    stderr: 0.003818894628404261
    samples: 61
  tangential_outside_fraction:
    mean: 0.00542048156461793
    stderr: 0.00044994801391113254
    samples: 61
  theta_second_moment:
    mean: 2.7306473227143715
    stderr: 0.03039526772220842
    samples: 61
  theta_second_moment_run: 3.076161377025158
  underflow_fraction:
    mean: 0.2208021675467639
    stderr: 0.0036128309305343623
    samples: 61
mobilization:
  contacts:
    mean: 598.639344262295
    stderr: 6.184282204714028
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.005405268077274667
    stderr: 0.0005136693774402257
    samples: 61
  sliding_fraction:
    mean: 0.005405268077274667
    stderr: 0.0005136693774402257
    samples: 61
  sticking_fraction:
    mean: 0.9945947319227254
    stderr: 0.0005136693774402256
    samples: 61
physics:
  box: 8.8726 x 8.8726 x 8.8726 (Lees-Edwards offset 7.01747e-07)
  contact_stiffness: 193769350.29227886
  contact_stiffness_jammed: 0
  contact_stiffness_response: 0.9224641431517828
  contact_stiffness_rule: "auto: k_n 1.93769e+08 holds the mean overlap at 1e-05 d_s (within 25%), set from 100000 in 4 changes over 10 windows of strain 0.1 until strain 1; the last window measured 8.38999e-06 d_s; overlap ~ k_n^-0.922464 since the first window (hard spheres: k_n^-1)"
  contact_time: 2.30952e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 489 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 7.84329e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "9.23808e-07"
  timestep_changes: 0 changes
  timestep_limit: 2.30952e-06 (contact time t_c = pi sqrt(m_eff/k_n))
  timestep_rule: "auto: safety 2 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n); adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.55"
rheology:
  N1:
    mean: -14.239901223479094
    stderr: 6.2573803238026295
    samples: 301
  N2:
    mean: -134.96758122138525
    stderr: 10.84177956437671
    samples: 301
  eta_s:
    mean: 380.84322756285474
    stderr: 15.171325519834879
    samples: 301
  eta_s_contact:
    mean: 373.77944062797843
    stderr: 15.186314774626604
    samples: 301
  eta_s_kinetic:
    mean: -0.0023626506771766047
    stderr: 0.00019645625713156392
    samples: 301
  eta_s_lubrication:
    mean: 4.691149585553369
    stderr: 0.08570957740142668
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3750000000000002
    stderr: 0
    samples: 301
  max_overlap:
    mean: 5.494801985411358e-05
    stderr: 2.7105064727866817e-06
    samples: 301
  mean_overlap:
    mean: 1.1190612960362329e-05
    stderr: 4.63004640163405e-07
    samples: 301
  particle_pressure:
    mean: 738.6119934049109
    stderr: 35.23633231002378
    samples: 301
  shear_stress:
    mean: 380.84322756285474
    stderr: 15.171325519834879
    samples: 301
  stress_contact:
    xx:
      mean: -792.3787978346114
      stderr: 37.22852476602767
      samples: 301
    xy:
      mean: 373.77944062797843
      stderr: 15.186314774626604
      samples: 301
    xz:
      mean: -0.9388272213039281
      stderr: 5.506021115571429
      samples: 301
    yy:
      mean: -779.1172478827707
      stderr: 36.775841322386775
      samples: 301
    yz:
      mean: -6.14482527101652
      stderr: 6.549780066982937
      samples: 301
    zz:
      mean: -643.9390453309247
      stderr: 37.25579720101857
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.0234414788507674
      stderr: 0.0008711263979235437
      samples: 301
    xy:
      mean: -0.0023626506771766047
      stderr: 0.00019645625713156392
      samples: 301
    xz:
      mean: 0.00028757218651181987
      stderr: 0.00020241235077840642
      samples: 301
    yy:
      mean: -0.023765405678124844
      stderr: 0.0009095761472602873
      samples: 301
    yz:
      mean: -0.00026441381770915794
      stderr: 0.00017289739600699703
      samples: 301
    zz:
      mean: -0.0210659234515906
      stderr: 0.000723524148172416
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6922153142296255
      stderr: 0.14450386737385376
      samples: 301
    xy:
      mean: 4.691149585553369
      stderr: 0.08570957740142668
      samples: 301
    xz:
      mean: 0.05082594705085363
      stderr: 0.09421039394252104
      samples: 301
    yy:
      mean: 0.2864598842353419
      stderr: 0.13911566268429323
      samples: 301
    yz:
      mean: 0.0033338924562640055
      stderr: 0.08690586034692861
      samples: 301
    zz:
      mean: 0.07313907154790636
      stderr: 0.16644962628445212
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
      mean: 1.3750000000000002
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
  stress_total:
    xx:
      mean: -793.094454627692
      stderr: 37.209886565824625
      samples: 301
    xy:
      mean: 380.84322756285474
      stderr: 15.171325519834879
      samples: 301
    xz:
      mean: -0.8877137020665656
      stderr: 5.519922550750191
      samples: 301
    yy:
      mean: -778.8545534042129
      stderr: 36.769709521009986
      samples: 301
    yz:
      mean: -6.141755792377975
      stderr: 6.581418738860223
      samples: 301
    zz:
      mean: -643.8869721828282
      stderr: 37.29456124168319
      samples: 301
run:
  dt: 9.238078141654783e-07
  events: 301
  final_strain: 7.000000079158929
  output: /work/runs/hs-work/presets/point-0008.h5
  particle_steps_per_second: 1262222.1277283109
  particles: 500
  seed: 1
  status: complete
  steps: 7270118
  wall_seconds: 2879.888507851

