coordination:
  Z:
    mean: 2.310732673267327
    stderr: 0.018120950800810522
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 1.962506086674242
    stderr: 0.019657871718911302
    samples: 101
  Z_s0_s0:
    mean: 1.1750256992912405
    stderr: 0.022997300465252116
    samples: 101
  Z_s0_s1:
    mean: 0.7874803873830005
    stderr: 0.006641954370913708
    samples: 101
  Z_s1:
    mean: 3.2618590217230685
    stderr: 0.03034548159924271
    samples: 101
  Z_s1_s0:
    mean: 2.1508792670311805
    stderr: 0.018141457460853844
    samples: 101
  Z_s1_s1:
    mean: 1.110979754691887
    stderr: 0.022984342723910856
    samples: 101
  Z_sliding:
    mean: 0.019089108910891103
    stderr: 0.0010035677948162128
    samples: 101
  Z_sticking:
    mean: 2.2916435643564355
    stderr: 0.018108722100039547
    samples: 101
  Z_within_gap_min:
    mean: 3.3468118811881182
    stderr: 0.017967224471164233
    samples: 101
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 101
  contacts:
    mean: 577.6831683168317
    stderr: 4.530237700202637
    samples: 101
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 101
coordination_frictional:
  Z:
    mean: 2.310732673267327
    stderr: 0.018120950800810522
    samples: 101
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 101
  Z_s0:
    mean: 1.962506086674242
    stderr: 0.019657871718911302
    samples: 101
  Z_s0_s0:
    mean: 1.1750256992912405
    stderr: 0.022997300465252116
    samples: 101
  Z_s0_s1:
    mean: 0.7874803873830005
    stderr: 0.006641954370913708
    samples: 101
  Z_s1:
    mean: 3.2618590217230685
    stderr: 0.03034548159924271
    samples: 101
  Z_s1_s0:
    mean: 2.1508792670311805
    stderr: 0.018141457460853844
    samples: 101
  Z_s1_s1:
    mean: 1.110979754691887
    stderr: 0.022984342723910856
    samples: 101
  Z_sliding:
    mean: 0.019089108910891103
    stderr: 0.0010035677948162128
    samples: 101
  Z_sticking:
    mean: 2.2916435643564355
    stderr: 0.018108722100039547
    samples: 101
  Z_within_gap_min:
    mean: 3.3468118811881182
    stderr: 0.017967224471164233
    samples: 101
  Z_without_rattlers:
    mean: 2.959869059626816
    stderr: 0.016956513423087478
    samples: 101
  contacts:
    mean: 577.6831683168317
    stderr: 4.530237700202637
    samples: 101
  rattler_fraction:
    mean: 0.3233663366336632
    stderr: 0.006701798950342961
    samples: 101
force_distribution:
  contacts:
    mean: 579.0952380952381
    stderr: 5.88701623842537
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.008678046389696648
    stderr: 0.001005506332176372
    samples: 21
  fraction_sticking:
    mean: 0.9913219536103034
    stderr: 0.0010055063321763723
    samples: 21
  mean_normal_force:
    mean: 277.0922900595564
    stderr: 18.19708192672184
    samples: 21
  mean_tangential_force:
    mean: 121.88107063172512
    stderr: 7.5163077569500585
    samples: 21
  outside_fraction:
    mean: 0.019734532204901494
    stderr: 0.0023374713622680023
    samples: 21
  tangential_outside_fraction:
    mean: 0.00107809844589894
    stderr: 0.000706976197428759
    samples: 21
  theta_second_moment:
    mean: 1.7976584890916112
    stderr: 0.039070885801180705
    samples: 21
  theta_second_moment_run: 1.880271044724892
  underflow_fraction:
    mean: 0.01890272988356899
    stderr: 0.002176391893061386
    samples: 21
force_distribution_contact:
  contacts:
    mean: 579.0952380952381
    stderr: 5.88701623842537
    samples: 21
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 21
  fraction_sliding:
    mean: 0.008678046389696648
    stderr: 0.001005506332176372
    samples: 21
  fraction_sticking:
    mean: 0.9913219536103034
    stderr: 0.0010055063321763723
    samples: 21
  mean_normal_force:
    mean: 277.0208762276704
    stderr: 18.142952313648312
    samples: 21
  mean_tangential_force:
    mean: 121.88107063172512
    stderr: 7.5163077569500585
    samples: 21
  outside_fraction:
    mean: 0.016511000780049682
    stderr: 0.0023275310326781504
    samples: 21
  tangential_outside_fraction:
    mean: 0.00107809844589894
    stderr: 0.000706976197428759
    samples: 21
  theta_second_moment:
    mean: 1.7922888033254776
    stderr: 0.03846449930181086
    samples: 21
  underflow_fraction:
    mean: 0.01567919845871718
    stderr: 0.0019923977085337576
    samples: 21
force_distribution_within_gap_min:
  contacts:
    mean: 837.1904761904761
    stderr: 5.241754373688656
    samples: 21
  fraction_frictionless:
    mean: 0.30827209768069674
    stderr: 0.005951985353297584
    samples: 21
  fraction_sliding:
    mean: 0.005972198001775544
    stderr: 0.0006715134623378372
    samples: 21
  fraction_sticking:
    mean: 0.6857557043175275
    stderr: 0.006179230840879503
    samples: 21
  mean_normal_force:
    mean: 191.66979813304508
    stderr: 11.903476119870586
    samples: 21
  mean_tangential_force:
    mean: 84.13395430203113
    stderr: 4.818813945128074
    samples: 21
  outside_fraction:
    mean: 0.1910886794952353
    stderr: 0.0047363187404259495
    samples: 21
  tangential_outside_fraction:
    mean: 0.005969314272728995
    stderr: 0.0017657140915692821
    samples: 21
  theta_second_moment:
    mean: 2.6137794151988536
    stderr: 0.0785241799334067
    samples: 21
  theta_second_moment_run: 2.7253750992390064
  underflow_fraction:
    mean: 0.18392491907930253
    stderr: 0.004211136824958943
    samples: 21
