# libFuzzer harnesses for docksim's readers (configure with the `fuzz` preset: clang, ASan, UBSan,
# -fsanitize=fuzzer-no-link on everything; the harnesses link -fsanitize=fuzzer). Seeds: the
# shipped files of each kind plus corpus/<target>/ (run_fuzz.sh). CTest label `fuzz`: a short run
# of every target from its seeds (CI's smoke run); long runs: bench/fuzz.sh.
set(docksim_fuzz_targets scenario vehicle mesh actions npz sweep)
# Seconds per target in the CTest smoke run (6 targets: about 30 s in all).
set(DOCKSIM_FUZZ_SMOKE_SECONDS 5 CACHE STRING "Seconds of fuzzing per target in the CTest label fuzz")

add_library(docksim_fuzz_input STATIC fuzz_input.cpp)
target_compile_definitions(docksim_fuzz_input PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(docksim_fuzz_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksim_fuzz_input PUBLIC docksim_flags)

foreach(t IN LISTS docksim_fuzz_targets)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(fuzz_${t} PRIVATE docksim_fuzz_input docksim)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  # The smoke run mutates a copy of the seeds (libFuzzer adds what it finds to the first
  # corpus directory), fails on any crash, leak, sanitizer report or input slower than 1 s. A fixed
  # -seed: CI repeats the same mutations (new finds are the long runs' job, bench/fuzz.sh).
  add_test(NAME fuzz_${t}_smoke
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
      LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp
      ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${t}> ${t} ${CMAKE_CURRENT_BINARY_DIR}/work/${t} -max_total_time=${DOCKSIM_FUZZ_SMOKE_SECONDS} -seed=1)
  set_tests_properties(fuzz_${t}_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
target_link_libraries(fuzz_npz PRIVATE docksim_rl)
target_link_libraries(fuzz_sweep PRIVATE docksim_sweep)
# Every input that once crashed a reader, replayed (no fuzzing) by its harness: regression/<target>/.
foreach(t IN LISTS docksim_fuzz_targets)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regression/${t})
    add_test(NAME fuzz_${t}_regression
      COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
        LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp $<TARGET_FILE:fuzz_${t}> -runs=0 -timeout=5
        ${CMAKE_CURRENT_SOURCE_DIR}/regression/${t})
    set_tests_properties(fuzz_${t}_regression PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
