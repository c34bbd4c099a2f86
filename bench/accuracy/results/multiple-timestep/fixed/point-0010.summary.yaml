coordination:
  Z:
    mean: 3.6246777408637865
    stderr: 0.024224167813531136
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.141395711925639
    stderr: 0.0348904100759764
    samples: 301
  Z_s0_s0:
    mean: 1.9740391772416166
    stderr: 0.039459458177648836
    samples: 301
  Z_s0_s1:
    mean: 1.1673565346840222
    stderr: 0.009948332517301853
    samples: 301
  Z_s1:
    mean: 4.944686864679923
    stderr: 0.02269786030561234
    samples: 301
  Z_s1_s0:
    mean: 3.188451430554866
    stderr: 0.027172311203973766
    samples: 301
  Z_s1_s1:
    mean: 1.7562354341250557
    stderr: 0.018053426388027954
    samples: 301
  Z_sliding:
    mean: 0.8498205980066449
    stderr: 0.0061867365343129
    samples: 301
  Z_sticking:
    mean: 2.774857142857143
    stderr: 0.022238062597982423
    samples: 301
  Z_within_gap_min:
    mean: 4.561435215946843
    stderr: 0.014732866264739266
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 906.1694352159468
    stderr: 6.05604195338278
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.6246777408637865
    stderr: 0.024224167813531136
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.141395711925639
    stderr: 0.0348904100759764
    samples: 301
  Z_s0_s0:
    mean: 1.9740391772416166
    stderr: 0.039459458177648836
    samples: 301
  Z_s0_s1:
    mean: 1.1673565346840222
    stderr: 0.009948332517301853
    samples: 301
  Z_s1:
    mean: 4.944686864679923
    stderr: 0.02269786030561234
    samples: 301
  Z_s1_s0:
    mean: 3.188451430554866
    stderr: 0.027172311203973766
    samples: 301
  Z_s1_s1:
    mean: 1.7562354341250557
    stderr: 0.018053426388027954
    samples: 301
  Z_sliding:
    mean: 0.8498205980066449
    stderr: 0.0061867365343129
    samples: 301
  Z_sticking:
    mean: 2.774857142857143
    stderr: 0.022238062597982423
    samples: 301
  Z_within_gap_min:
    mean: 4.561435215946843
    stderr: 0.014732866264739266
    samples: 301
  Z_without_rattlers:
    mean: 4.05059012212033
    stderr: 0.014214366735054306
    samples: 301
  contacts:
    mean: 906.1694352159468
    stderr: 6.05604195338278
    samples: 301
  rattler_fraction:
    mean: 0.12945514950166107
    stderr: 0.0028441957274506716
    samples: 301
force_distribution:
  contacts:
    mean: 904.0819672131148
    stderr: 4.712690406175963
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.23536255586678165
    stderr: 0.003327378097580448
    samples: 61
  fraction_sticking:
    mean: 0.7646374441332187
    stderr: 0.0033273780975804474
    samples: 61
  mean_normal_force:
    mean: 6491.459838803539
    stderr: 836.480874057696
    samples: 61
  mean_tangential_force:
    mean: 1622.0815888785435
    stderr: 199.66260183334944
    samples: 61
  outside_fraction:
    mean: 0.001320653812175974
    stderr: 0.0001846265061825638
    samples: 61
  tangential_outside_fraction:
    mean: 0.00041772149541015064
    stderr: 0.00013109245894981747
    samples: 61
  theta_second_moment:
    mean: 1.7658280935906001
    stderr: 0.01060375697210448
    samples: 61
  theta_second_moment_run: 3.599041097055187
  underflow_fraction:
    mean: 0.0006974973277565891
    stderr: 0.0001200907206086142
    samples: 61
force_distribution_contact:
  contacts:
    mean: 904.0819672131148
    stderr: 4.712690406175963
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.23536255586678165
    stderr: 0.003327378097580448
    samples: 61
  fraction_sticking:
    mean: 0.7646374441332187
    stderr: 0.0033273780975804474
    samples: 61
  mean_normal_force:
    mean: 6493.317907876198
    stderr: 836.6379008898249
    samples: 61
  mean_tangential_force:
    mean: 1622.0815888785435
    stderr: 199.66260183334944
    samples: 61
  outside_fraction:
    mean: 0.0006231564844193847
    stderr: 0.00013136177392868772
    samples: 61
  tangential_outside_fraction:
    mean: 0.00041772149541015064
    stderr: 0.00013109245894981747
    samples: 61
  theta_second_moment:
    mean: 1.7651284130901894
    stderr: 0.0105886365189594
    samples: 61
  theta_second_moment_run: 3.5981621821313787
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1140.032786885246
    stderr: 2.695615144353013
    samples: 61
  fraction_frictionless:
    mean: 0.2071078920984868
    stderr: 0.003215543561284793
    samples: 61
  fraction_sliding:
    mean: 0.18620494374707566
    stderr: 0.0022224103736020765
    samples: 61
  fraction_sticking:
    mean: 0.6066871641544375
    stderr: 0.0046297105350048854
    samples: 61
  mean_normal_force:
    mean: 5260.716983336905
    stderr: 732.258343316982
    samples: 61
  mean_tangential_force:
    mean: 1313.2996921035967
    stderr: 174.8521302879917
    samples: 61
  outside_fraction:
    mean: 0.11696314962707911
    stderr: 0.002256797504863865
    samples: 61
  tangential_outside_fraction:
    mean: 0.0025017610805173124
    stderr: 0.00024437112790975176
    samples: 61
  theta_second_moment:
    mean: 2.2299560708818533
    stderr: 0.019024385121165634
    samples: 61
  theta_second_moment_run: 4.536864614797589
  underflow_fraction:
    mean: 0.1144976882958214
    stderr: 0.002128678153440955
    samples: 61
