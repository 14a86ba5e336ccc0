# libslic: C++17, MPI and Eigen only. Layers, each knowing only those listed before it:
# geometry, schedule, image, blend, transport, strategy.
add_library(slic
  geometry/Camera.cxx
  geometry/ConvexHull.cxx
  geometry/Footprint.cxx
  geometry/Projection.cxx
  geometry/Viewpoint.cxx
  schedule/AssignmentPolicy.cxx
  schedule/Decomposition.cxx
  schedule/FrameScheduler.cxx
  schedule/Schedule.cxx
  schedule/VisibilityOrder.cxx
  image/ActivePixels.cxx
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
target_include_directories(slic PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/slic>)
target_link_libraries(slic PUBLIC Eigen3::Eigen MPI::MPI_CXX PRIVATE PkgConfig::LZ4 PkgConfig::Zstd)
target_compile_options(slic PRIVATE -Wall -Wextra -Wpedantic)
# Every rank must compute the same footprints and order from the same doubles: no fused
# multiply-adds the compiler may or may not choose (GCC's default for C++ is -ffp-contract=fast).
target_compile_options(slic PRIVATE -ffp-contract=off)
