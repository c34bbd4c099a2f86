coordination:
  Z:
    mean: 3.3839601328903637
    stderr: 0.03315901722504272
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.954250857796416
    stderr: 0.040786502428588965
    samples: 301
  Z_s0_s0:
    mean: 1.894050796071383
    stderr: 0.025493359973625045
    samples: 301
  Z_s0_s1:
    mean: 1.0602000617250327
    stderr: 0.01628427071893966
    samples: 301
  Z_s1:
    mean: 4.557643675311151
    stderr: 0.04863713773926754
    samples: 301
  Z_s1_s0:
    mean: 2.8957703178459884
    stderr: 0.04447793345620835
    samples: 301
  Z_s1_s1:
    mean: 1.661873357465166
    stderr: 0.02849078334186194
    samples: 301
  Z_sliding:
    mean: 3.004066445182722
    stderr: 0.022291648162343056
    samples: 301
  Z_sticking:
    mean: 0.37989368770764115
    stderr: 0.012206057399083373
    samples: 301
  Z_within_gap_min:
    mean: 4.386445182724256
    stderr: 0.02705990819716288
    samples: 301
  Z_without_rattlers:
    mean: 0
    stderr: 0
    samples: 301
  contacts:
    mean: 845.9900332225914
    stderr: 8.289754306260685
    samples: 301
  rattler_fraction:
    mean: 1
    stderr: 0
    samples: 301
coordination_frictional:
  Z:
    mean: 3.3839601328903637
    stderr: 0.03315901722504272
    samples: 301
  Z_frictionless:
    mean: 0
    stderr: 0
    samples: 301
  Z_s0:
    mean: 2.954250857796416
    stderr: 0.040786502428588965
    samples: 301
  Z_s0_s0:
    mean: 1.894050796071383
    stderr: 0.025493359973625045
    samples: 301
  Z_s0_s1:
    mean: 1.0602000617250327
    stderr: 0.01628427071893966
    samples: 301
  Z_s1:
    mean: 4.557643675311151
    stderr: 0.04863713773926754
    samples: 301
  Z_s1_s0:
    mean: 2.8957703178459884
    stderr: 0.04447793345620835
    samples: 301
  Z_s1_s1:
    mean: 1.661873357465166
    stderr: 0.02849078334186194
    samples: 301
  Z_sliding:
    mean: 3.004066445182722
    stderr: 0.022291648162343056
    samples: 301
  Z_sticking:
    mean: 0.37989368770764115
    stderr: 0.012206057399083373
    samples: 301
  Z_within_gap_min:
    mean: 4.386445182724256
    stderr: 0.02705990819716288
    samples: 301
  Z_without_rattlers:
    mean: 3.770000291129902
    stderr: 0.024769253997214868
    samples: 301
  contacts:
    mean: 845.9900332225914
    stderr: 8.289754306260685
    samples: 301
  rattler_fraction:
    mean: 0.1505116279069768
    stderr: 0.0058216822619443906
    samples: 301
force_distribution:
  contacts:
    mean: 846.672131147541
    stderr: 7.222536361458127
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.8889888180907038
    stderr: 0.00224716076624883
    samples: 61
  fraction_sticking:
    mean: 0.11101118190929625
    stderr: 0.0022471607662488285
    samples: 61
  mean_normal_force:
    mean: 135.12519589899455
    stderr: 5.279502505924014
    samples: 61
  mean_tangential_force:
    mean: 12.440582164626935
    stderr: 0.5572957390171974
    samples: 61
  outside_fraction:
    mean: 0.0033211256520353665
    stderr: 0.0003556934202700087
    samples: 61
  tangential_outside_fraction:
    mean: 0.0015993971352062735
    stderr: 0.00025603278589173787
    samples: 61
  theta_second_moment:
    mean: 1.9054321363490636
    stderr: 0.018550160170486787
    samples: 61
  theta_second_moment_run: 1.9987228570463094
  underflow_fraction:
    mean: 0.0012402680919231537
    stderr: 0.00017114376854369755
    samples: 61
