# The example parallel_volume.py (label python), through /usr/bin/python3 with the build's `slic`
# package on 4 ranks: every compositer's image against one baseline (Testing/Render's
# image_difference.py); compression is lossless, so the same baseline with it. It renders, so
# without an X server it skips (SLIC_NEEDS_DISPLAY). Testing/CMakeLists.txt adds this folder.
set(python /usr/bin/python3)
set(python_path "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLIC_PYTHON_DESTINATION}")
set(baselines ${PROJECT_SOURCE_DIR}/Data/Baseline)
set(example ${CMAKE_CURRENT_SOURCE_DIR}/parallel_volume.py)
set(image_difference ${PROJECT_SOURCE_DIR}/Testing/Render/image_difference.py)

foreach(variant "slic;slic;--frames 1" "direct-send;direct-send;--frames 1" "binary-swap;binary-swap;--frames 1"
                "radix-k;radix-k;--frames 1" "slic+rle+lz4;slic;--rle --compression lz4"
                "direct-send+zstd;direct-send;--compression zstd" "slic+auto;slic;--compression auto --frames 4")
  list(GET variant 0 name)
  list(GET variant 1 algorithm)
  list(GET variant 2 flags)
  set(image ${CMAKE_BINARY_DIR}/Testing/parallel_volume-${name}.png)
  add_test(NAME python.parallel_volume.${name}
    COMMAND ${SLIC_NEEDS_DISPLAY} sh -c "rm -f '${image}' && '${MPIEXEC_EXECUTABLE}' -n 4 ${SLIC_MPIEXEC_PREFLAGS_WORDS} ${python} '${example}' --algorithm ${algorithm} ${flags} --size 256x256 --data '${CMAKE_BINARY_DIR}/Data' --output '${image}' && ${python} '${image_difference}' '${image}' '${baselines}/ct-np4-view0.png'")
  set_tests_properties(python.parallel_volume.${name} PROPERTIES LABELS python TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "${python_path}" FAIL_REGULAR_EXPRESSION "error:" SKIP_RETURN_CODE ${SLIC_SKIPPED_WITHOUT_DISPLAY})
endforeach()
