# libFuzzer targets (docs/fuzzing.md): executables that link the project's libraries, built
# by the fuzz preset with clang, whose libraries carry the coverage instrumentation
# (-fsanitize=fuzzer-no-link) and the address and undefined-behaviour sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "THICKET_BUILD_FUZZERS needs clang (libFuzzer): cmake --preset fuzz")
endif()

set(THICKET_FUZZ_SHORT_SECONDS 20 CACHE STRING "Seconds of fuzzing per target in the default tests of the fuzz build")
set(THICKET_FUZZ_LONG_SECONDS 600 CACHE STRING "Seconds of fuzzing per target under the label fuzz-long")

# fuzz_<name> from fuzz_<name>.cpp, seeded from corpus/<name>/, with two tests:
#   fuzz.<name>       (label fuzz): every seed, then THICKET_FUZZ_SHORT_SECONDS of mutations;
#   fuzz.<name>.long  (label fuzz-long): THICKET_FUZZ_LONG_SECONDS, both jobs of the machine.
# A test fails on any crash, abort, sanitizer report, leak, input slower than 10 s or
# allocation beyond 2 GB. The inputs it finds go to fuzz/work/<name>/ in the build tree (the
# committed corpus is read, never written); a failing input is fuzz/artifacts/<name>/crash-*.
function(thicket_add_fuzzer name max_len)
  set(target fuzz_${name})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${ARGN} thicket_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
  file(MAKE_DIRECTORY ${work} ${artifacts} ${CMAKE_CURRENT_BINARY_DIR}/tmp)
  set(common -max_len=${max_len} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
             -artifact_prefix=${artifacts}/ ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(environment "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}/tmp"
                  "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0"
                  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  add_test(NAME fuzz.${name} COMMAND ${target} -max_total_time=${THICKET_FUZZ_SHORT_SECONDS} ${common})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz ENVIRONMENT "${environment}"
                       TIMEOUT 300)
  math(EXPR long_timeout "${THICKET_FUZZ_LONG_SECONDS} + 600")
  add_test(NAME fuzz.${name}.long COMMAND ${target} -max_total_time=${THICKET_FUZZ_LONG_SECONDS} ${common})
  set_tests_properties(fuzz.${name}.long PROPERTIES LABELS fuzz-long ENVIRONMENT "${environment}"
                       TIMEOUT ${long_timeout})
endfunction()

thicket_add_fuzzer(scene_loader 16384 thicket::app)
thicket_add_fuzzer(readers 65536 thicket::app thicket::analysis)