force_distribution_contact:
  contacts:
    mean: 846.672131147541
    stderr: 7.222536361458127
    samples: 61
  fraction_frictionless:
    mean: 0
    stderr: 0
    samples: 61
  fraction_sliding:
    mean: 0.8889888180907038
    stderr: 0.00224716076624883
    samples: 61
  fraction_sticking:
    mean: 0.11101118190929625
    stderr: 0.0022471607662488285
    samples: 61
  mean_normal_force:
    mean: 135.13019936482803
    stderr: 5.273496093329263
    samples: 61
  mean_tangential_force:
    mean: 12.440582164626935
    stderr: 0.5572957390171974
    samples: 61
  outside_fraction:
    mean: 0.002080857560112213
    stderr: 0.0003868506612851984
    samples: 61
  tangential_outside_fraction:
    mean: 0.0015993971352062735
    stderr: 0.00025603278589173787
    samples: 61
  theta_second_moment:
    mean: 1.905559103903958
    stderr: 0.018644885169733547
    samples: 61
  theta_second_moment_run: 1.9990024436667526
  underflow_fraction:
    mean: 0
    stderr: 0
    samples: 61
force_distribution_within_gap_min:
  contacts:
    mean: 1097.2459016393443
    stderr: 5.884061623547645
    samples: 61
  fraction_frictionless:
    mean: 0.22868983485195793
    stderr: 0.00300877165353701
    samples: 61
  fraction_sliding:
    mean: 0.6855150346521409
    stderr: 0.0025043263848266227
    samples: 61
  fraction_sticking:
    mean: 0.08579513049590093
    stderr: 0.0019088157268537518
    samples: 61
  mean_normal_force:
    mean: 104.65067194465739
    stderr: 5.571227403544578
    samples: 61
  mean_tangential_force:
    mean: 9.633077909714753
    stderr: 0.4927323773609657
    samples: 61
  outside_fraction:
    mean: 0.15785591272179328
    stderr: 0.002690961192058588
    samples: 61
  tangential_outside_fraction:
    mean: 0.005672124819004044
    stderr: 0.0004898762704377293
    samples: 61
  theta_second_moment:
    mean: 2.5098364799843202
    stderr: 0.02989398086735492
    samples: 61
  theta_second_moment_run: 2.619658059976163
  underflow_fraction:
    mean: 0.15124423934949116
    stderr: 0.0025012228315488354
    samples: 61
mobilization:
  contacts:
    mean: 846.672131147541
    stderr: 7.222536361458127
    samples: 61
  frictional_fraction:
    mean: 1
    stderr: 0
    samples: 61
  mobilized_fraction:
    mean: 0.8889888180907038
    stderr: 0.00224716076624883
    samples: 61
  sliding_fraction:
    mean: 0.8889888180907038
    stderr: 0.00224716076624883
    samples: 61
  sticking_fraction:
    mean: 0.11101118190929625
    stderr: 0.0022471607662488285
    samples: 61
physics:
  box: 8.76758 x 8.76758 x 8.76758 (Lees-Edwards offset 6.40796e-05)
  contact_stiffness: 1.0e+06
  contact_stiffness_jammed: 0
  contact_stiffness_rule: "auto: k_n 1e+06 holds the mean overlap at 0.0001 d_s (within 25%), set from 1e+06 in 0 changes over 10 windows of strain 0.1 until strain 1; the last window measured 0.000130027 d_s (1.30027 x the target; k_n was rescaled from it for the rest of the run)"
  contact_time: 0.000321488 (contact time t_c = pi sqrt(m_eff/k_n))
  density: "0.04"
  drag_time: 0.00222222 (drag time m/(3 pi eta_f d))
  fluid_stress: isolated-particle stresslet 5 phi eta_f E_inf and solvent 2 eta_f E_inf (a hydrodynamic term is present)
  force_terms: contact, drag, lubrication
  lubrication_time: 4.26757e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  neighbour_list: Verlet list, skin 0.15, built 287 times so far
  packing: growth from random insertion with FIRE relaxation, seed 1, largest overlap 9.22867e-05 of a diameter
  particles: 500 (366 of d = 1, 134 of d = 1.4)
  stokes_number: "0.04"
  threads: 1 (OpenMP; bitwise reproducible for a fixed thread count)
  timestep: "2.13378e-05"
  timestep_changes: 0 changes
  timestep_limit: 2.13378e-05 (viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1)
  timestep_rule: "auto: safety 5 x 0.1 x the viscous time tau_v = m_eff/(squeeze + log squeeze resistance at h_min) of the pair d = 1 with d = 1; adapting: halved while a particle moves more than 0.01 of its diameter per step relative to the flow, down to 2^-10 of it"
  volume_fraction: "0.57"
