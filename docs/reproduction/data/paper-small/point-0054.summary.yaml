coordination:
  Z:
    mean: 2.9341528239202654
    stderr: 0.023966338061579783
    samples: 301
  Z_frictionless:
    mean: 1.136916943521595
    stderr: 0.051003953864166555
    samples: 301
  Z_s0:
    mean: 2.5387687671332357
    stderr: 0.02330221569070238
    samples: 301
  Z_s0_s0:
    mean: 1.5752591543670476
    stderr: 0.01933831376162034
    samples: 301
  Z_s0_s1:
    mean: 0.963509612766189
    stderr: 0.009430153727706834
    samples: 301
  Z_s1:
    mean: 4.014082411860963
    stderr: 0.032147461379898955
    samples: 301
  Z_s1_s0:
    mean: 2.631675509495713
    stderr: 0.025756987047318592
    samples: 301
  Z_s1_s1:
    mean: 1.3824069023652503
    stderr: 0.018505933966736398
    samples: 301
  Z_sliding:
    mean: 0.31756810631229204
    stderr: 0.01959399857987033
    samples: 301
  Z_sticking:
    mean: 1.4796677740863784
    stderr: 0.050434726258593285
    samples: 301
  Z_within_gap_min:
    mean: 3.903614617940198
    stderr: 0.017731147641194593
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 733.5382059800664
    stderr: 5.991584515394942
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 2.9341528239202654
    stderr: 0.023966338061579783
    samples: 301
  Z_frictionless:
    mean: 1.136916943521595
    stderr: 0.051003953864166555
    samples: 301
  Z_s0:
    mean: 2.5387687671332357
    stderr: 0.02330221569070238
    samples: 301
  Z_s0_s0:
    mean: 1.5752591543670476
    stderr: 0.01933831376162034
    samples: 301
  Z_s0_s1:
    mean: 0.963509612766189
    stderr: 0.009430153727706834
    samples: 301
  Z_s1:
    mean: 4.014082411860963
    stderr: 0.032147461379898955
    samples: 301
  Z_s1_s0:
    mean: 2.631675509495713
    stderr: 0.025756987047318592
    samples: 301
  Z_s1_s1:
    mean: 1.3824069023652503
    stderr: 0.018505933966736398
    samples: 301
  Z_sliding:
    mean: 0.31756810631229204
    stderr: 0.01959399857987033
    samples: 301
  Z_sticking:
    mean: 1.4796677740863784
    stderr: 0.050434726258593285
    samples: 301
  Z_within_gap_min:
    mean: 3.903614617940198
    stderr: 0.017731147641194593
    samples: 301
  Z_without_rattlers:
    mean: 3.427954781517478
    stderr: 0.020532378252988214
    samples: 301
  contacts:
    mean: 733.5382059800664
    stderr: 5.991584515394942
    samples: 301
  rattler_fraction:
    mean: 0.21648504983388703
    stderr: 0.004597398864349412
    samples: 301
force_distribution:
  contacts:
    mean: 731.9344262295082
    stderr: 6.164959288034664
    samples: 61
  fraction_frictionless:
    mean: 0.40039722785287785
    stderr: 0.025684008026613886
    samples: 61
  fraction_sliding:
    mean: 0.10408720248930639
    stderr: 0.007147914028623039
    samples: 61
  fraction_sticking:
    mean: 0.4955155696578157
    stderr: 0.01695594588278049
    samples: 61
  mean_normal_force:
    mean: 250.0620899290122
    stderr: 18.753853824364487
    samples: 61
  mean_tangential_force:
    mean: 62.26157246001142
    stderr: 5.182945721343172
    samples: 61
  outside_fraction:
    mean: 0.003703968865339381
    stderr: 0.0005708996290753576
    samples: 61
  tangential_outside_fraction:
    mean: 0.006482995913758063
    stderr: 0.0014967420688687906
    samples: 61
  theta_second_moment:
    mean: 2.0175782772636035
    stderr: 0.02155733621069388
    samples: 61
  theta_second_moment_run: 2.25626722835486
  underflow_fraction:
    mean: 0.0017535356020933035
    stderr: 0.0002292540470553433
    samples: 61
force_distribution_contact:
  contacts:
    mean: 731.9344262295082
    stderr: 6.164959288034664
    samples: 61
  fraction_frictionless:
    mean: 0.40039722785287785
    stderr: 0.025684008026613886
    samples: 61
  fraction_sliding:
    mean: 0.10408720248930639
    stderr: 0.007147914028623039
    samples: 61
  fraction_sticking:
    mean: 0.4955155696578157
    stderr: 0.01695594588278049
    samples: 61
  mean_normal_force:
    mean: 250.0928141652567
    stderr: 18.77248670945302
    samples: 61
  mean_tangential_force:
    mean: 62.26157246001142
    stderr: 5.182945721343172
    samples: 61
  outside_fraction:
    mean: 0.0019504332632460783
    stderr: 0.00038889753979165856
    samples: 61
  tangential_outside_fraction:
    mean: 0.006482995913758063
    stderr: 0.0014967420688687906
    samples: 61
  theta_second_moment:
    mean: 2.0170439791703805
    stderr: 0.021444680011080023
    samples: 61
  theta_second_moment_run: 2.2560460143808867
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 976.1639344262295
    stderr: 4.695458280842236
    samples: 61
  fraction_frictionless:
    mean: 0.547382009713695
    stderr: 0.021374873507096298
    samples: 61
  fraction_sliding:
    mean: 0.07877440550175595
    stderr: 0.005722129800640127
    samples: 61
  fraction_sticking:
    mean: 0.3738435847845492
    stderr: 0.014099559913701223
    samples: 61
  mean_normal_force:
    mean: 189.67471001054966
    stderr: 14.99471311084549
    samples: 61
  mean_tangential_force:
    mean: 47.3026522278993
    stderr: 4.113962675388131
    samples: 61
  outside_fraction:
    mean: 0.16464217163938571
    stderr: 0.003310038442215094
    samples: 61
  tangential_outside_fraction:
    mean: 0.016149281812120896
    stderr: 0.0027404883900811624
    samples: 61
  theta_second_moment:
    mean: 2.733354740323237
    stderr: 0.045468558551958596
    samples: 61
  theta_second_moment_run: 3.02309848640221
  underflow_fraction:
    mean: 0.1562012138071104
    stderr: 0.0028747612838929057
    samples: 61