mobilization:
  contacts:
    mean: 579.0952380952381
    stderr: 5.88701623842537
    samples: 21
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 21
  mobilized_fraction:
    mean: 0.008678046389696648
    stderr: 0.001005506332176372
    samples: 21
  sliding_fraction:
    mean: 0.008678046389696648
    stderr: 0.001005506332176372
    samples: 21
  sticking_fraction:
    mean: 0.9913219536103034
    stderr: 0.0010055063321763723
    samples: 21
physics:
  box: 9.159 x 9.159 x 9.159 (Lees-Edwards offset 1.44299e-05)
  contact_stiffness: 1.0e+08
  contact_time: 3.21488e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  dashpot_time: 5.11663e-06 (dashpot time m_eff/gamma_n = sqrt(m_eff/k_n)/(2 zeta))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.56885e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min + contact dashpot gamma_n) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 141 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.11084e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.28442e-06"
  timestep_changes: 0 changes
  timestep_limit: 2.28442e-06 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min + contact dashpot gamma_n) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min + contact dashpot gamma_n) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.5"
rheology:
  N1:
    mean: -3.590722544381246
    stderr: 2.3798993640414037
    samples: 101
  N2:
    mean: -26.69603569044134
    stderr: 3.2277199943560833
    samples: 101
  eta_s:
    mean: 59.964388808627206
    stderr: 3.588696846009175
    samples: 101
  eta_s_contact:
    mean: 54.414347587418966
    stderr: 3.541137554093055
    samples: 101
  eta_s_kinetic:
    mean: 0.0005091786138000066
    stderr: 0.00023068967449866638
    samples: 101
  eta_s_lubrication:
    mean: 3.2995320425944756
    stderr: 0.08702360196977771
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
    mean: 1.485846464283674e-05
    stderr: 1.0439471154228914e-06
    samples: 101
  mean_overlap:
    mean: 2.6616342057525442e-06
    stderr: 1.737893473754249e-07
    samples: 101
  particle_pressure:
    mean: 78.72813230263591
    stderr: 5.768318524513257
    samples: 101
  shear_stress:
    mean: 59.964388808627206
    stderr: 3.588696846009175
    samples: 101
  stress_contact:
    xx:
      mean: -89.46564986214082
      stderr: 4.988172981469458
      samples: 101
    xy:
      mean: 54.414347587418966
      stderr: 3.541137554093055
      samples: 101
    xz:
      mean: 1.0915911007962822
      stderr: 2.310688514817851
      samples: 101
    yy:
      mean: -86.7791513087687
      stderr: 7.123268831781215
      samples: 101
    yz:
      mean: -3.511166223456651
      stderr: 1.8940573021590401
      samples: 101
    zz:
      mean: -59.996501795888996
      stderr: 3.711838736225556
      samples: 101
  stress_kinetic:
    xx:
      mean: -0.007954803449417052
      stderr: 0.00041243370528323765
      samples: 101
    xy:
      mean: 0.0005091786138000066
      stderr: 0.00023068967449866638
      samples: 101
    xz:
      mean: -0.00028007554238272317
      stderr: 0.00018933359669152762
      samples: 101
    yy:
      mean: -0.0076043066433861585
      stderr: 0.00032965938015466284
      samples: 101
    yz:
      mean: -0.00025009112199010354
      stderr: 8.444529327646555e-05
      samples: 101
    zz:
      mean: -0.006359164136893956
      stderr: 0.0005354131996033374
      samples: 101
  stress_lubrication:
    xx:
      mean: -0.5470212301135965
      stderr: 0.09185407556787986
      samples: 101
    xy:
      mean: 3.2995320425944756
      stderr: 0.08702360196977771
      samples: 101
    xz:
      mean: -0.08111988343675242
      stderr: 0.09543824959570447
      samples: 101
    yy:
      mean: 0.3568522640894977
      stderr: 0.10693153069192582
      samples: 101
    yz:
      mean: 0.03826966774822095
      stderr: 0.05347897716011832
      samples: 101
    zz:
      mean: 0.26899329914460995
      stderr: 0.08108738548911236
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
      mean: -90.02062589570386
      stderr: 5.0310924258473255
      samples: 101
    xy:
      mean: 59.964388808627206
      stderr: 3.588696846009175
      samples: 101
    xz:
      mean: 1.0101911418171476
      stderr: 2.3551380562694173
      samples: 101
    yy:
      mean: -86.4299033513226
      stderr: 7.10147533491693
      samples: 101
    yz:
      mean: -3.4731466468304175
      stderr: 1.9294638629993934
      samples: 101
    zz:
      mean: -59.7338676608813
      stderr: 3.755078232532411
      samples: 101
run:
  dt: 2.2844240250228503e-06
  events: 101
  final_strain: 3.000001575469058
  output: /work/runs/hs-work/inertia/point-0006.h5
  particle_steps_per_second: 2392099.73916142
  particles: 500
  seed: 1
  status: complete
  steps: 1313242
  wall_seconds: 274.495661385

