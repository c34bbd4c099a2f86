coordination:
  Z:
    mean: 4.503003322259136
    stderr: 0.0336890837235622
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.9640088593576936
    stderr: 0.04258507165436222
    samples: 301
  Z_s0_s0:
    mean: 2.5158397327669157
    stderr: 0.034514758363562735
    samples: 301
  Z_s0_s1:
    mean: 1.4481691265907803
    stderr: 0.009517397174228599
    samples: 301
  Z_s1:
    mean: 5.9751822283929235
    stderr: 0.06150795450113059
    samples: 301
  Z_s1_s0:
    mean: 3.955447017404667
    stderr: 0.025995278849012437
    samples: 301
  Z_s1_s1:
    mean: 2.0197352109882467
    stderr: 0.024119017883417086
    samples: 301
  Z_sliding:
    mean: 2.2395481727574773
    stderr: 0.026979094838469043
    samples: 301
  Z_sticking:
    mean: 2.263455149501658
    stderr: 0.05881852082530362
    samples: 301
  Z_within_gap_min:
    mean: 5.251242524916943
    stderr: 0.014702196363381295
    samples: 301
  Z_without_rattlers:
    mean: 0.03304692366047181
    stderr: 0.02332880398166421
    samples: 301
  contacts:
    mean: 1125.750830564784
    stderr: 8.422270930890544
    samples: 301
  rattler_fraction:
    mean: 0.9951827242524918
    stderr: 0.0034011966986655594
    samples: 301
coordination_frictional:
  Z:
    mean: 4.503003322259136
    stderr: 0.0336890837235622
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 3.9640088593576936
    stderr: 0.04258507165436222
    samples: 301
  Z_s0_s0:
    mean: 2.5158397327669157
    stderr: 0.034514758363562735
    samples: 301
  Z_s0_s1:
    mean: 1.4481691265907803
    stderr: 0.009517397174228599
    samples: 301
  Z_s1:
    mean: 5.9751822283929235
    stderr: 0.06150795450113059
    samples: 301
  Z_s1_s0:
    mean: 3.955447017404667
    stderr: 0.025995278849012437
    samples: 301
  Z_s1_s1:
    mean: 2.0197352109882467
    stderr: 0.024119017883417086
    samples: 301
  Z_sliding:
    mean: 2.2395481727574773
    stderr: 0.026979094838469043
    samples: 301
  Z_sticking:
    mean: 2.263455149501658
    stderr: 0.05881852082530362
    samples: 301
  Z_within_gap_min:
    mean: 5.251242524916943
    stderr: 0.014702196363381295
    samples: 301
  Z_without_rattlers:
    mean: 4.755274891788308
    stderr: 0.03216654082444568
    samples: 301
  contacts:
    mean: 1125.750830564784
    stderr: 8.422270930890544
    samples: 301
  rattler_fraction:
    mean: 0.06520265780730898
    stderr: 0.0017258546599560034
    samples: 301
force_distribution:
  contacts:
    mean: 1123.360655737705
    stderr: 7.3095868538086775
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.4948027119838996
    stderr: 0.0077463812383882615
    samples: 61
  fraction_sticking:
    mean: 0.5051972880161005
    stderr: 0.0077463812383882615
    samples: 61
  mean_normal_force:
    mean: 11726.153413888744
    stderr: 2057.9429061934393
    samples: 61
  mean_tangential_force:
    mean: 1608.8429324074414
    stderr: 279.3257246623688
    samples: 61
  outside_fraction:
    mean: 0.0007426078022614204
    stderr: 0.00014238553923878503
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004926511714805281
    stderr: 0.00011676612037386935
    samples: 61
  theta_second_moment:
    mean: 1.8074172586577597
    stderr: 0.009170706535408817
    samples: 61
  theta_second_moment_run: 4.031390057183956
  underflow_fraction:
    mean: 0.00017552254640565415
    stderr: 5.872464853102944e-05
    samples: 61
force_distribution_contact:
  contacts:
    mean: 1123.360655737705
    stderr: 7.3095868538086775
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.4948027119838996
    stderr: 0.0077463812383882615
    samples: 61
  fraction_sticking:
    mean: 0.5051972880161005
    stderr: 0.0077463812383882615
    samples: 61
  mean_normal_force:
    mean: 11726.568157697151
    stderr: 2058.125930830048
    samples: 61
  mean_tangential_force:
    mean: 1608.8429324074414
    stderr: 279.3257246623688
    samples: 61
  outside_fraction:
    mean: 0.0005670852558557663
    stderr: 0.00013029988066835812
    samples: 61
  tangential_outside_fraction:
    mean: 0.0004926511714805281
    stderr: 0.00011676612037386935
    samples: 61
  theta_second_moment:
    mean: 1.8074086812850243
    stderr: 0.009172868122850222
    samples: 61
  theta_second_moment_run: 4.031598732241474
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1314.2622950819673
    stderr: 3.454939965968207
    samples: 61
  fraction_frictionless:
    mean: 0.14548448419017615
    stderr: 0.0038149302142938676
    samples: 61
  fraction_sliding:
    mean: 0.4221756170166498
    stderr: 0.00503913672179529
    samples: 61
  fraction_sticking:
    mean: 0.432339898793174
    stderr: 0.008075159828098788
    samples: 61
  mean_normal_force:
    mean: 10267.013264452647
    stderr: 1854.9368586739633
    samples: 61
  mean_tangential_force:
    mean: 1408.4040234441202
    stderr: 251.86432618997836
    samples: 61
  outside_fraction:
    mean: 0.08928506205168774
    stderr: 0.002721367877151507
    samples: 61
  tangential_outside_fraction:
    mean: 0.0017951520191890424
    stderr: 0.00019806701675633608
    samples: 61
  theta_second_moment:
    mean: 2.117163102690004
    stderr: 0.016929768170675732
    samples: 61
  theta_second_moment_run: 4.7167473767294945
  underflow_fraction:
    mean: 0.08730821340319615
    stderr: 0.002606346344126156
    samples: 61
