// SLIC's counted traffic equals what its schedule predicts span by span, and never beats the two
// lower bounds of Documentation/Design.md ("Lower bounds"), counted here pixel by pixel.
#include "MPICase.h"
#include "ScheduleCheck.h"
#include "geometry/Viewpoint.h"
#include "schedule/VisibilityOrder.h"
#include "strategy/SLICStrategy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>

using namespace slic;
using namespace slic::testing;

namespace
{
struct Traffic
{
  uint64_t sent = 0;
  uint64_t intoHost = 0;
  uint64_t transfers = 0;     // span pieces and results that travel
  uint64_t hostTransfers = 0; // ... into the host
};

// The overlap spans whose host piece stays on the host, to be blended behind the compositor's
// result (hostFinishesSpan), in one frame: the visibility order of its blocks and its rule.
struct HostFinishes
{
  HostFinishes(const SLICStrategy& slic, const FrameDescription& frame, int ranks, AssignmentRule rule)
    : schedule(slic.schedule())
    , host(frame.hostRank)
    , hostAware(rule == AssignmentRule::HostAware)
    , orderFree(frame.mode == CompositeMode::ZBuffer)
    , orderPosition(size_t(ranks))
  {
    std::vector<int> order(static_cast<size_t>(ranks));
    std::iota(order.begin(), order.end(), 0);
    EXPECT_TRUE(orderFree || visibilityOrder(frame.bounds, viewpointOf(frame.viewProjection), order));
    for (int position = 0; position < ranks; ++position)
    {
      orderPosition[size_t(order[size_t(position)])] = position;
    }
  }
  bool operator()(const Span& span) const
  {
    return hostFinishesSpan(schedule, span, host, hostAware, orderFree, orderPosition);
  }

  const Schedule& schedule;
  int host;
  bool hostAware;
  bool orderFree;
  std::vector<int> orderPosition;
};

// Pieces go to compositors, but a host's piece of a span it finishes; results and no-overlap
// spans go to the host. Each transfer of a span carries bytesOf(span).
template <typename BytesOf>
Traffic predictTransfers(const Schedule& schedule, int host, const HostFinishes& finishes, BytesOf&& bytesOf)
{
  Traffic traffic;
  for (const Span& span : schedule.spans)
  {
    const uint64_t bytes = bytesOf(span);
    const uint64_t k = span.coverCount;
    if (k == 1)
    {
      const bool remote = schedule.cover(span)[0] != host;
      traffic.sent += remote ? bytes : 0;
      traffic.intoHost += remote ? bytes : 0;
      traffic.transfers += remote;
      traffic.hostTransfers += remote;
      continue;
    }
    const uint64_t pieces = k - 1 - (finishes(span) ? 1 : 0);
    traffic.sent += pieces * bytes;
    traffic.transfers += pieces;
    if (span.compositor == host)
    {
      traffic.intoHost += (k - 1) * bytes;
      traffic.hostTransfers += k - 1;
    }
    else
    {
      traffic.sent += bytes;
      traffic.intoHost += bytes;
      ++traffic.transfers;
      ++traffic.hostTransfers;
    }
  }
  return traffic;
}

Traffic predictFromSchedule(const Schedule& schedule, int host, const HostFinishes& finishes, size_t pixelBytes)
{
  return predictTransfers(
    schedule, host, finishes, [&](const Span& span) { return uint64_t(span.length()) * pixelBytes; });
}

Traffic lowerBounds(const std::vector<Footprint>& footprints, int host, int width, int height, size_t pixelBytes)
{
  Traffic bound;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      uint64_t count = 0;
      for (const Footprint& footprint : footprints)
      {
        const RowInterval row = footprint.row(y);
        count += row.x0 <= x && x < row.x1;
      }
      const RowInterval hostRow = footprints[host].row(y);
      const bool hostCovers = hostRow.x0 <= x && x < hostRow.x1;
      bound.sent += (count - hostCovers) * pixelBytes;
      bound.intoHost += (count >= 1 && !(count == 1 && hostCovers)) ? pixelBytes : 0;
    }
  }
  return bound;
}
} // namespace