rheology:
  N1:
    mean: -1.910154512050936
    stderr: 0.9016631220992825
    samples: 301
  N2:
    mean: -11.880758873688789
    stderr: 0.8094926686078274
    samples: 301
  eta_s:
    mean: 44.810163536144806
    stderr: 1.2262017337288469
    samples: 301
  eta_s_contact:
    mean: 36.01929940680027
    stderr: 1.239385687651597
    samples: 301
  eta_s_kinetic:
    mean: 0.0008645885201364731
    stderr: 5.4775855923146646e-05
    samples: 301
  eta_s_lubrication:
    mean: 6.364999540824386
    stderr: 0.04186722407537555
    samples: 301
  eta_s_solvent:
    mean: 1
    stderr: 0
    samples: 301
  eta_s_stresslet:
    mean: 1.4250000000000074
    stderr: 4.6151104473205536e-15
    samples: 301
  max_overlap:
    mean: 0.000893652008432778
    stderr: 3.6381687520208926e-05
    samples: 301
  mean_overlap:
    mean: 0.0001353137315929251
    stderr: 4.426211936578291e-06
    samples: 301
  particle_pressure:
    mean: 66.89755267415839
    stderr: 2.684769654555911
    samples: 301
  shear_stress:
    mean: 44.810163536144806
    stderr: 1.2262017337288469
    samples: 301
  stress_contact:
    xx:
      mean: -71.36914395180705
      stderr: 4.031857380174598
      samples: 301
    xy:
      mean: 36.01929940680027
      stderr: 1.239385687651597
      samples: 301
    xz:
      mean: 0.04841195311927234
      stderr: 0.5257584693111166
      samples: 301
    yy:
      mean: -70.49274042544828
      stderr: 2.7014272968663
      samples: 301
    yz:
      mean: 0.5278895596225782
      stderr: 1.0806472649018553
      samples: 301
    zz:
      mean: -58.792172970720706
      stderr: 2.4664812927423347
      samples: 301
  stress_kinetic:
    xx:
      mean: -0.00553615244464609
      stderr: 0.0001301655484316806
      samples: 301
    xy:
      mean: 0.0008645885201364731
      stderr: 5.4775855923146646e-05
      samples: 301
    xz:
      mean: -5.019685961886827e-05
      stderr: 5.015774105204989e-05
      samples: 301
    yy:
      mean: -0.005806640982607884
      stderr: 0.00021526071063920077
      samples: 301
    yz:
      mean: 8.232352045527484e-05
      stderr: 8.955116229412177e-05
      samples: 301
    zz:
      mean: -0.004181155146934592
      stderr: 0.00017365980097365947
      samples: 301
  stress_lubrication:
    xx:
      mean: -0.7565618691702736
      stderr: 0.09447242562257294
      samples: 301
    xy:
      mean: 6.364999540824386
      stderr: 0.04186722407537555
      samples: 301
    xz:
      mean: -0.03038317995673297
      stderr: 0.041075001449075006
      samples: 301
    yy:
      mean: 0.2774596050598066
      stderr: 0.07715138900821106
      samples: 301
    yz:
      mean: 0.005400401260883961
      stderr: 0.05614721072161793
      samples: 301
    zz:
      mean: 0.45602553818543107
      stderr: 0.08951566232012269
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
      mean: 1.4250000000000074
      stderr: 4.6151104473205536e-15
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
      mean: -72.13124197342194
      stderr: 2.899322463743605
      samples: 301
    xy:
      mean: 44.810163536144806
      stderr: 1.2262017337288469
      samples: 301
    xz:
      mean: 0.017978576302920286
      stderr: 0.5466484584598718
      samples: 301
    yy:
      mean: -70.22108746137107
      stderr: 2.7397816475866525
      samples: 301
    yz:
      mean: 0.5333722844039173
      stderr: 1.1285608885872778
      samples: 301
    zz:
      mean: -58.340328587682215
      stderr: 2.4941939054288746
      samples: 301
run:
  dt: 2.1337842650937596e-05
  events: 301
  final_strain: 7.0000073086959835
  output: results/point-0011.h5
  particle_steps_per_second: 968815.0956342088
  particles: 500
  seed: 1
  status: complete
  steps: 328056
  wall_seconds: 169.307849082

