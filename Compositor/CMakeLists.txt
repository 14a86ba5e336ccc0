# libslic: C++17, MPI, Eigen and the LZ4 and zstd codecs only. Layers, each knowing only those
# listed before it: geometry, schedule, image, blend, transport, strategy.
add_library(slic
  geometry/Camera.cxx
  geometry/ConvexHull.cxx
  geometry/Footprint.cxx
  geometry/Projection.cxx
  geometry/Viewpoint.cxx
  schedule/AssignmentPolicy.cxx
  schedule/Decomposition.cxx
  schedule/FrameScheduler.cxx
  schedule/RowSweep.cxx
  schedule/ScheduleBuilder.cxx
  schedule/VisibilityOrder.cxx
  image/ActivePixels.cxx
  image/DrawnRegion.cxx
  image/MessageCompression.cxx
  image/Image.cxx
  image/PixelAudit.cxx
  image/SpanPacking.cxx
  blend/Accumulate.cxx
  blend/Blend.cxx
  transport/Communicator.cxx
  strategy/BinarySwapStrategy.cxx
  strategy/CompressionChoice.cxx
  strategy/DirectSendStrategy.cxx
  strategy/FrameAgreement.cxx
  strategy/PartitionExchange.cxx
  strategy/RadixKStrategy.cxx
  strategy/ReferenceStrategy.cxx
  strategy/SLICPlan.cxx
  strategy/SLICStrategy.cxx
  strategy/Statistics.cxx
  strategy/Strategy.cxx
  strategy/Verdict.cxx
)
add_library(SLIC::slic ALIAS slic)
# The headers include each other as "strategy/X.h": in the build tree from this directory, when
# installed from include/slic, where they keep their subfolders. include/ is there too, so that
# downstream code may write <slic/strategy/Strategy.h>.
target_include_directories(slic PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${SLIC_INCLUDE_DESTINATION}/slic>
  $<INSTALL_INTERFACE:${SLIC_INCLUDE_DESTINATION}>)
target_link_libraries(slic PUBLIC Eigen3::Eigen MPI::MPI_CXX PRIVATE PkgConfig::LZ4 PkgConfig::Zstd)
set_target_properties(slic PROPERTIES EXPORT_NAME slic)
if(SLIC_SANITIZE OR SLIC_BUILD_FUZZERS)
  # An instrumented libslic needs the sanitizer runtimes wherever it is linked, installed too.
  target_link_options(slic INTERFACE -fsanitize=address,undefined)
endif()
target_compile_options(slic PRIVATE -Wall -Wextra -Wpedantic)
# Every rank must compute the same footprints and order from the same doubles: no fused
# multiply-adds the compiler may or may not choose (GCC's default for C++ is -ffp-contract=fast).
target_compile_options(slic PRIVATE -ffp-contract=off)

# Installed as SLIC::slic (SLICConfig.cmake, Documentation/Design.md "Packaging").
install(TARGETS slic EXPORT SLICTargets
  ARCHIVE DESTINATION ${SLIC_LIBRARY_DESTINATION}
  LIBRARY DESTINATION ${SLIC_LIBRARY_DESTINATION}
  RUNTIME DESTINATION ${SLIC_RUNTIME_DESTINATION})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${SLIC_INCLUDE_DESTINATION}/slic
  FILES_MATCHING PATTERN "*.h")
