# Render regressions (label render) and the Python package's checks (label python), all through
# /usr/bin/python3 with the build's `slic` package, under the X server ./slic test starts; those
# that render skip without one (SLIC_NEEDS_DISPLAY). image_difference.py also checks the example
# Documentation/Examples/parallel_volume.py, whose tests are registered beside it.
set(python /usr/bin/python3)
set(python_path "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLIC_PYTHON_DESTINATION}")
set(needs_display ${SLIC_NEEDS_DISPLAY})
set(skip SKIP_RETURN_CODE ${SLIC_SKIPPED_WITHOUT_DISPLAY})
set(baselines ${PROJECT_SOURCE_DIR}/Data/Baseline)

foreach(ranks 2 3 4 8)
  add_test(NAME render.ParallelVolume.np${ranks}
    COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SLIC_MPIEXEC_PREFLAGS}
            ${python} ${CMAKE_CURRENT_SOURCE_DIR}/check_parallel_volume.py --data ${CMAKE_BINARY_DIR}/Data
            --baselines ${baselines})
  set_tests_properties(render.ParallelVolume.np${ranks} PROPERTIES LABELS render TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "${python_path}" DEPENDS python.import ${skip})
endforeach()

foreach(ranks 3 4)
  add_test(NAME render.ZBuffer.np${ranks}
    COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SLIC_MPIEXEC_PREFLAGS}
            ${python} ${CMAKE_CURRENT_SOURCE_DIR}/check_zbuffer.py --data ${CMAKE_BINARY_DIR}/Data
            --baselines ${baselines})
  set_tests_properties(render.ZBuffer.np${ranks} PROPERTIES LABELS render TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "${python_path}" ${skip})
endforeach()

# Random cameras moved on rank 0 and rebuilt on the others from what vtkSynchronizedRenderers
# sends (two fixed seeds and a new one per run, printed; --seed replays one).
foreach(ranks 3 4)
  add_test(NAME render.RandomCameras.np${ranks}
    COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SLIC_MPIEXEC_PREFLAGS}
            ${python} ${CMAKE_CURRENT_SOURCE_DIR}/check_random_cameras.py --data ${CMAKE_BINARY_DIR}/Data
            --out ${CMAKE_BINARY_DIR}/Testing/random_cameras-np${ranks})
  set_tests_properties(render.RandomCameras.np${ranks} PROPERTIES LABELS render TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "${python_path}" DEPENDS python.import ${skip})
endforeach()

# The parallel render window example (vtkSynchronizedRenderWindows, vtkSLICSynchronizedRenderers
# and SLIC in ordered mode) driven by interactor events on rank 0, against the serial render: with
# the footprint check on, and off, where each rank reads back only its footprint's rectangle.
foreach(check on off)
  set(name render.ParallelRenderWindow.np3)
  if(check STREQUAL "off")
    set(name render.ParallelRenderWindow.np3.footprint_readback)
  endif()
  add_test(NAME ${name}
    COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${SLIC_MPIEXEC_PREFLAGS} ${python}
            ${CMAKE_CURRENT_SOURCE_DIR}/check_parallel_render_window.py --data ${CMAKE_BINARY_DIR}/Data
            --footprint-check ${check} --out ${CMAKE_BINARY_DIR}/Testing/parallel_render_window-np3-${check})
  set_tests_properties(${name} PROPERTIES LABELS render TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "${python_path}" DEPENDS python.import ${skip})
endforeach()

foreach(ranks 1 2 3 4)
  add_test(NAME python.CompositerErrors.np${ranks}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SLIC_MPIEXEC_PREFLAGS} ${python}
            ${CMAKE_CURRENT_SOURCE_DIR}/check_compositer_errors.py)
  set_tests_properties(python.CompositerErrors.np${ranks} PROPERTIES LABELS python TIMEOUT 300 PROCESSORS 2
    ENVIRONMENT "${python_path}")
endforeach()

# std::bad_alloc provoked by an address-space limit, on every rank and on one: stopped at the
# compositer's boundary or agreed before the exchange, and the next frame exact.
foreach(ranks 1 2 3 4)
  add_test(NAME python.CompositerExceptions.np${ranks}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SLIC_MPIEXEC_PREFLAGS} ${python}
            ${CMAKE_CURRENT_SOURCE_DIR}/check_compositer_exceptions.py)
  set_tests_properties(python.CompositerExceptions.np${ranks} PROPERTIES LABELS python TIMEOUT 300 PROCESSORS 2
    ENVIRONMENT "${python_path}" PASS_REGULAR_EXPRESSION "next frames exact")
endforeach()

add_test(NAME python.import COMMAND ${python} -c "import slic; slic.vtkSLICCompositer(); print('import slic: ok')")
set_tests_properties(python.import PROPERTIES LABELS python ENVIRONMENT "${python_path}")

# Installed into a prefix, the package imports from that prefix's site-packages.
set(prefix ${CMAKE_BINARY_DIR}/Testing/install-prefix)
add_test(NAME python.install
  COMMAND sh -c "rm -rf '${prefix}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${prefix}' > /dev/null && PYTHONPATH='${prefix}/${SLIC_PYTHON_DESTINATION}' ${python} -c \"import slic; assert slic.__file__.startswith('${prefix}'), slic.__file__; print('installed', slic.vtkRadixKCompositer().GetAlgorithm())\"")
set_tests_properties(python.install PROPERTIES LABELS python PASS_REGULAR_EXPRESSION "installed radix-k")