mobilization:
  contacts:
    mean: 1123.360655737705
    stderr: 7.3095868538086775
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.4948027119838996
    stderr: 0.0077463812383882615
    samples: 61
  sliding_fraction:
    mean: 0.4948027119838996
    stderr: 0.0077463812383882615
    samples: 61
  sticking_fraction:
    mean: 0.5051972880161005
    stderr: 0.0077463812383882615
    samples: 61
physics:
  box: 8.59514 x 8.59514 x 8.59514 (Lees-Edwards offset 5.17618e-06)
  contact_stiffness: 74863179.0195936
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 7.48632e+07 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 7 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000130161 d_s (1.30161 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 588 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.47637e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.605"
rheology:
  N1:
    mean: 102.51221062863418
    stderr: 149.90021842874634
    samples: 301
  N2:
    mean: -844.9587884513359
    stderr: 211.89777790671002
    samples: 301
  eta_s:
    mean: 2989.011764050887
    stderr: 754.0949062507818
    samples: 301
  eta_s_contact:
    mean: 2979.1907723884915
    stderr: 754.1363409910443
    samples: 301
  eta_s_kinetic:
    mean: -0.0018442425251875417
    stderr: 0.0002266532434093817
    samples: 301
  eta_s_lubrication:
    mean: 7.31033590492034
    stderr: 0.1122795858445105
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.5124999999999924
    stderr: 4.3587154224694115e-15
    samples: 301
  max_overlap:
    mean: 0.0009457876261916009
    stderr: 0.00025580226685554397
    samples: 301
  mean_overlap:
    mean: 0.00015745425651196105
    stderr: 4.05387979881289e-05
    samples: 301
  particle_pressure:
    mean: 8416.735908654466
    stderr: 2247.2589527753385
    samples: 301
  shear_stress:
    mean: 2989.011764050887
    stderr: 754.0949062507818
    samples: 301
  stress_contact:
    xx:
      mean: -8629.28824146345
      stderr: 2268.5460856983395
      samples: 301
    xy:
      mean: 2979.1907723884915
      stderr: 754.1363409910443
      samples: 301
    xz:
      mean: 11.251234591975688
      stderr: 63.57267358612206
      samples: 301
    yy:
      mean: -8732.967943159376
      stderr: 2351.061098228124
      samples: 301
    yz:
      mean: 101.54782673245076
      stderr: 93.47553987185988
      samples: 301
    zz:
      mean: -7888.186490738936
      stderr: 2123.992284583578
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.026426407936708744
      stderr: 0.0007953016883355465
      samples: 301
    xy:
      mean: -0.0018442425251875417
      stderr: 0.0002266532434093817
      samples: 301
    xz:
      mean: -0.0002180416378521199
      stderr: 0.00018247770690679903
      samples: 301
    yy:
      mean: -0.025511771511686866
      stderr: 0.0012545070495707422
      samples: 301
    yz:
      mean: -0.0004291376126888023
      stderr: 0.00016028289739889479
      samples: 301
    zz:
      mean: -0.021425276882389915
      stderr: 0.0010164202151548899
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7326965144363753
      stderr: 0.1670284126020811
      samples: 301
    xy:
      mean: 7.31033590492034
      stderr: 0.1122795858445105
      samples: 301
    xz:
      mean: -0.046478294911568574
      stderr: 0.0920365047952895
      samples: 301
    yy:
      mean: 0.43387991643117724
      stderr: 0.1831116543304418
      samples: 301
    yz:
      mean: 0.03263254569910051
      stderr: 0.09232594901830145
      samples: 301
    zz:
      mean: 0.6071294526954082
      stderr: 0.1720268499397761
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
      mean: 1.5124999999999924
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
      mean: -8630.047364385828
      stderr: 2268.6335544979665
      samples: 301
    xy:
      mean: 2989.011764050887
      stderr: 754.0949062507818
      samples: 301
    xz:
      mean: 11.204538255426268
      stderr: 63.63539570314609
      samples: 301
    yy:
      mean: -8732.55957501445
      stderr: 2351.1306884979535
      samples: 301
    yz:
      mean: 101.58003014053709
      stderr: 93.47043583978393
      samples: 301
    zz:
      mean: -7887.600786563124
      stderr: 2124.013410226216
      samples: 301
run:
  dt: 3.71560936710063e-06
  events: 301
  final_strain: 7.000000602225893
  output: results/point-0024.h5
  particle_steps_per_second: 884642.0300862346
  particles: 500
  seed: 1
  status: complete
  steps: 1866145
  wall_seconds: 1054.745838731

