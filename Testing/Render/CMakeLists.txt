# Render regressions (label render) and the Python example (label python), all through
# /usr/bin/python3 with the build's `slic` package, under the X server ./slic test starts.
set(python /usr/bin/python3)
set(python_path "PYTHONPATH=${CMAKE_BINARY_DIR}/lib/python3/dist-packages")
set(baselines ${PROJECT_SOURCE_DIR}/Data/Baseline)
set(example ${PROJECT_SOURCE_DIR}/Documentation/Examples/parallel_volume.py)

foreach(ranks 2 3 4 8)
  add_test(NAME render.ParallelVolume.np${ranks}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe ${python}
            ${CMAKE_CURRENT_SOURCE_DIR}/check_parallel_volume.py --data ${CMAKE_BINARY_DIR}/Data
            --baselines ${baselines})
  set_tests_properties(render.ParallelVolume.np${ranks} PROPERTIES LABELS render TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "${python_path}" DEPENDS python.import)
endforeach()

add_test(NAME python.import COMMAND ${python} -c "import slic; slic.vtkSLICCompositer(); print('import slic: ok')")
set_tests_properties(python.import PROPERTIES LABELS python ENVIRONMENT "${python_path}")

foreach(algorithm slic direct-send binary-swap radix-k)
  set(image ${CMAKE_BINARY_DIR}/Testing/parallel_volume-${algorithm}.png)
  add_test(NAME python.parallel_volume.${algorithm}
    COMMAND sh -c "rm -f '${image}' && '${MPIEXEC_EXECUTABLE}' -n 4 --oversubscribe ${python} '${example}' --algorithm ${algorithm} --size 256x256 --data '${CMAKE_BINARY_DIR}/Data' --output '${image}' && ${python} '${CMAKE_CURRENT_SOURCE_DIR}/image_difference.py' '${image}' '${baselines}/ct-np4-view0.png'")
  set_tests_properties(python.parallel_volume.${algorithm} PROPERTIES LABELS python TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "${python_path}" FAIL_REGULAR_EXPRESSION "error:")
endforeach()
