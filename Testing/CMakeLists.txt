add_library(slic_testing STATIC
  Common/RandomCases.cxx
  Common/Rays.cxx
  Common/ScheduleCheck.cxx
  Common/SyntheticScene.cxx
)
target_include_directories(slic_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Common)
target_link_libraries(slic_testing PUBLIC SLIC::slic)

add_subdirectory(Unit)
add_subdirectory(MPI)
add_subdirectory(Performance)
add_subdirectory(Fuzz)
if(SLIC_ENABLE_VTK)
  add_subdirectory(Render)
  add_subdirectory(ParaView)
endif()
