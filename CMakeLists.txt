cmake_minimum_required(VERSION 3.16)
project(SLIC VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(SLIC_BUILD_TESTING "Build the unit, MPI and performance tests" ON)
option(SLIC_ENABLE_VTK "Build the parts that use ParaView 5.11's VTK (bench scenes, PNG output)" ON)
option(SLIC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SLIC_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)

if(SLIC_SANITIZE OR SLIC_BUILD_FUZZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SLIC_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SLIC_BUILD_FUZZERS needs clang (configure with CXX=clang++)")
  endif()
  # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Install layout (Documentation/Design.md, "Packaging"). The Python package goes where Debian's
# python3 looks for the prefixes /usr and /usr/local: <prefix>/lib/python3/dist-packages, not the
# lib/python3.11/site-packages that vtk_module_python_default_destination would give.
set(SLIC_INCLUDE_DESTINATION include)
set(SLIC_LIBRARY_DESTINATION lib)
set(SLIC_RUNTIME_DESTINATION bin)
set(SLIC_CMAKE_DESTINATION ${SLIC_LIBRARY_DESTINATION}/cmake/SLIC)
set(SLIC_PYTHON_DESTINATION lib/python3/dist-packages CACHE STRING
  "Where the Python package slic goes, relative to the prefix (and to the build tree)")
if(IS_ABSOLUTE "${SLIC_PYTHON_DESTINATION}")
  message(FATAL_ERROR "SLIC_PYTHON_DESTINATION must be relative to the prefix: ${SLIC_PYTHON_DESTINATION}")
endif()

# Flags mpiexec gets before the program in every test that starts one (FindMPI's MPIEXEC_PREFLAGS).
# Unless given, --oversubscribe under Open MPI, which otherwise refuses more ranks than cores; a
# build tree configured before SLIC set this default (FindMPI's empty entry) gets it once too.
if(NOT DEFINED MPIEXEC_PREFLAGS OR (DEFINED CACHE{MPIEXEC_EXECUTABLE} AND MPIEXEC_PREFLAGS STREQUAL ""
    AND NOT DEFINED CACHE{SLIC_MPIEXEC_PREFLAGS_DEFAULTED}))
  set(slic_default_preflags ON)
endif()
set(SLIC_MPIEXEC_PREFLAGS_DEFAULTED ON CACHE INTERNAL "MPIEXEC_PREFLAGS had its default applied")
find_package(MPI REQUIRED COMPONENTS C CXX)
if(slic_default_preflags)
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE slic_mpiexec_version
    ERROR_VARIABLE slic_mpiexec_version)
  if(slic_mpiexec_version MATCHES "Open MPI|OpenRTE|open-mpi")
    set_property(CACHE MPIEXEC_PREFLAGS PROPERTY VALUE --oversubscribe)
  endif()
endif()
# As shell words (for sh -c and the helpers' environment) and as a list (for add_test), whether
# the cache holds the flags space- or semicolon-separated.
string(REPLACE ";" " " SLIC_MPIEXEC_PREFLAGS_WORDS "${MPIEXEC_PREFLAGS}")
separate_arguments(SLIC_MPIEXEC_PREFLAGS UNIX_COMMAND "${SLIC_MPIEXEC_PREFLAGS_WORDS}")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The message codecs (Compositor/image/MessageCompression), from Debian's liblz4-dev and libzstd-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(Zstd REQUIRED IMPORTED_TARGET libzstd)

if(SLIC_ENABLE_VTK)
  # The component list keeps ParaView from asking for Qt development packages.
  find_package(ParaView 5.11 REQUIRED
    COMPONENTS RemotingViews RemotingServerManager RemotingCore VTKExtensionsCore)
endif()

add_subdirectory(Compositor)
if(SLIC_ENABLE_VTK)
  add_subdirectory(Plugin)
endif()

if(SLIC_BUILD_TESTING)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(Testing)
endif()

# The CMake package: SLICConfig.cmake and SLICConfigVersion.cmake beside the exports of
# SLIC::slic (SLICTargets.cmake), SLIC::Compositing (SLICCompositing-*.cmake) and the plugin
# (SLIC-*.cmake, SLICParaViewPlugins-*.cmake).
include(CMakePackageConfigHelpers)
install(EXPORT SLICTargets NAMESPACE SLIC:: DESTINATION ${SLIC_CMAKE_DESTINATION} FILE SLICTargets.cmake)
configure_package_config_file(CMake/SLICConfig.cmake.in ${CMAKE_BINARY_DIR}/CMakeFiles/SLICConfig.cmake
  INSTALL_DESTINATION ${SLIC_CMAKE_DESTINATION}
  PATH_VARS SLIC_PYTHON_DESTINATION)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/CMakeFiles/SLICConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/CMakeFiles/SLICConfig.cmake ${CMAKE_BINARY_DIR}/CMakeFiles/SLICConfigVersion.cmake
  DESTINATION ${SLIC_CMAKE_DESTINATION})
