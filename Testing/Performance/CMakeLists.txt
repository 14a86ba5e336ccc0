add_executable(slic-bench SlicBench.cxx BenchOptions.cxx LowerBounds.cxx ImageCache.cxx ViewSource.cxx)
target_link_libraries(slic-bench PRIVATE slic_testing)
if(SLIC_ENABLE_VTK)
  target_sources(slic-bench PRIVATE PNGOutput.cxx VolumeScene.cxx)
  target_compile_definitions(slic-bench PRIVATE SLIC_BENCH_PNG=1
    SLIC_DEFAULT_DATA_DIRECTORY="${CMAKE_BINARY_DIR}/Data")
  target_link_libraries(slic-bench PRIVATE VTK::IOImage VTK::IOXML VTK::CommonDataModel VTK::ImagingCore
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
  vtk_module_autoinit(TARGETS slic-bench MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
  # IceT as ParaView ships it, through its public API; its targets do not carry the headers.
  find_path(SLIC_ICET_INCLUDE_DIR IceT.h REQUIRED
    HINTS /usr/include/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/vtkicet/src/include)
  target_include_directories(slic-bench PRIVATE ${SLIC_ICET_INCLUDE_DIR})
  target_sources(slic-bench PRIVATE IceTStrategy.cxx)
  target_compile_definitions(slic-bench PRIVATE SLIC_BENCH_ICET=1)
  target_link_libraries(slic-bench PRIVATE ParaView::vtkIceTCore ParaView::vtkIceTMPI)
endif()

add_executable(slic-schedule-bench ScheduleBench.cxx BenchOptions.cxx LowerBounds.cxx SchedulePicture.cxx)
target_link_libraries(slic-schedule-bench PRIVATE slic_testing)
if(SLIC_ENABLE_VTK)
  # The volume scenes' blocks and cameras (--scene ct|mri); it never renders.
  target_sources(slic-schedule-bench PRIVATE VolumeScene.cxx PNGOutput.cxx)
  target_compile_definitions(slic-schedule-bench PRIVATE SLIC_BENCH_VOLUMES=1
    SLIC_DEFAULT_DATA_DIRECTORY="${CMAKE_BINARY_DIR}/Data")
  target_link_libraries(slic-schedule-bench PRIVATE VTK::IOImage VTK::IOXML VTK::CommonDataModel VTK::ImagingCore
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
  vtk_module_autoinit(TARGETS slic-schedule-bench MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
endif()

add_executable(slic-soak SoakBench.cxx)
target_link_libraries(slic-soak PRIVATE slic_testing)

# The benchmarks must at least run: a tiny smoke run of each, not timed.
add_test(NAME mpi.slic-bench.smoke
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${SLIC_MPIEXEC_PREFLAGS} $<TARGET_FILE:slic-bench>
          --algorithm slic,reference --rle both --size 64x48 --views 2 --frames 2 --format rgba32f
          --csv ${CMAKE_BINARY_DIR}/Testing/bench-smoke.csv --frame-csv ${CMAKE_BINARY_DIR}/Testing/bench-smoke-frames.csv)
set_tests_properties(mpi.slic-bench.smoke PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2
  FAIL_REGULAR_EXPRESSION "error:")
# The codec column names the codec of the frame each row reports, so the cluster model predicts
# auto rows too (check_codec_column.py).
add_test(NAME mpi.slic-bench.codec-column
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_codec_column.py --bench $<TARGET_FILE:slic-bench>
          --mpiexec ${MPIEXEC_EXECUTABLE} --work ${CMAKE_BINARY_DIR}/Testing/codec-column)
set_tests_properties(mpi.slic-bench.codec-column PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2
  ENVIRONMENT "${SLIC_MPIEXEC_PREFLAGS_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "the codec column names")
# The picture is a PNG written through VTK, so only a build with VTK draws it.
set(schedule_picture)
if(SLIC_ENABLE_VTK)
  set(schedule_picture --picture ${CMAKE_CURRENT_BINARY_DIR}/schedule-smoke.png)
endif()
add_test(NAME unit.slic-schedule-bench.smoke
  COMMAND slic-schedule-bench --blocks 8 --size 128x128 --views 3 ${schedule_picture})
set_tests_properties(unit.slic-schedule-bench.smoke PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME mpi.slic-soak.smoke
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 ${SLIC_MPIEXEC_PREFLAGS} $<TARGET_FILE:slic-soak>
          --frames 200 --size 48 --pool 8)
set_tests_properties(mpi.slic-soak.smoke PROPERTIES LABELS "mpi;soak" TIMEOUT 600 PROCESSORS 2
  FAIL_REGULAR_EXPRESSION "error:")
if(SLIC_ENABLE_VTK)
  add_test(NAME mpi.slic-bench.icet.smoke
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${SLIC_MPIEXEC_PREFLAGS} $<TARGET_FILE:slic-bench>
            --algorithm slic,icet-bswap,icet-radixk,icet-radixkr,icet-tree,icet-automatic --size 64x48 --views 2
            --frames 1)
  set_tests_properties(mpi.slic-bench.icet.smoke PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2
    FAIL_REGULAR_EXPRESSION "error:")
endif()
if(SLIC_ENABLE_VTK)
  # The image cache: a run from a freshly filled cache composites exactly what a run that renders
  # does, and a damaged cache stops every rank with an error (check_image_cache.py).
  add_test(NAME render.slic-bench.image-cache
    COMMAND ${SLIC_NEEDS_DISPLAY} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_image_cache.py
            --bench $<TARGET_FILE:slic-bench> --mpiexec ${MPIEXEC_EXECUTABLE} --data ${CMAKE_BINARY_DIR}/Data
            --work ${CMAKE_BINARY_DIR}/Testing/image-cache)
  set_tests_properties(render.slic-bench.image-cache PROPERTIES LABELS render TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "${SLIC_MPIEXEC_PREFLAGS_ENVIRONMENT}" SKIP_RETURN_CODE ${SLIC_SKIPPED_WITHOUT_DISPLAY})
  # The spans of the paper's Figures 11 and 12, counted without rendering, against the spans SLIC
  # scheduled in rendered runs of the same views (check_schedule_spans.py).
  add_test(NAME render.slic-schedule-bench.spans
    COMMAND ${SLIC_NEEDS_DISPLAY} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_schedule_spans.py
            --bench $<TARGET_FILE:slic-bench> --schedule-bench $<TARGET_FILE:slic-schedule-bench>
            --mpiexec ${MPIEXEC_EXECUTABLE} --data ${CMAKE_BINARY_DIR}/Data
            --work ${CMAKE_BINARY_DIR}/Testing/schedule-spans)
  set_tests_properties(render.slic-schedule-bench.spans PROPERTIES LABELS render TIMEOUT 600 PROCESSORS 2
    PASS_REGULAR_EXPRESSION "counts the spans slic-bench schedules"
    ENVIRONMENT "${SLIC_MPIEXEC_PREFLAGS_ENVIRONMENT}" SKIP_RETURN_CODE ${SLIC_SKIPPED_WITHOUT_DISPLAY})
endif()
if(SLIC_ENABLE_VTK)
  # slic-bench on the real volumes must at least run: tiny smoke runs, not timed.
  foreach(scene ct mri)
    add_test(NAME render.slic-bench.${scene}.smoke
      COMMAND ${SLIC_NEEDS_DISPLAY} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${SLIC_MPIEXEC_PREFLAGS}
              $<TARGET_FILE:slic-bench> --scene ${scene} --algorithm slic,direct-send,binary-swap,radix-k --rle both
              --size 96x64 --views 2 --frames 1 --data ${CMAKE_BINARY_DIR}/Data)
    set_tests_properties(render.slic-bench.${scene}.smoke PROPERTIES LABELS render TIMEOUT 300 PROCESSORS 2
      FAIL_REGULAR_EXPRESSION "error:" SKIP_RETURN_CODE ${SLIC_SKIPPED_WITHOUT_DISPLAY})
  endforeach()
endif()

# The emulated cluster and the studies run on it (root only), and the cluster model.
add_subdirectory(Cluster)
