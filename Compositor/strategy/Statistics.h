#pragma once
// What one frame cost, per rank and over ranks, and what went wrong during its exchange.
#include "image/PixelAudit.h"
#include "strategy/Verdict.h"
#include "transport/Communicator.h"

#include <cstdint>
#include <vector>

namespace slic
{

struct PhaseSeconds
{
  double validate = 0.0; // the frame's agreement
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
  // Non-background pixels of this rank's image outside its footprint, which SLIC does not send
  // (counted with StrategyOptions::checkFootprints only).
  uint64_t pixelsOutsideFootprint = 0;
  ProblemSet faults; // found during the exchange, or deferred from the agreement
};

// One rank's figures as the summary gathers them.
struct RankFigures
{
  PhaseSeconds seconds;
  uint64_t bytesSent, messagesSent, bytesReceived, spans, blendedPixels, invalidPixels, alphaAtFarDepth,
    outsideFootprint, faults;
  uint64_t payloadBytesSent;
  double codecSeconds;
};

// The figures a benchmark reports, identical on every rank.
struct FrameSummary
{
  PhaseSeconds maxSeconds; // each phase's maximum over ranks
  std::vector<RankFigures> perRank; // in rank order
  uint64_t bytesSentTotal = 0;
  uint64_t bytesSentMaxRank = 0;
  uint64_t bytesIntoHost = 0;
  uint64_t messagesTotal = 0;
  uint64_t messagesMaxRank = 0;
  uint64_t spansTotal = 0; // distinct spans: the host's schedule
  uint64_t spansMaxRank = 0;
  uint64_t blendedPixelsMaxRank = 0;
  uint64_t invalidPixelsTotal = 0;       // over every rank's audit
  uint64_t alphaAtFarDepthTotal = 0;     // the same: z-buffer mode's alpha at depth 1 (PixelAudit.h)
  uint64_t pixelsOutsideFootprintTotal = 0;
  uint64_t payloadBytesSentTotal = 0; // before compression
  uint64_t bytesReceivedMaxRank = 0;
  double codecSecondsMaxRank = 0.0;
  Verdict faults; // every rank's faults; clean when the exchange succeeded everywhere
};

// Collective: one allgather of every rank's figures.
void summarize(Communicator& communicator, const Statistics& local, int hostRank, FrameSummary& summary);

} // namespace slic
