coordination:
  Z:
    mean: 2.217382059800664
    stderr: 0.017377483497493455
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.9457455113192816
    stderr: 0.015840343465937195
    samples: 301
  Z_s0_s0:
    mean: 1.262168001016648
    stderr: 0.012545348916033455
    samples: 301
  Z_s0_s1:
    mean: 0.6835775103026341
    stderr: 0.01645639627146329
    samples: 301
  Z_s1:
    mean: 2.9593147220707072
    stderr: 0.033716983145985015
    samples: 301
  Z_s1_s0:
    mean: 1.8670848415728656
    stderr: 0.04494806742802658
    samples: 301
  Z_s1_s1:
    mean: 1.0922298804978428
    stderr: 0.03181069056473101
    samples: 301
  Z_sliding:
    mean: 2.104172757475085
    stderr: 0.020717777416918135
    samples: 301
  Z_sticking:
    mean: 0.11320930232558118
    stderr: 0.004110799373705877
    samples: 301
  Z_within_gap_min:
    mean: 3.2250631229235873
    stderr: 0.03183529307001707
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 554.3455149501661
    stderr: 4.3443708743733715
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.217382059800664
    stderr: 0.017377483497493455
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 1.9457455113192816
    stderr: 0.015840343465937195
    samples: 301
  Z_s0_s0:
    mean: 1.262168001016648
    stderr: 0.012545348916033455
    samples: 301
  Z_s0_s1:
    mean: 0.6835775103026341
    stderr: 0.01645639627146329
    samples: 301
  Z_s1:
    mean: 2.9593147220707072
    stderr: 0.033716983145985015
    samples: 301
  Z_s1_s0:
    mean: 1.8670848415728656
    stderr: 0.04494806742802658
    samples: 301
  Z_s1_s1:
    mean: 1.0922298804978428
    stderr: 0.03181069056473101
    samples: 301
  Z_sliding:
    mean: 2.104172757475085
    stderr: 0.020717777416918135
    samples: 301
  Z_sticking:
    mean: 0.11320930232558118
    stderr: 0.004110799373705877
    samples: 301
  Z_within_gap_min:
    mean: 3.2250631229235873
    stderr: 0.03183529307001707
    samples: 301
  Z_without_rattlers:
    mean: 2.8028324740223622
    stderr: 0.012902625079373167
    samples: 301
  contacts:
    mean: 554.3455149501661
    stderr: 4.3443708743733715
    samples: 301
  rattler_fraction:
    mean: 0.3918671096345516
    stderr: 0.006354289102216791
    samples: 301
force_distribution:
  contacts:
    mean: 554.8524590163935
    stderr: 4.110243867140759
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9493098031983757
    stderr: 0.0026624522492680147
    samples: 61
  fraction_sticking:
    mean: 0.05069019680162444
    stderr: 0.002662452249268017
    samples: 61
  mean_normal_force:
    mean: 33.972228811341424
    stderr: 0.5711480630120034
    samples: 61
  mean_tangential_force:
    mean: 3.2700384363436608
    stderr: 0.05230618413086417
    samples: 61
  outside_fraction:
    mean: 0.004403533359454337
    stderr: 0.0004198872418384772
    samples: 61
  tangential_outside_fraction:
    mean: 0.0022946045868509173
    stderr: 0.00033126383547314145
    samples: 61
  theta_second_moment:
    mean: 1.9173506393234245
    stderr: 0.023601855810767118
    samples: 61
  theta_second_moment_run: 1.9491393462352613
  underflow_fraction:
    mean: 0.0017708027839691471
    stderr: 0.00022290088204835907
    samples: 61
force_distribution_contact:
  contacts:
    mean: 554.8524590163935
    stderr: 4.110243867140759
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.9493098031983757
    stderr: 0.0026624522492680147
    samples: 61
  fraction_sticking:
    mean: 0.05069019680162444
    stderr: 0.002662452249268017
    samples: 61
  mean_normal_force:
    mean: 33.963226328526574
    stderr: 0.5657282489445913
    samples: 61
  mean_tangential_force:
    mean: 3.2700384363436608
    stderr: 0.05230618413086417
    samples: 61
  outside_fraction:
    mean: 0.0026007121328622384
    stderr: 0.00036985425029136817
    samples: 61
  tangential_outside_fraction:
    mean: 0.0022946045868509173
    stderr: 0.00033126383547314145
    samples: 61
  theta_second_moment:
    mean: 1.9147844242525864
    stderr: 0.02410444336630251
    samples: 61
  theta_second_moment_run: 1.9466229011814833
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 806.5573770491803
    stderr: 6.0898454695161055
    samples: 61
  fraction_frictionless:
    mean: 0.3120878790121803
    stderr: 0.003351230498617044
    samples: 61
  fraction_sliding:
    mean: 0.6530448766003153
    stderr: 0.0035010442432425264
    samples: 61
  fraction_sticking:
    mean: 0.03486724438750418
    stderr: 0.0010746507883987314
    samples: 61
  mean_normal_force:
    mean: 23.458900801404496
    stderr: 0.47089535757713163
    samples: 61
  mean_tangential_force:
    mean: 2.251964750148343
    stderr: 0.04147113152673535
    samples: 61
  outside_fraction:
    mean: 0.21411761750931643
    stderr: 0.0034307647129946774
    samples: 61
  tangential_outside_fraction:
    mean: 0.009353060118358831
    stderr: 0.0006537450084002693
    samples: 61
  theta_second_moment:
    mean: 2.930922448059265
    stderr: 0.04603104689620032
    samples: 61
  theta_second_moment_run: 2.9647901565533257
  underflow_fraction:
    mean: 0.20396501256468422
    stderr: 0.0030203051433019706
    samples: 61
