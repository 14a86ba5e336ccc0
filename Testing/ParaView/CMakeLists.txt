# The ParaView plugin (label paraview): SLICRenderView in pvbatch against RenderView (IceT) and
# baselines, and in client-server mode through pvserver, under the X server ./slic test starts;
# without one, those that render skip (SLIC_NEEDS_DISPLAY).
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
set(needs_display ${SLIC_NEEDS_DISPLAY})
set(skip SKIP_RETURN_CODE ${SLIC_SKIPPED_WITHOUT_DISPLAY})
set(preflags_environment ENVIRONMENT "${SLIC_MPIEXEC_PREFLAGS_ENVIRONMENT}")

foreach(ranks 3 4)
  add_test(NAME paraview.pvbatch.np${ranks}
    COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SLIC_MPIEXEC_PREFLAGS}
            ${SLIC_PVBATCH} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/check_pvbatch.py
            --plugin ${plugin} --data ${ct} --baselines ${baselines} --out ${out}/pvbatch-np${ranks})
  set_tests_properties(paraview.pvbatch.np${ranks} PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
    PASS_REGULAR_EXPRESSION "all checks passed" RUN_SERIAL ON ${skip})
endforeach()

# pv_scene's camera in pvbatch --symmetric (the frame-time benchmark's mode), where a proxy's data
# information is each rank's own piece: it must frame the whole volume, the same on every rank.
add_test(NAME paraview.symmetric_camera.np3
  COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${SLIC_MPIEXEC_PREFLAGS}
          ${SLIC_PVBATCH} --symmetric --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/check_symmetric_camera.py
          --data ${ct})
set_tests_properties(paraview.symmetric_camera.np3 PROPERTIES LABELS paraview TIMEOUT 300 PROCESSORS 2
  PASS_REGULAR_EXPRESSION "all checks passed" RUN_SERIAL ON ${skip})

foreach(ranks 1 4)
  add_test(NAME paraview.client_server.np${ranks}
    COMMAND ${needs_display} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_client_server.py --ranks ${ranks}
            --mpiexec ${MPIEXEC_EXECUTABLE} --pvserver ${SLIC_PVSERVER} --pvpython ${SLIC_PVPYTHON}
            --plugin ${plugin} --data ${ct} --baselines ${baselines} --out ${out}/client-server-np${ranks})
  set_tests_properties(paraview.client_server.np${ranks} PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
    RUN_SERIAL ON ${preflags_environment} ${skip})
endforeach()

# The plugin links VTK only as ParaView 5.11's own -pv5.11 libraries (never Debian's libvtk9).
add_test(NAME paraview.links_only_paraview_vtk
  COMMAND sh -c "ldd '${plugin}' > libraries.txt && grep -q 'libvtkRemotingViews-pv5.11' libraries.txt && ! grep 'libvtk' libraries.txt | grep -v -- '-pv5.11' && echo 'only -pv5.11 VTK libraries'")
set_tests_properties(paraview.links_only_paraview_vtk PROPERTIES LABELS paraview
  PASS_REGULAR_EXPRESSION "only -pv5.11 VTK libraries")

# Random cameras made on rank 0's vtkCamera (check_random_cameras.py, random_scenes.py): SLIC
# against RenderView over ten scenes, two fixed seeds and one new per run (printed; --seed
# replays). 36 cases (40 cameras) each, 2 to 4 minutes on 2 cores; --cameras N for a longer run.
foreach(ranks 2 3 4 5)
  add_test(NAME paraview.random_cameras.np${ranks}
    COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SLIC_MPIEXEC_PREFLAGS}
            ${SLIC_PVBATCH} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/check_random_cameras.py
            --plugin ${plugin} --data ${ct} --out ${out}/random-cameras-np${ranks})
  set_tests_properties(paraview.random_cameras.np${ranks} PROPERTIES LABELS paraview TIMEOUT 900 PROCESSORS 2
    PASS_REGULAR_EXPRESSION "all checks passed" RUN_SERIAL ON ${skip})
endforeach()

