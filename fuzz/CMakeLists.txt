# Fuzzing (docs/reliability.md, "Fuzzing"). Each target is one entry point,
# LLVMFuzzerTestOneInput in <target>_fuzzer.cpp, built two ways:
#  - GIG_BUILD_FUZZERS (clang only, make fuzz): gig_fuzz_<target>, a libFuzzer
#    binary, the whole tree compiled with -fsanitize=fuzzer-no-link;
#  - the normal build: gig_fuzz_replay_<target>, which ctest runs on every
#    input kept in fuzz/regressions/<target>/ and on its seeds (fuzz/corpus/<target>/,
#    the examples for config).
set(GIG_FUZZ_PLUGINS gig_csdp gig_sdpa gig_auto gig_subspace gig_concepts gig_mas_connectivity gig_jamming
    gig_events)
foreach(p gig_ipopt gig_markets)
  if(TARGET ${p})
    list(APPEND GIG_FUZZ_PLUGINS ${p})
  endif()
endforeach()

# gig_fuzz_target(<target> LIBS <targets...> [SEEDS <folders...>])
# SEEDS: further folders of inputs the replay runs (the seeds kept elsewhere).
function(gig_fuzz_target target)
  cmake_parse_arguments(F "" "" "LIBS;SEEDS" ${ARGN})
  set(entry ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzzer.cpp)
  if(GIG_BUILD_FUZZERS)
    add_executable(gig_fuzz_${target} ${entry})
    target_link_libraries(gig_fuzz_${target} PRIVATE ${F_LIBS})
    target_link_options(gig_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(gig_fuzz_${target} ${GIG_FUZZ_PLUGINS})
  endif()
  if(GIG_BUILD_TESTS)
    add_executable(gig_fuzz_replay_${target} replay_main.cpp ${entry})
    target_link_libraries(gig_fuzz_replay_${target} PRIVATE ${F_LIBS})
    add_dependencies(gig_fuzz_replay_${target} ${GIG_FUZZ_PLUGINS})
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    endif()
    list(APPEND inputs ${F_SEEDS})
    add_test(NAME FuzzRegressions.${target} COMMAND gig_fuzz_replay_${target} ${inputs})
    # A hang (an input that never returns) fails by the timeout.
    set_tests_properties(FuzzRegressions.${target} PROPERTIES ENVIRONMENT "GIG_PLUGIN_PATH=" TIMEOUT 300)
  endif()
endfunction()

gig_fuzz_target(config LIBS gig::framework SEEDS
  ${PROJECT_SOURCE_DIR}/examples/paper ${PROJECT_SOURCE_DIR}/examples/n_layer
  ${PROJECT_SOURCE_DIR}/examples/markets)
gig_fuzz_target(run_json LIBS gig_plot)