TEST(SLICTraffic, CountsEqualTheSchedulesPredictionAndRespectTheBounds)
{
  Communicator comm(MPI_COMM_WORLD);
  SLICStrategy slic(comm, {});
  int frames = 0;
  for (PixelFormat format : { PixelFormat::RGBA8, PixelFormat::RGBA32F })
  {
    for (int view = 0; view < 7; ++view)
    {
      const int host = view % comm.size();
      const int emptyRanks = view == 3 && comm.size() > 2 ? 1 : 0;
      SceneFrame scene(comm, 203 + view, 157, format, view, emptyRanks, host);
      const Statistics& statistics = slic.composite(scene.frame, scene.local.view(), scene.result.view());
      const FrameSummary& summary = slic.summary();
      if (comm.rank() == host)
      {
        const size_t pixelBytes = colorBytesPerPixel(format);
        const HostFinishes finishes(slic, scene.frame, comm.size(), StrategyOptions{}.assignment);
        const Traffic predicted = predictFromSchedule(slic.schedule(), host, finishes, pixelBytes);
        const Traffic bound = lowerBounds(slic.footprints(), host, scene.frame.width, scene.frame.height, pixelBytes);
        EXPECT_EQ(summary.bytesSentTotal, predicted.sent) << scene.describe();
        EXPECT_EQ(summary.bytesIntoHost, predicted.intoHost) << scene.describe();
        EXPECT_EQ(statistics.traffic.bytesReceived, predicted.intoHost);
        EXPECT_GE(summary.bytesSentTotal, bound.sent) << scene.describe();
        EXPECT_GE(summary.bytesIntoHost, bound.intoHost) << scene.describe();
        if (comm.size() > 1 + emptyRanks)
        {
          EXPECT_GT(bound.intoHost, 0u) << "a frame that moves nothing proves nothing";
        }
        EXPECT_EQ(summary.spansTotal, slic.schedule().spans.size());
      }
      ++frames;
    }
  }
  EXPECT_EQ(frames, 14);
}

// On images with data in every pixel, active-pixel encoding and trimmed ends cost each travelling
// span one record header, 4 bytes (two uint16 counts: every span here is under 65,536 pixels); the host-aware policy matches its schedule too, and never lets
// more into the host than the paper's rule.
TEST(SLICTraffic, ActivePixelsAndHostAwareAssignmentCountAsPredicted)
{
  Communicator comm(MPI_COMM_WORLD);
  for (const bool hostAware : { false, true })
  {
    for (const RangeEncoding encoding : { RangeEncoding::Dense, RangeEncoding::TrimmedEnds, RangeEncoding::ActivePixels })
    {
      const bool activePixels = encoding == RangeEncoding::ActivePixels;
      const bool records = encoding != RangeEncoding::Dense;
      StrategyOptions options;
      options.activePixels = activePixels;
      options.trimSpanEnds = encoding == RangeEncoding::TrimmedEnds;
      options.assignment = hostAware ? AssignmentRule::HostAware : AssignmentRule::Paper;
      SLICStrategy slic(comm, options);
      StrategyOptions paperOptions;
      paperOptions.assignment = AssignmentRule::Paper;
      SLICStrategy paper(comm, paperOptions);
      for (int view = 0; view < 7; ++view)
      {
        const int host = (view + 1) % comm.size();
        const CompositeMode mode = view % 2 ? CompositeMode::ZBuffer : CompositeMode::Over;
        SceneFrame scene(comm, 191, 173 + view, PixelFormat::RGBA8, view, 0, host, mode);
        ImageView pixels = scene.local.view();
        for (size_t i = 0; i < pixels.colorBytes; ++i)
        {
          pixels.color[i] = pixels.color[i] ? pixels.color[i] : uint8_t(1 + i % 5);
        }
        slic.composite(scene.frame, scene.local.view(), scene.result.view());
        paper.composite(scene.frame, scene.local.view(), scene.result.view());
        const FrameSummary& summary = slic.summary();
        const FrameSummary& paperSummary = paper.summary();
        if (comm.rank() != host)
        {
          continue;
        }
        const HostFinishes finishes(slic, scene.frame, comm.size(), options.assignment);
        const Traffic predicted =
          predictFromSchedule(slic.schedule(), host, finishes, wireBytesPerPixel(PixelFormat::RGBA8, mode));
        const uint64_t header = records ? 4 : 0;
        const std::string where = scene.describe() + (activePixels ? " rle" : records ? " trim" : "") +
          (hostAware ? " host-aware" : "");
        EXPECT_EQ(summary.bytesSentTotal, predicted.sent + header * predicted.transfers) << where;
        EXPECT_EQ(summary.bytesIntoHost, predicted.intoHost + header * predicted.hostTransfers) << where;
        if (!records)
        {
          EXPECT_LE(summary.bytesIntoHost, paperSummary.bytesIntoHost) << where;
        }
      }
    }
  }
}

