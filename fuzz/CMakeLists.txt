# Fuzzing targets (issue 5). Two modes:
#  - TENTS_BUILD_FUZZ=ON with clang (scripts/build.sh fuzz): every library the targets link is
#    compiled with coverage instrumentation and ASan + UBSan, and each target is built twice:
#    fuzz_<target> (libFuzzer) and <target>_replay (the same entry point under replay_main).
#    ctest `fuzz.smoke.<target>` (label fuzz-smoke) runs each fuzzer for 30 s on a copy of its
#    corpus.
#  - otherwise (a normal build, any compiler): only the <target>_replay executables, and with
#    TENTS_BUILD_TESTS the ctest `fuzz.replay.<target>` (label fuzz) that replays the
#    regressions and the corpus, so that every past finding stays fixed.

set(TENTS_FUZZ_TARGETS
  gmsh_space gmsh_spacetime vtk_legacy vtu native_space native_spacetime slope off obj
  number orientation causal_face acute pitcher certifier causality_formulations coverage)

# The dictionary of each text target (fuzz/dict/<format>.dict); campaign.sh has the same map.
set(tents_dict_gmsh_space gmsh)
set(tents_dict_gmsh_spacetime gmsh)
set(tents_dict_vtk_legacy vtk)
set(tents_dict_vtu vtu)
set(tents_dict_native_space native)
set(tents_dict_native_spacetime native)
set(tents_dict_off off)
set(tents_dict_obj obj)
set(tents_dict_slope number)
set(tents_dict_number number)

set(TENTS_FUZZ_LIBS tents_kernel tents_meshes tents_certify tents_support)

set(tents_fuzzers OFF)
if(TENTS_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TENTS_BUILD_FUZZ needs clang (libFuzzer): use scripts/build.sh fuzz")
  endif()
  set(tents_fuzzers ON)
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # The libraries are defined in other directories; setting their options from here keeps
  # the fuzz flags out of every other build. INTERFACE link options reach everything that
  # links them (the CLI too), which then needs the sanitizer runtimes.
  # tents_kernel is an INTERFACE target over the per-layer libraries: instrument those.
  foreach(lib IN ITEMS tents_number tents_mesh tents_field tents_pitch tents_meshes
                       tents_certify tents_support)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${sanitizers})
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endforeach()
endif()

foreach(target IN LISTS TENTS_FUZZ_TARGETS)
  add_executable(${target}_replay fuzz_${target}.cpp replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE ${TENTS_FUZZ_LIBS})
  if(tents_fuzzers)
    target_compile_options(${target}_replay PRIVATE ${sanitizers})
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${target} PRIVATE ${TENTS_FUZZ_LIBS})
  endif()
endforeach()

# causality_formulations holds the certifier's own cone test (a private header of
# verify/certify) against the kernel's.
target_include_directories(causality_formulations_replay PRIVATE
                           ${PROJECT_SOURCE_DIR}/verify/certify/src)
if(tents_fuzzers)
  target_include_directories(fuzz_causality_formulations PRIVATE
                             ${PROJECT_SOURCE_DIR}/verify/certify/src)
endif()

set(corpus_dir ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(regression_dir ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

if(TENTS_BUILD_TESTS AND NOT tents_fuzzers)
  foreach(target IN LISTS TENTS_FUZZ_TARGETS)
    add_test(NAME fuzz.replay.${target}
             COMMAND ${target}_replay ${regression_dir}/${target} ${corpus_dir}/${target})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
  endforeach()
endif()

if(tents_fuzzers)
  # The top level enables testing only with TENTS_BUILD_TESTS; the smoke tests need it here.
  enable_testing()
  foreach(target IN LISTS TENTS_FUZZ_TARGETS)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/smoke/${target})
    set(dict_flag "")
    if(DEFINED tents_dict_${target})
      set(dict_flag -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${tents_dict_${target}}.dict)
    endif()
    # A copy of the corpus, so that the smoke run never writes into the source tree.
    add_test(NAME fuzz.smoke.${target}
             COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' && cp -R '${corpus_dir}/${target}/.' '${work}/' && exec \"$0\" \"$@\""
                     $<TARGET_FILE:fuzz_${target}> ${work} ${dict_flag} -max_total_time=30
                     -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/smoke/${target}-)
    set_tests_properties(fuzz.smoke.${target} PROPERTIES LABELS fuzz-smoke TIMEOUT 120)
    add_test(NAME fuzz.replay.${target}
             COMMAND ${target}_replay ${regression_dir}/${target} ${corpus_dir}/${target})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
  endforeach()
endif()