mobilization:
  contacts:
    mean: 904.0819672131148
    stderr: 4.712690406175963
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.23536255586678165
    stderr: 0.003327378097580448
    samples: 61
  sliding_fraction:
    mean: 0.23536255586678165
    stderr: 0.003327378097580448
    samples: 61
  sticking_fraction:
    mean: 0.7646374441332187
    stderr: 0.0033273780975804474
    samples: 61
physics:
  box: 8.7169 x 8.7169 x 8.7169 (Lees-Edwards offset 6.37093e-05)
  contact_damping: "damping ratio 0.184221, restitution 0.554979 (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")"
  contact_stiffness: 4.4e+07
  contact_time: 4.84661e-05 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  multiple_timestep: "r-RESPA (Tuckerman, Berne & Martyna 1992): contact, lubrication (touching pairs) on 5 substeps of 4.26757e-06 (at most 4.84661e-06) per step of 2.13378e-05; drag, lubrication (pairs apart) once per step"
  neighbour_list: Verlet list, skin 0.15, built 558 times so far
  packing: growth from random insertion with FIRE relaxation, seed 2, largest overlap 8.06218e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  substep_rule: "auto: safety 5 x 0.02 x the contact time t_c = pi sqrt(m_eff/k_n) (of the terms on the substeps: contact, the touching pairs of the lubrication)"
  substeps: 5
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.58"
rheology:
  N1:
    mean: 41.89237008857145
    stderr: 58.17701093520262
    samples: 301
  N2:
    mean: -573.5623223898154
    stderr: 93.95890449174976
    samples: 301
  eta_s:
    mean: 1598.7404735813734
    stderr: 208.3190038671159
    samples: 301
  eta_s_contact:
    mean: 1590.968842994975
    stderr: 208.35322341984372
    samples: 301
  eta_s_kinetic:
    mean: -0.004080430427893858
    stderr: 0.00027574003667253536
    samples: 301
  eta_s_lubrication:
    mean: 5.325711016824914
    stderr: 0.12651721900253793
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4499999999999926
    stderr: 3.9741228851926985e-15
    samples: 301
  max_overlap:
    mean: 0.0008874227269527553
    stderr: 0.0001258428407299052
    samples: 301
  mean_overlap:
    mean: 0.00015621582398395907
    stderr: 2.070121937924532e-05
    samples: 301
  particle_pressure:
    mean: 3766.7638676445004
    stderr: 539.9856267269386
    samples: 301
  shear_stress:
    mean: 1598.7404735813734
    stderr: 208.3190038671159
    samples: 301
  stress_contact:
    xx:
      mean: -3929.4437343217232
      stderr: 549.5707144050767
      samples: 301
    xy:
      mean: 1590.968842994975
      stderr: 208.35322341984372
      samples: 301
    xz:
      mean: -12.270221939427632
      stderr: 28.77054612341886
      samples: 301
    yy:
      mean: -3972.4996702024805
      stderr: 580.4302664788512
      samples: 301
    yz:
      mean: -13.226771189872487
      stderr: 21.242337457721096
      samples: 301
    zz:
      mean: -3399.0395499388655
      stderr: 491.3286905183291
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.03224895610915915
      stderr: 0.0015736359677816659
      samples: 301
    xy:
      mean: -0.004080430427893858
      stderr: 0.00027574003667253536
      samples: 301
    xz:
      mean: 9.551412001843729e-06
      stderr: 0.00025416293378368313
      samples: 301
    yy:
      mean: -0.031087577012234104
      stderr: 0.001343725737165218
      samples: 301
    yz:
      mean: 0.0001224117915574157
      stderr: 0.0002644227909098002
      samples: 301
    zz:
      mean: -0.026913545205163196
      stderr: 0.0011702288464335553
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.5470784375630812
      stderr: 0.18362135573082836
      samples: 301
    xy:
      mean: 5.325711016824914
      stderr: 0.12651721900253793
      samples: 301
    xz:
      mean: -0.05851956602565241
      stderr: 0.120572483741091
      samples: 301
    yy:
      mean: 0.6153259755281402
      stderr: 0.2056230045975554
      samples: 301
    yz:
      mean: -0.04341005529116455
      stderr: 0.11590085419129847
      samples: 301
    zz:
      mean: 0.7133540699228292
      stderr: 0.19183763469988466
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
      mean: 1.4499999999999926
      stderr: 3.9741228851926985e-15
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
      mean: -3930.023061715392
      stderr: 549.4813372086903
      samples: 301
    xy:
      mean: 1598.7404735813734
      stderr: 208.3190038671159
      samples: 301
    xz:
      mean: -12.328731954041293
      stderr: 28.77730701370569
      samples: 301
    yy:
      mean: -3971.915431803963
      stderr: 580.3009777556478
      samples: 301
    yz:
      mean: -13.27005883337206
      stderr: 21.238046054073823
      samples: 301
    zz:
      mean: -3398.353109414145
      stderr: 491.2491791907393
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: build/multiple-timestep-fixed/point-0010.h5
  particle_steps_per_second: 675032.6411020611
  particles: 500
  seed: 2
  status: complete
  steps: 328056
  wall_seconds: 242.992694001

