# The ParaView plugin (label paraview): SLICRenderView in pvbatch against RenderView (IceT) and
# baselines, and in client-server mode through pvserver, under the X server ./slic test starts.
# Each takes both test slots (PROCESSORS 2) and runs alone. A ParaView rank aborts when the X
# server refuses its connection ("bad X server connection"), so ./slic test starts Xvfb with
# -noreset: without it the server resets, dropping new connections, whenever its last client leaves.
find_program(SLIC_PVBATCH pvbatch REQUIRED)
find_program(SLIC_PVSERVER pvserver REQUIRED)
find_program(SLIC_PVPYTHON pvpython REQUIRED)
set(plugin ${CMAKE_BINARY_DIR}/lib/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/SLIC/SLIC.so)
set(ct ${CMAKE_BINARY_DIR}/Data/ct.vti)
set(baselines ${PROJECT_SOURCE_DIR}/Data/Baseline)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)

foreach(ranks 3 4)
  add_test(NAME paraview.pvbatch.np${ranks}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe ${SLIC_PVBATCH}
            --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/check_pvbatch.py --plugin ${plugin}
            --data ${ct} --baselines ${baselines} --out ${out}/pvbatch-np${ranks})
  set_tests_properties(paraview.pvbatch.np${ranks} PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
    PASS_REGULAR_EXPRESSION "all checks passed" RUN_SERIAL ON)
endforeach()

foreach(ranks 1 4)
  add_test(NAME paraview.client_server.np${ranks}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_client_server.py --ranks ${ranks}
            --mpiexec ${MPIEXEC_EXECUTABLE} --pvserver ${SLIC_PVSERVER} --pvpython ${SLIC_PVPYTHON}
            --plugin ${plugin} --data ${ct} --baselines ${baselines} --out ${out}/client-server-np${ranks})
  set_tests_properties(paraview.client_server.np${ranks} PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
    RUN_SERIAL ON)
endforeach()

# The plugin links VTK only as ParaView 5.11's own -pv5.11 libraries (never Debian's libvtk9).
add_test(NAME paraview.links_only_paraview_vtk
  COMMAND sh -c "ldd '${plugin}' > libraries.txt && grep -q 'libvtkRemotingViews-pv5.11' libraries.txt && ! grep 'libvtk' libraries.txt | grep -v -- '-pv5.11' && echo 'only -pv5.11 VTK libraries'")
set_tests_properties(paraview.links_only_paraview_vtk PROPERTIES LABELS paraview
  PASS_REGULAR_EXPRESSION "only -pv5.11 VTK libraries")
