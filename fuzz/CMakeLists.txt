# libFuzzer targets (docs/fuzzing.md): executables that link the project's libraries, built
# by the fuzz preset with clang, whose libraries carry the coverage instrumentation
# (-fsanitize=fuzzer-no-link) and the address and undefined-behaviour sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "THICKET_BUILD_FUZZERS needs clang (libFuzzer): cmake --preset fuzz")
endif()

set(THICKET_FUZZ_SHORT_SECONDS 20 CACHE STRING "Seconds of fuzzing per target in the default tests of the fuzz build")
set(THICKET_FUZZ_LONG_SECONDS 600 CACHE STRING "Seconds of fuzzing per target under the label fuzz-long")

# fuzz_<name> from fuzz_<name>.cpp, seeded from corpus/<name>/ (with the dictionary <name>.dict if
# there is one), with two tests:
#   fuzz.<name>       (label fuzz): every seed, then THICKET_FUZZ_SHORT_SECONDS of mutations;
#   fuzz.<name>.long  (label fuzz-long): THICKET_FUZZ_LONG_SECONDS, both jobs of the machine.
# A test fails on any crash, abort, sanitizer report, leak, input slower than TIMEOUT s, operator
# new beyond MALLOC_LIMIT_MB or memory use beyond that + 1 GB (a malloc beyond it returns NULL). The inputs it finds go to fuzz/work/<name>/ in the build tree (the
# committed corpus is read, never written); a failing input is fuzz/artifacts/<name>/crash-*.
function(thicket_add_fuzzer name)
  cmake_parse_arguments(arg "" "MAX_LEN;MALLOC_LIMIT_MB;TIMEOUT" "LIBRARIES" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES} thicket_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
  file(MAKE_DIRECTORY ${work} ${artifacts} ${CMAKE_CURRENT_BINARY_DIR}/tmp)
  set(dictionary)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dictionary -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  math(EXPR rss_limit "${arg_MALLOC_LIMIT_MB} + 1024")
  set(common -max_len=${arg_MAX_LEN} -timeout=${arg_TIMEOUT} -malloc_limit_mb=${arg_MALLOC_LIMIT_MB} -rss_limit_mb=${rss_limit}
             -print_final_stats=1 ${dictionary}
             -artifact_prefix=${artifacts}/ ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # allocator_may_return_null: a malloc that cannot be served returns NULL, as it does outside
  # the sanitizer. libhdf5 (C, not instrumented) mallocs what a damaged file claims (a string of
  # 40 GB, a local heap of 8 GiB) and reports the failure as an error, which thicket turns into a
  # message; an operator new that fails (thicket's own code) is still reported as out of memory.
  # max_allocation_size_mb: a single malloc beyond MALLOC_LIMIT_MB is refused (NULL) by the
  # sanitizer's allocator before libFuzzer's malloc hook would call it a finding. Outside the
  # sanitizer such a malloc is only address space (Linux overcommits) that libhdf5 frees when its
  # read past the end of the file fails (docs/fuzzing.md).
  set(environment "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}/tmp"
                  "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:max_allocation_size_mb=${arg_MALLOC_LIMIT_MB}:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/asan.supp"
                  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
                  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  add_test(NAME fuzz.${name} COMMAND ${target} -max_total_time=${THICKET_FUZZ_SHORT_SECONDS} ${common})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz ENVIRONMENT "${environment}"
                       TIMEOUT 300)
  math(EXPR long_timeout "${THICKET_FUZZ_LONG_SECONDS} + 600")
  add_test(NAME fuzz.${name}.long COMMAND ${target} -max_total_time=${THICKET_FUZZ_LONG_SECONDS} ${common})
  set_tests_properties(fuzz.${name}.long PROPERTIES LABELS fuzz-long ENVIRONMENT "${environment}"
                       TIMEOUT ${long_timeout})
endfunction()

thicket_add_fuzzer(scene_loader MAX_LEN 16384 MALLOC_LIMIT_MB 1024 TIMEOUT 10 LIBRARIES thicket::app)
# libhdf5 1.10 allocates and fills for a variable-length string what the file says it holds,
# before it reads it: up to 4 GiB (a 32-bit length), and tens of seconds under the sanitizer,
# for a damaged one. thicket checks that length against the file's size for a text dataset
# (Hdf5Input::read_text), but cannot for an attribute (docs/fuzzing.md), so the readers' limits
# are above that; thicket's own allocations stay far below.
thicket_add_fuzzer(readers MAX_LEN 65536 MALLOC_LIMIT_MB 4608 TIMEOUT 60 LIBRARIES thicket::app thicket::analysis HDF5::HDF5)