mobilization:
  contacts:
    mean: 731.9344262295082
    stderr: 6.164959288034664
    samples: 61
  frictional_fraction:
    mean: 0.5996027721471222
    stderr: 0.025684008026613886
    samples: 61
  mobilized_fraction:
    mean: 0.10408720248930639
    stderr: 0.007147914028623039
    samples: 61
  sliding_fraction:
    mean: 0.10408720248930639
    stderr: 0.007147914028623039
    samples: 61
  sticking_fraction:
    mean: 0.4955155696578157
    stderr: 0.01695594588278049
    samples: 61
physics:
  box: 8.92703 x 8.92703 x 8.92703 (Lees-Edwards offset 5.74617e-05)
  contact_stiffness: 1064971.515941244
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1.06497e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 2.39904e-05 d_s (0.239904 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 316 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 8.64998e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.54"
rheology:
  N1:
    mean: -8.719561519115173
    stderr: 2.9109398065273986
    samples: 301
  N2:
    mean: -24.47229230436843
    stderr: 1.9966499546915035
    samples: 301
  eta_s:
    mean: 70.74237996911096
    stderr: 3.5170984704755406
    samples: 301
  eta_s_contact:
    mean: 63.550015403151555
    stderr: 3.5470771139601935
    samples: 301
  eta_s_kinetic:
    mean: 0.0006387952897521613
    stderr: 6.44074472456772e-05
    samples: 301
  eta_s_lubrication:
    mean: 4.8417257706696955
    stderr: 0.048733768176305474
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.3500000000000059
    stderr: 3.589530347915986e-15
    samples: 301
  max_overlap:
    mean: 0.0014832891339645867
    stderr: 8.438046390039558e-05
    samples: 301
  mean_overlap:
    mean: 0.00023853463077126643
    stderr: 1.3826767354620082e-05
    samples: 301
  particle_pressure:
    mean: 103.89666473842857
    stderr: 6.634197926712571
    samples: 301
  shear_stress:
    mean: 70.74237996911096
    stderr: 3.5170984704755406
    samples: 301
  stress_contact:
    xx:
      mean: -117.1203780716418
      stderr: 7.137173861463339
      samples: 301
    xy:
      mean: 63.550015403151555
      stderr: 3.5470771139601935
      samples: 301
    xz:
      mean: 1.8940406451084513
      stderr: 0.6371902747658577
      samples: 301
    yy:
      mean: -109.52296977867185
      stderr: 7.150171635400408
      samples: 301
    yz:
      mean: 0.2740645563946859
      stderr: 0.5659346258171085
      samples: 301
    zz:
      mean: -85.04337204179767
      stderr: 5.773695279119822
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.00787027629183238
      stderr: 0.00026945046376669846
      samples: 301
    xy:
      mean: 0.0006387952897521613
      stderr: 6.44074472456772e-05
      samples: 301
    xz:
      mean: 0.00015258422442313469
      stderr: 6.894002086142443e-05
      samples: 301
    yy:
      mean: -0.0075687281063208595
      stderr: 0.00030038469964268065
      samples: 301
    yz:
      mean: -1.646063229342451e-05
      stderr: 8.451748666171833e-05
      samples: 301
    zz:
      mean: -0.005784882295355427
      stderr: 0.00021552762951056084
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7388881713611519
      stderr: 0.0811454028383599
      samples: 301
    xy:
      mean: 4.8417257706696955
      stderr: 0.048733768176305474
      samples: 301
    xz:
      mean: 0.0038747071041445812
      stderr: 0.04723935373968045
      samples: 301
    yy:
      mean: 0.3829635065985086
      stderr: 0.11379936972294168
      samples: 301
    yz:
      mean: -0.013887761989441182
      stderr: 0.037636995646176355
      samples: 301
    zz:
      mean: 0.37387422828181144
      stderr: 0.09783468254262397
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
      mean: 1.3500000000000059
      stderr: 3.589530347915986e-15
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
      mean: -117.8671365192947
      stderr: 7.137349582537523
      samples: 301
    xy:
      mean: 70.74237996911096
      stderr: 3.5170984704755406
      samples: 301
    xz:
      mean: 1.8980679364370188
      stderr: 0.6533326669189257
      samples: 301
    yy:
      mean: -109.14757500017966
      stderr: 7.167206449217204
      samples: 301
    yz:
      mean: 0.2601603337729513
      stderr: 0.5762137305804418
      samples: 301
    zz:
      mean: -84.67528269581118
      stderr: 5.754520381229023
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.000006436822398
  output: results/point-0054.h5
  particle_steps_per_second: 1427886.5605335687
  particles: 500
  seed: 1
  status: complete
  steps: 332918
  wall_seconds: 116.577187993