// With background inside the footprints, as real volumes leave it (here the left and the right 40%
// of every rank's image, so also of every result), a trimmed transfer of a span carries at
// most its pixels between the cleared columns and two headers, and one header where it has none.
TEST(SLICTraffic, TrimmedEndsLeaveTheClearedColumnsOut)
{
  Communicator comm(MPI_COMM_WORLD);
  StrategyOptions trimmedOptions;
  trimmedOptions.trimSpanEnds = true;
  SLICStrategy dense(comm, {}), trimmed(comm, trimmedOptions);
  for (int view = 0; view < 7; ++view)
  {
    SceneFrame scene(comm, 211, 163 + view, PixelFormat::RGBA8, view, 0, 0);
    const ImageView pixels = scene.local.view();
    const int cleared = pixels.width * 2 / 5, right = pixels.width * 3 / 5;
    for (int y = 0; y < pixels.height; ++y)
    {
      std::memset(pixels.colorAt(0, y), 0, size_t(cleared) * 4);
      std::memset(pixels.colorAt(right, y), 0, size_t(pixels.width - right) * 4);
    }
    dense.composite(scene.frame, scene.local.view(), scene.result.view());
    trimmed.composite(scene.frame, scene.local.view(), scene.result.view());
    if (comm.rank() != 0 || comm.size() < 2)
    {
      continue;
    }
    const HostFinishes finishes(trimmed, scene.frame, comm.size(), trimmedOptions.assignment);
    const Traffic denseTraffic = predictFromSchedule(trimmed.schedule(), 0, finishes, 4);
    const Traffic bound = predictTransfers(trimmed.schedule(), 0, finishes,
      [&](const Span& span) {
        const int kept = std::max(0, std::min(span.x1, right) - std::max(span.x0, cleared));
        return kept == 0 ? uint64_t(4) : 4 * uint64_t(kept) + 8; // one record of background, or two at most
      });
    const uint64_t trimmedBytes = trimmed.summary().bytesSentTotal;
    EXPECT_EQ(dense.summary().bytesSentTotal, denseTraffic.sent) << scene.describe();
    EXPECT_LE(trimmedBytes, bound.sent) << scene.describe();
    EXPECT_LT(bound.sent, denseTraffic.sent + 4 * denseTraffic.transfers) << "untrimmed spans would pass too";
  }
}

// A compressed frame's spans travel dense even with trimming on (spanEncoding): before the codec,
// the payload is the dense prediction to the byte, and its images are the trimmed frames'.
TEST(SLICTraffic, CompressedFramesAreNotTrimmed)
{
  Communicator comm(MPI_COMM_WORLD);
  StrategyOptions trimmedOptions;
  trimmedOptions.trimSpanEnds = true;
  StrategyOptions compressedOptions = trimmedOptions;
  compressedOptions.compression = Compression::LZ4;
  SLICStrategy trimmed(comm, trimmedOptions), compressed(comm, compressedOptions);
  for (int view = 0; view < 5; ++view)
  {
    SceneFrame scene(comm, 187, 151 + view, PixelFormat::RGBA8, view, 0, 0);
    Image trimmedResult = scene.result;
    trimmed.composite(scene.frame, scene.local.view(), trimmedResult.view());
    compressed.composite(scene.frame, scene.local.view(), scene.result.view());
    if (comm.rank() != 0 || comm.size() < 2)
    {
      continue;
    }
    const Traffic dense =
      predictFromSchedule(
      compressed.schedule(), 0, HostFinishes(compressed, scene.frame, comm.size(), compressedOptions.assignment), 4);
    ASSERT_GT(dense.transfers, 0u) << scene.describe();
    EXPECT_EQ(compressed.summary().payloadBytesSentTotal, dense.sent) << scene.describe();
    EXPECT_NE(trimmed.summary().payloadBytesSentTotal, dense.sent) << "the trimmed frame must differ to prove it";
    EXPECT_EQ(std::memcmp(trimmedResult.view().color, scene.result.view().color, trimmedResult.view().colorBytes), 0)
      << scene.describe();
  }
}

// The schedule is kept from frame to frame only while its inputs are the same: frames that change
// one input at a time, through one strategy, each give what a fresh strategy gives.
TEST(SLICTraffic, AKeptScheduleIsUsedOnlyForTheSameInputs)
{
  Communicator comm(MPI_COMM_WORLD);
  SLICStrategy kept(comm, {});
  SceneFrame scene(comm, 120, 90, PixelFormat::RGBA8, 1, 0, 0);
  // Each frame changes one input of the one before it.
  std::vector<FrameDescription> frames(6, scene.frame);
  frames[2].marginPixels = 2;
  frames[3] = frames[2];
  frames[3].bounds.back().max.x() += 0.25; // the last box grows: its footprint must follow
  frames[4] = frames[3];
  frames[4].viewProjection = orbitCamera(scene.frame.bounds[0], sphereDirections(7)[1], 120, 90);
  frames[5] = frames[4];
  frames[5].hostRank = comm.size() - 1;
  for (size_t f = 0; f < frames.size(); ++f)
  {
    const bool isHost = comm.rank() == frames[f].hostRank;
    Image keptResult, freshResult;
    keptResult.resize(PixelFormat::RGBA8, isHost ? 120 : 0, isHost ? 90 : 0, false);
    freshResult = keptResult;
    kept.composite(frames[f], scene.local.view(), keptResult.view());
    SLICStrategy fresh(comm, {});
    fresh.composite(frames[f], scene.local.view(), freshResult.view());
    EXPECT_EQ(kept.schedule().spans.size(), fresh.schedule().spans.size()) << "frame " << f;
    EXPECT_EQ(kept.summary().bytesSentTotal, fresh.summary().bytesSentTotal) << "frame " << f;
    if (isHost)
    {
      EXPECT_TRUE(sameColor(keptResult.view(), freshResult.view())) << "frame " << f;
    }
  }
}
