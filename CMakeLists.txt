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

find_package(MPI REQUIRED COMPONENTS C CXX)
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

