# SLIC as a downstream project sees it (label mpi): install this build into a prefix under the
# build tree, build Project/ against it with find_package(SLIC), and composite on 2 ranks through
# the core's C++ API (and, with the VTK parts, through vtkSLICCompositer), each checked against a
# reference the program computes serially. The fixtures chain the steps:
# mpi.downstream.install -> mpi.downstream.build -> mpi.downstream.np2 (and mpi.downstream.vtk.np2).
set(work ${CMAKE_BINARY_DIR}/Testing/downstream)
set(prefix ${work}/prefix)
set(project ${work}/build)

add_test(NAME mpi.downstream.install
  COMMAND sh -c "rm -rf '${prefix}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${prefix}'")
set_tests_properties(mpi.downstream.install PROPERTIES LABELS mpi TIMEOUT 300
  FIXTURES_SETUP slic_downstream_prefix)

# The project finds SLIC only under the prefix: no package registry, and SLIC_DOWNSTREAM_PREFIX
# makes it check where SLIC_DIR points.
add_test(NAME mpi.downstream.build
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/Project ${project}
          --build-generator ${CMAKE_GENERATOR} --build-makeprogram ${CMAKE_MAKE_PROGRAM}
          --build-options -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
            -DCMAKE_PREFIX_PATH=${prefix} -DSLIC_DOWNSTREAM_PREFIX=${prefix}
            -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DSLIC_DOWNSTREAM_VTK=${SLIC_ENABLE_VTK})
set_tests_properties(mpi.downstream.build PROPERTIES LABELS mpi TIMEOUT 600
  FIXTURES_REQUIRED slic_downstream_prefix FIXTURES_SETUP slic_downstream_build)

add_test(NAME mpi.downstream.np2
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${SLIC_MPIEXEC_PREFLAGS} ${project}/slic-downstream
          ${MPIEXEC_POSTFLAGS})
set_tests_properties(mpi.downstream.np2 PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2
  FIXTURES_REQUIRED "slic_downstream_prefix;slic_downstream_build"
  PASS_REGULAR_EXPRESSION "every strategy matches the serial blend" FAIL_REGULAR_EXPRESSION "error:")

if(SLIC_ENABLE_VTK)
  add_test(NAME mpi.downstream.vtk.np2
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${SLIC_MPIEXEC_PREFLAGS} ${project}/slic-downstream-vtk
            ${MPIEXEC_POSTFLAGS})
  set_tests_properties(mpi.downstream.vtk.np2 PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2
    FIXTURES_REQUIRED "slic_downstream_prefix;slic_downstream_build"
    PASS_REGULAR_EXPRESSION "the composite matches" FAIL_REGULAR_EXPRESSION "error:")
endif()
