#pragma once
// What one frame cost, per rank and summed over ranks.
#include "image/PixelAudit.h"
#include "transport/Communicator.h"

#include <cstdint>

namespace slic
{

struct PhaseSeconds
{
  double validate = 0.0; // the collective check of the frame
  double schedule = 0.0; // footprints, spans, assignment
  double exchange = 0.0; // pieces (or images) to the ranks that blend them
  double blend = 0.0;
  double collect = 0.0; // results to the host and assembly of the final image
  double total = 0.0;
};

struct Statistics
{
  PhaseSeconds seconds;
  TrafficCounters traffic;   // this rank's
  uint64_t spans = 0;        // in this rank's schedule (the host's holds every span)
  uint64_t blendedPixels = 0; // pixels this rank blended, counting each blend of two pieces once
  PixelAudit invalidInput;   // pixels of this rank's image that break the premultiplied contract
};

// The figures a benchmark reports, identical on every rank.
struct FrameSummary
{
  PhaseSeconds maxSeconds; // each phase's maximum over ranks
  uint64_t bytesSentTotal = 0;
  uint64_t bytesSentMaxRank = 0;
  uint64_t bytesIntoHost = 0;
  uint64_t messagesTotal = 0;
  uint64_t messagesMaxRank = 0;
  uint64_t spansTotal = 0; // distinct spans: the host's schedule
  uint64_t spansMaxRank = 0;
  uint64_t blendedPixelsMaxRank = 0;
  uint64_t invalidPixelsTotal = 0; // over every rank's audit
};

// Collective.
FrameSummary summarize(Communicator& communicator, const Statistics& local, int hostRank);

} // namespace slic
