# Each MPI test runs at every rank count the design names; MPIEXEC_PREFLAGS (--oversubscribe by
# default under Open MPI) lets them exceed the 2-core machine's cores.
set(SLIC_MPI_RANK_COUNTS 1 2 3 4 5 6 7 8 9 16 CACHE STRING "Rank counts for the MPI tests")
set(mpi_tests
  TestStrategiesMatchReference
  TestBadInput
  TestSLICTraffic
  TestStrategyTraffic
  TestCameraAgreement
)
foreach(test IN LISTS mpi_tests)
  add_executable(${test} ${test}.cxx MPITestMain.cxx)
  target_link_libraries(${test} PRIVATE slic_testing GTest::gtest)
  foreach(ranks IN LISTS SLIC_MPI_RANK_COUNTS)
    add_test(NAME mpi.${test}.np${ranks}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SLIC_MPIEXEC_PREFLAGS}
              $<TARGET_FILE:${test}> ${MPIEXEC_POSTFLAGS})
    set_tests_properties(mpi.${test}.np${ranks} PROPERTIES LABELS mpi TIMEOUT 900 PROCESSORS 2)
  endforeach()
endforeach()

# Gigabyte images at the two rank counts the reliability issue names; they skip, saying so, on a
# machine without the memory.
add_executable(TestHugeImages TestHugeImages.cxx MPITestMain.cxx)
target_link_libraries(TestHugeImages PRIVATE slic_testing GTest::gtest)
foreach(ranks 2 3)
  add_test(NAME mpi.TestHugeImages.np${ranks}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SLIC_MPIEXEC_PREFLAGS}
            $<TARGET_FILE:TestHugeImages> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(mpi.TestHugeImages.np${ranks} PROPERTIES LABELS "mpi;huge" TIMEOUT 1200 PROCESSORS 2 RUN_SERIAL TRUE)
endforeach()

# A rank killed with SIGKILL deep in a 10,000-frame run: mpiexec must fail and every rank be gone
# within 20 s, never hang.
add_test(NAME mpi.rank_killed
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_rank_killed.py --mpiexec ${MPIEXEC_EXECUTABLE}
          --soak $<TARGET_FILE:slic-soak> --ranks 4 --limit 20)
set_tests_properties(mpi.rank_killed PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2
  ENVIRONMENT "${SLIC_MPIEXEC_PREFLAGS_ENVIRONMENT}")
