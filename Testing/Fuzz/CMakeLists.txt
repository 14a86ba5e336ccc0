# The fuzz targets. With SLIC_BUILD_FUZZERS (clang) each links libFuzzer and `./slic fuzz` runs it;
# in every build each is also a replay program that ctest runs over the committed inputs: the
# seeds and every crash the fuzzers ever found (Testing/Fuzz/Inputs/<target>/).
set(fuzz_targets FuzzSchedule FuzzWireDecoding)
foreach(target IN LISTS fuzz_targets)
  if(SLIC_BUILD_FUZZERS)
    add_executable(${target} ${target}.cxx)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${target} PRIVATE slic_testing)
  endif()
  add_executable(${target}Replay ${target}.cxx FuzzReplay.cxx)
  target_link_libraries(${target}Replay PRIVATE slic_testing)
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Inputs/${target}/*)
  add_test(NAME unit.${target}.replay COMMAND ${target}Replay ${inputs})
  set_tests_properties(unit.${target}.replay PROPERTIES LABELS unit TIMEOUT 300)
endforeach()
