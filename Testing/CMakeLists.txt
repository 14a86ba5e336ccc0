add_library(slic_testing STATIC
  Common/RandomCases.cxx
  Common/Rays.cxx
  Common/ScheduleCheck.cxx
  Common/SyntheticScene.cxx
)
target_include_directories(slic_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Common)
target_link_libraries(slic_testing PUBLIC SLIC::slic)

# Tests that start mpiexec put ${SLIC_MPIEXEC_PREFLAGS} (MPIEXEC_PREFLAGS as a list) before the
# program; helpers that start it themselves read the same flags from SLIC_MPIEXEC_PREFLAGS.
set(SLIC_MPIEXEC_PREFLAGS_ENVIRONMENT "SLIC_MPIEXEC_PREFLAGS=${SLIC_MPIEXEC_PREFLAGS_WORDS}")
# Tests that render start with ${SLIC_NEEDS_DISPLAY} and carry SKIP_RETURN_CODE 77: without an X
# server (DISPLAY unset) ctest reports them as skipped, saying why.
set(SLIC_NEEDS_DISPLAY ${CMAKE_CURRENT_SOURCE_DIR}/Common/needs_display.sh)
set(SLIC_SKIPPED_WITHOUT_DISPLAY 77)

add_subdirectory(Unit)
add_subdirectory(MPI)
add_subdirectory(Performance)
add_subdirectory(Fuzz)
add_subdirectory(Downstream)
if(SLIC_ENABLE_VTK)
  add_subdirectory(Render)
  add_subdirectory(ParaView)
  # The examples' tests, registered beside the examples (the helpers above are set here).
  add_subdirectory(${PROJECT_SOURCE_DIR}/Documentation/Examples ${CMAKE_BINARY_DIR}/Documentation/Examples)
endif()
