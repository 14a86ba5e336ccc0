# A project of its own that uses an installed SLIC the way any downstream project would:
# find_package(SLIC), then link SLIC::slic (and, with SLIC_DOWNSTREAM_VTK, SLIC::Compositing).
# SLIC's ctest builds it against a prefix it installs into (Testing/Downstream/CMakeLists.txt).
cmake_minimum_required(VERSION 3.16)
project(SLICDownstream LANGUAGES CXX)

option(SLIC_DOWNSTREAM_VTK "Also use the VTK module SLIC::Compositing and the plugin's export" OFF)
set(SLIC_DOWNSTREAM_PREFIX "" CACHE PATH "When set, SLIC must be found under this prefix")

find_package(SLIC 0.1 REQUIRED)
message(STATUS "SLIC ${SLIC_VERSION} from ${SLIC_DIR}")
if(SLIC_DOWNSTREAM_PREFIX)
  file(REAL_PATH "${SLIC_DIR}" slic_dir)
  file(REAL_PATH "${SLIC_DOWNSTREAM_PREFIX}" prefix)
  string(FIND "${slic_dir}/" "${prefix}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "SLIC was found in ${SLIC_DIR}, not under ${SLIC_DOWNSTREAM_PREFIX}")
  endif()
endif()

# Two ranks composite through the core's C++ API; rank 0 checks against a serial blend.
add_executable(slic-downstream Downstream.cxx)
target_link_libraries(slic-downstream PRIVATE SLIC::slic)

if(SLIC_DOWNSTREAM_VTK)
  enable_language(C) # ParaView's VTK links MPI::MPI_C
  find_package(SLIC REQUIRED COMPONENTS Compositing ParaViewPlugin)
  get_property(plugins_file TARGET SLIC::paraview_plugins PROPERTY INTERFACE_paraview_plugin_plugins_file)
  if(NOT EXISTS "${plugins_file}")
    message(FATAL_ERROR "SLIC::paraview_plugins names no plugins file: '${plugins_file}'")
  endif()
  get_filename_component(plugins_dir "${plugins_file}" DIRECTORY)
  if(NOT EXISTS "${plugins_dir}/SLIC/SLIC.so")
    message(FATAL_ERROR "no plugin SLIC/SLIC.so beside ${plugins_file}")
  endif()
  message(STATUS "SLIC's ParaView plugins: ${plugins_file}")
  # Two ranks composite depth images through vtkSLICCompositer; rank 0 checks the nearest-depth merge.
  add_executable(slic-downstream-vtk DownstreamVTK.cxx)
  target_link_libraries(slic-downstream-vtk PRIVATE SLIC::Compositing VTK::CommonCore VTK::ParallelMPI)
endif()