# A client-server test: the script starts pvserver on `ranks` ranks and runs its own pvpython
# client against it; the arguments after ranks are more test properties.
function(slic_client_server_test name script ranks)
  add_test(NAME paraview.client_server.${name}
    COMMAND ${needs_display} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script} --ranks ${ranks}
            --mpiexec ${MPIEXEC_EXECUTABLE} --pvserver ${SLIC_PVSERVER} --pvpython ${SLIC_PVPYTHON}
            --plugin ${plugin} --data ${ct} --out ${out}/client-server-${name})
  set_tests_properties(paraview.client_server.${name} PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
    RUN_SERIAL ON ${preflags_environment} ${skip} ${ARGN})
endfunction()

# The same cameras moved through a pvpython client's vtkCamera, on pvserver with 4 ranks.
slic_client_server_test(random_cameras check_client_server_cameras.py 4)

# Raw property values outside their domains, set through a pvpython client: every one of the 3
# server ranks must print each refusal, and the view must keep its settings and its image.
slic_client_server_test(refused_properties check_client_server_properties.py 3
  PASS_REGULAR_EXPRESSION "client-server properties: all checks passed")

# A tiled display (pvserver --tdx=2): the SLIC view composites with IceT's tiles and says so once
# on every server rank.
slic_client_server_test(tile_display check_tile_display.py 2 PASS_REGULAR_EXPRESSION "tile display: all checks passed")

# One pvserver rank killed with SIGKILL while a pvpython client renders: within 30 s the client
# must be gone (its renders returned or raised) and so must every rank.
add_test(NAME paraview.server_rank_killed
  COMMAND ${needs_display} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_server_rank_killed.py --ranks 4
          --mpiexec ${MPIEXEC_EXECUTABLE} --pvserver ${SLIC_PVSERVER} --pvpython ${SLIC_PVPYTHON}
          --plugin ${plugin} --data ${ct} --limit 30)
set_tests_properties(paraview.server_rank_killed PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
  PASS_REGULAR_EXPRESSION "server rank killed: all checks passed" RUN_SERIAL ON ${preflags_environment} ${skip})

# In situ through ParaView Catalyst (5.11's legacy API, paraview.catalyst.bridge): the example
# simulation (Documentation/Examples/catalyst_simulation.py) on 3 ranks, run twice, its pipeline
# rendering with SLICRenderView and with RenderView; every output step's images must agree.
add_test(NAME paraview.catalyst.np3
  COMMAND ${needs_display} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_catalyst.py --ranks 3
          --mpiexec ${MPIEXEC_EXECUTABLE} --python /usr/bin/python3 --plugin ${plugin} --out ${out}/catalyst-np3)
set_tests_properties(paraview.catalyst.np3 PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
  PASS_REGULAR_EXPRESSION "catalyst: all checks passed" RUN_SERIAL ON ${preflags_environment} ${skip})

# The Timer Log's and the rendering log's SLIC entries on every one of 3 pvbatch ranks, with the
# rendering log raised to INFO (PARAVIEW_LOG_RENDERING_VERBOSITY) and written per rank by -l.
add_test(NAME paraview.logging.np3
  COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${SLIC_MPIEXEC_PREFLAGS}
          ${SLIC_PVBATCH} --force-offscreen-rendering -l ${out}/logging-np3/render.log,INFO
          ${CMAKE_CURRENT_SOURCE_DIR}/check_logging.py --plugin ${plugin} --data ${ct}
          --log ${out}/logging-np3/render.log)
set_tests_properties(paraview.logging.np3 PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
  ENVIRONMENT PARAVIEW_LOG_RENDERING_VERBOSITY=INFO
  PASS_REGULAR_EXPRESSION "all checks passed" RUN_SERIAL ON ${skip})

# The help: every SLICRenderView property documented in the XML, the page the build makes from it
# in the plugin's compressed help (XML_DOCUMENTATION), and that help embedded in SLIC.so.
add_test(NAME paraview.help
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_help.py
          --xml ${PROJECT_SOURCE_DIR}/Plugin/ParaView/SLICRenderView.xml
          --qch ${CMAKE_BINARY_DIR}/Plugin/ParaView/paraview_help/SLIC.qch --plugin ${plugin})
set_tests_properties(paraview.help PROPERTIES LABELS paraview PASS_REGULAR_EXPRESSION "help: all checks passed")

