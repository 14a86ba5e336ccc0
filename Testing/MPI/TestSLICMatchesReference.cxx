// SLIC's final image equals the serial reference's on odd sizes, both formats, ranks without data
// and any host rank.
#include "MPICase.h"

#include <gtest/gtest.h>

using namespace slic;
using namespace slic::testing;

namespace
{
struct Shape
{
  int width, height;
};

double tolerance(PixelFormat format)
{
  return format == PixelFormat::RGBA8 ? 1.0 : 1e-5;
}

bool anyVisible(const ConstImageView& image)
{
  for (size_t i = 0; i < image.colorBytes; ++i)
  {
    if (image.color[i] != 0)
    {
      return true;
    }
  }
  return false;
}
} // namespace

TEST(SLIC, MatchesTheSerialReference)
{
  Communicator comm(MPI_COMM_WORLD);
  auto slic = createStrategy("slic", comm);
  auto reference = createStrategy("reference", comm);
  const Shape shapes[] = { { 1, 1 }, { 509, 503 }, { 997, 1 }, { 1024, 1024 } };
  int frames = 0;
  for (const Shape& shape : shapes)
  {
    for (PixelFormat format : { PixelFormat::RGBA8, PixelFormat::RGBA32F })
    {
      for (int variant = 0; variant < 3; ++variant)
      {
        // 0: every rank has data, host 0; 1: the last rank has none; 2: host is the last rank.
        const int emptyRanks = variant == 1 && comm.size() > 1 ? 1 : 0;
        const int host = variant == 2 ? comm.size() - 1 : 0;
        const int view = frames % 7;
        SceneFrame scene(comm, shape.width, shape.height, format, view, emptyRanks, host);
        Image expected = scene.result;
        reference->composite(scene.frame, scene.local.view(), expected.view());
        slic->composite(scene.frame, scene.local.view(), scene.result.view());
        if (comm.rank() == host)
        {
          EXPECT_LE(maxAbsDifference(scene.result.view(), expected.view()), tolerance(format))
            << scene.describe() << ", view " << view << ", " << comm.size() << " ranks";
          if (shape.width * shape.height > 1)
          {
            EXPECT_TRUE(anyVisible(expected.view())) << "the scene must not be empty: " << scene.describe();
          }
        }
        ++frames;
      }
    }
  }
}

TEST(SLIC, RepeatedFramesOfChangingSizeReuseBuffersCorrectly)
{
  Communicator comm(MPI_COMM_WORLD);
  auto slic = createStrategy("slic", comm);
  auto reference = createStrategy("reference", comm);
  for (int frame = 0; frame < 12; ++frame)
  {
    const int width = 64 + 37 * (frame % 4), height = 48 + 29 * (frame % 3);
    SceneFrame scene(comm, width, height, PixelFormat::RGBA32F, frame, 0, 0);
    Image expected = scene.result;
    reference->composite(scene.frame, scene.local.view(), expected.view());
    slic->composite(scene.frame, scene.local.view(), scene.result.view());
    if (comm.rank() == 0)
    {
      EXPECT_LE(maxAbsDifference(scene.result.view(), expected.view()), 1e-5) << "frame " << frame;
    }
  }
}

TEST(SLIC, InvalidFrameFailsOnEveryRankAndTheNextFrameWorks)
{
  Communicator comm(MPI_COMM_WORLD);
  auto slic = createStrategy("slic", comm);
  SceneFrame scene(comm, 40, 30, PixelFormat::RGBA8, 0, 0, 0);
  FrameDescription bad = scene.frame;
  bad.hostRank = comm.size();
  std::string message;
  try
  {
    slic->composite(bad, scene.local.view(), scene.result.view());
  }
  catch (const FrameError& error)
  {
    message = error.what();
  }
  EXPECT_NE(message.find("the host rank is outside the communicator"), std::string::npos) << message;

  auto reference = createStrategy("reference", comm);
  Image expected = scene.result;
  reference->composite(scene.frame, scene.local.view(), expected.view());
  slic->composite(scene.frame, scene.local.view(), scene.result.view());
  if (comm.rank() == 0)
  {
    EXPECT_LE(maxAbsDifference(scene.result.view(), expected.view()), 1.0);
  }
}