mobilization:
  contacts:
    mean: 554.8524590163935
    stderr: 4.110243867140759
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.9493098031983757
    stderr: 0.0026624522492680147
    samples: 61
  sliding_fraction:
    mean: 0.9493098031983757
    stderr: 0.0026624522492680147
    samples: 61
  sticking_fraction:
    mean: 0.05069019680162444
    stderr: 0.002662452249268017
    samples: 61
physics:
  box: 9.159 x 9.159 x 9.159 (Lees-Edwards offset 6.69404e-05)
  contact_stiffness: 317607.633313606
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 317608 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 1 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000118411 d_s"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 212 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 6.11084e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.5"
rheology:
  N1:
    mean: -1.3029844027839788
    stderr: 0.2145407525372827
    samples: 301
  N2:
    mean: -3.44562111416125
    stderr: 0.22721604185356703
    samples: 301
  eta_s:
    mean: 13.13531742626013
    stderr: 0.1418799740648547
    samples: 301
  eta_s_contact:
    mean: 6.852426488443568
    stderr: 0.14118127947367856
    samples: 301
  eta_s_kinetic:
    mean: 0.0006279455570159575
    stderr: 2.88689183170987e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.0322629922595326
    stderr: 0.03772014864613115
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.2499999999999998
    stderr: 1.2819751242557092e-16
    samples: 301
  max_overlap:
    mean: 0.0006882356518586255
    stderr: 1.5893102204724876e-05
    samples: 301
  mean_overlap:
    mean: 0.00010724982382544245
    stderr: 1.8931755071326188e-06
    samples: 301
  particle_pressure:
    mean: 9.661115831016472
    stderr: 0.24483222670225074
    samples: 301
  shear_stress:
    mean: 13.13531742626013
    stderr: 0.1418799740648547
    samples: 301
  stress_contact:
    xx:
      mean: -11.040698854596995
      stderr: 0.22806574144173825
      samples: 301
    xy:
      mean: 6.852426488443568
      stderr: 0.14118127947367856
      samples: 301
    xz:
      mean: -0.004781320371884022
      stderr: 0.10859725495550897
      samples: 301
    yy:
      mean: -10.576801024603085
      stderr: 0.29152288630701556
      samples: 301
    yz:
      mean: -0.005404767836340177
      stderr: 0.12438914946475556
      samples: 301
    zz:
      mean: -7.271126676484999
      stderr: 0.22391905463960055
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.002147122257817482
      stderr: 5.3981658237248e-05
      samples: 301
    xy:
      mean: 0.0006279455570159575
      stderr: 2.88689183170987e-05
      samples: 301
    xz:
      mean: -1.5319931877539538e-06
      stderr: 3.165659988859619e-05
      samples: 301
    yy:
      mean: -0.002369270393697796
      stderr: 7.990810328255401e-05
      samples: 301
    yz:
      mean: 1.6421068765298435e-05
      stderr: 2.2551560831346544e-05
      samples: 301
    zz:
      mean: -0.0013731185564204444
      stderr: 2.950196223666297e-05
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.6354664940714008
      stderr: 0.04457541316374686
      samples: 301
    xy:
      mean: 4.0322629922595326
      stderr: 0.03772014864613115
      samples: 301
    xz:
      mean: 0.013393134080384719
      stderr: 0.02472881108074484
      samples: 301
    yy:
      mean: 0.20384222685455372
      stderr: 0.056552054912962176
      samples: 301
    yz:
      mean: 0.007691516881445895
      stderr: 0.024887985710523478
      samples: 301
    zz:
      mean: 0.3427928410604325
      stderr: 0.04883468496799189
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
      mean: 1.2499999999999998
      stderr: 1.2819751242557092e-16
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
      mean: -11.678312470926203
      stderr: 0.25358033099558397
      samples: 301
    xy:
      mean: 13.13531742626013
      stderr: 0.1418799740648547
      samples: 301
    xz:
      mean: 0.008610281715312928
      stderr: 0.14200513699993908
      samples: 301
    yy:
      mean: -10.37532806814223
      stderr: 0.31937465889681593
      samples: 301
    yz:
      mean: 0.002303170113870991
      stderr: 0.14513633397765321
      samples: 301
    zz:
      mean: -6.929706953980982
      stderr: 0.23385288497008377
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0009.h5
  particle_steps_per_second: 2243381.6829388207
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 73.116403351