# The settings proxy SLIC (made by UpdateSettingsProxies, which pvbatch does not call itself) as
# the defaults of new SLIC Render Views, on 2 pvbatch ranks.
add_test(NAME paraview.settings.np2
  COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${SLIC_MPIEXEC_PREFLAGS}
          ${SLIC_PVBATCH} --force-offscreen-rendering --dr ${CMAKE_CURRENT_SOURCE_DIR}/check_settings.py
          --plugin ${plugin} --data ${ct})
set_tests_properties(paraview.settings.np2 PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
  PASS_REGULAR_EXPRESSION "all checks passed" RUN_SERIAL ON ${skip})

# ParaView's RenderView composited with SLIC by the settings' switch (CompositeEveryRenderViewWithSLIC)
# on 3 pvbatch ranks, against RenderViews made with it off; each rank's rendering log says which
# compositing ran. --dr: pvbatch would otherwise save the changed settings into the user's own.
add_test(NAME paraview.every_render_view.np3
  COMMAND ${needs_display} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${SLIC_MPIEXEC_PREFLAGS}
          ${SLIC_PVBATCH} --force-offscreen-rendering --dr -l ${out}/every-render-view-np3/render.log,INFO
          ${CMAKE_CURRENT_SOURCE_DIR}/check_every_render_view.py --plugin ${plugin} --data ${ct}
          --log ${out}/every-render-view-np3/render.log --out ${out}/every-render-view-np3)
set_tests_properties(paraview.every_render_view.np3 PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
  ENVIRONMENT PARAVIEW_LOG_RENDERING_VERBOSITY=INFO
  PASS_REGULAR_EXPRESSION "all checks passed" RUN_SERIAL ON ${skip})

# Scripts that never name SLIC, on 3 ranks with the plugin from PV_PLUGIN_PATH: a Python trace and
# its state file in pvbatch, switched by a user settings file of the test's own (HOME), and the
# Catalyst example with RenderView, switched by SLIC_COMPOSITE_EVERY_RENDER_VIEW, also set on one
# rank only (check_unchanged_scripts.py).
add_test(NAME paraview.unchanged_scripts.np3
  COMMAND ${needs_display} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_unchanged_scripts.py --ranks 3
          --mpiexec ${MPIEXEC_EXECUTABLE} --pvbatch ${SLIC_PVBATCH} --python /usr/bin/python3 --plugin ${plugin}
          --data ${ct} --out ${out}/unchanged-scripts-np3)
set_tests_properties(paraview.unchanged_scripts.np3 PROPERTIES LABELS paraview TIMEOUT 600 PROCESSORS 2
  PASS_REGULAR_EXPRESSION "unchanged scripts: all checks passed" RUN_SERIAL ON ${preflags_environment} ${skip})

# The GUI as a person uses it (label gui): paraview, Debian's Qt client, connected to pvserver on
# 3 ranks with the plugin on both sides through PV_PLUGIN_PATH, shows the CT as a volume in a SLIC
# Render View; a real mouse drag (xdotool) rotates it; the GUI's camera after the drag must differ
# from the one before, and the SLIC image for it must match RenderView's on the same server
# (check_gui_drag.py, gui_drag_scene.py). It runs on an X server of its own, because it moves the
# pointer and types; it skips only where Qt's platform plugin cannot start.
find_program(SLIC_PARAVIEW paraview REQUIRED)
find_program(SLIC_XVFB_RUN xvfb-run)
set(own_display)
if(SLIC_XVFB_RUN)
  set(own_display ${SLIC_XVFB_RUN} -a -s "-noreset -screen 0 1600x1000x24")
endif()
add_test(NAME paraview.gui.drag
  COMMAND ${own_display} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_gui_drag.py --ranks 3
          --mpiexec ${MPIEXEC_EXECUTABLE} --pvserver ${SLIC_PVSERVER} --paraview ${SLIC_PARAVIEW}
          --plugin ${plugin} --data ${ct} --out ${out}/gui-drag)
set_tests_properties(paraview.gui.drag PROPERTIES LABELS "paraview;gui" TIMEOUT 420 PROCESSORS 2
  PASS_REGULAR_EXPRESSION "gui drag: .*all checks passed" RUN_SERIAL ON ${preflags_environment} ${skip})
