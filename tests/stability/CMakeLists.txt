# Stability at the extremes of parameter space (docs/stability.md): each case runs real scenes
# through the `thicket` command and fails when a run is not stable, or when a scene that must be
# refused is not refused with a message naming the key and the limit.
# Fast cases (10-40 s each, label `stability`) are in the default suite; `ctest -L stability` runs
# them alone. The long ones carry `validation` too and are left out of the default suite with the
# other validation runs (`ctest -L validation`).
set(thicket_stability_fast
    friction_small friction_large stiff_contacts gap_min_tiny stokes_small stokes_large size_ratio_4
    two_spheres two_spheres_packed)
set(thicket_stability_long
    friction_small_jamming friction_large_jamming gap_min_tiny_long gap_min_tiny_implicit stokes_small_long large_system)

foreach(case IN LISTS thicket_stability_fast thicket_stability_long)
  add_test(NAME stability.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stability_runs.py ${case}
                   --thicket $<TARGET_FILE:thicket> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work/${case})
endforeach()
foreach(case IN LISTS thicket_stability_fast)
  set_tests_properties(stability.${case} PROPERTIES LABELS stability TIMEOUT 300)
endforeach()
foreach(case IN LISTS thicket_stability_long)
  set_tests_properties(stability.${case} PROPERTIES LABELS "validation;stability" TIMEOUT 3600)
endforeach()
