#pragma once
// The only code that talks to MPI. Nonblocking point-to-point messages of any size (split below
// 2^31 bytes), of known or bounded length, a few small collectives, and counters of everything
// sent and received.
#include "image/MessageCompression.h"

#include <mpi.h>

#include <cstddef>
#include <deque>
#include <cstdint>
#include <string>
#include <vector>

namespace slic
{

struct TrafficCounters
{
  uint64_t bytesSent = 0; // on the wire, after compression
  uint64_t messagesSent = 0;
  uint64_t bytesReceived = 0;
  uint64_t messagesReceived = 0;
  uint64_t payloadBytesSent = 0; // before compression; bytesSent where nothing is compressed
  double codecSeconds = 0.0;     // compressing and decompressing
};

// Requests posted together and completed together.
class RequestSet
{
public:
  bool isEmpty() const { return requests_.empty(); }

private:
  friend class Communicator;
  // A compressed message received into staging, decompressed into the caller's buffer on completion.
  struct CompressedReceive
  {
    MessageCompressor* compressor;
    uint8_t* staging;
    size_t arrived; // what its requests add up to
    uint8_t* payload;
    size_t payloadCapacity;
    size_t* received;
  };
  uint8_t* stage(size_t bytes);

  std::vector<MPI_Request> requests_;
  std::vector<size_t*> receivedBytes_; // per request: where a bounded receive adds its length
  std::vector<uint32_t> messageOf_;    // per request: its message, in posting order
  std::vector<uint8_t> completed_;     // per request: already handed over by waitAnyMessage
  std::vector<uint32_t> chunksLeft_;   // per message
  std::vector<int32_t> compressedOf_;  // per message: its entry in compressedReceives_, or -1
  std::vector<MPI_Status> statuses_;
  std::deque<CompressedReceive> compressedReceives_; // a deque: requests point into it
  std::vector<std::vector<uint8_t>> staging_;         // compressed messages, kept across frames
  size_t stagingUsed_ = 0;
};

class Communicator
{
public:
  // Works on a duplicate of comm so that its messages never match the application's. Collective.
  explicit Communicator(MPI_Comm comm);
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // For a library that speaks MPI itself (IceT, in the benchmarks), over the same ranks.
  MPI_Comm handle() const { return comm_; }

  // Zero-byte messages are not sent: a schedule never posts one on either side.
  void postSend(RequestSet& set, int destination, int tag, const void* data, size_t bytes);
  void postReceive(RequestSet& set, int source, int tag, void* data, size_t bytes);
  // A message whose length the receiver knows only a bound of (active-pixel encoded pieces). Both
  // sides pass the same capacity, which fixes how many chunks travel; after waitAll, *received
  // holds the length that arrived. bytes must not exceed capacity.
  // The receives return the message's index in its set (in posting order, sends included), or -1
  // when nothing was posted (zero capacity).
  void postSendUpTo(RequestSet& set, int destination, int tag, const void* data, size_t bytes, size_t capacity);
  int postReceiveUpTo(RequestSet& set, int source, int tag, void* data, size_t capacity, size_t* received);
  // The same, compressed on the wire by compressor (both sides use the same codec; one that is off
  // passes through; a capacity of zero sends nothing, as uncompressed). A received message that
  // does not decompress is handed over as zero bytes, which no packed span reads as.
  void postCompressedSendUpTo(RequestSet& set, int destination, int tag, const void* data, size_t bytes,
    size_t capacity, MessageCompressor& compressor);
  int postCompressedReceiveUpTo(RequestSet& set, int source, int tag, void* data, size_t capacity, size_t* received,
    MessageCompressor& compressor);
  void waitAll(RequestSet& set);
  // Completes the set one message at a time, in the order they arrive: returns the index of a
  // message that has now arrived whole (its length and payload in place, as after waitAll), or -1
  // once every message has, and the set is then empty. Lets a receiver work on what has arrived
  // while the rest travels.
  int waitAnyMessage(RequestSet& set);
  // A rank that has failed receives, blocking, a bounded message it will not read, as much as
  // arrived and no more: empty messages from peers that failed too need no memory at all.
  void discardReceiveUpTo(int source, int tag, size_t capacity, const MessageCompressor& compressor);

  void barrier();
  void allReduceMax(uint64_t* values, int count);
  void allReduceMax(double* values, int count);
  void allReduceSum(uint64_t* values, int count);
  // Every rank's bytes, in rank order, on every rank.
  void allGather(const void* local, size_t bytes, void* all);
  double now() const;
  // Ends every process of the job with the message on stderr: the way out for a rank that cannot
  // finish a frame's messages, where returning would leave its peers waiting for ever.
  [[noreturn]] void abort(const std::string& message);

  const TrafficCounters& traffic() const { return traffic_; }
  void resetTraffic() { traffic_ = {}; }

  // Test-only fault injection: while set, the next bounded message this rank receives is handed
  // over with half its bytes, as a truncated or corrupt message would be.
  void setTruncateNextBoundedReceive(bool truncate) { truncateNextBoundedReceive_ = truncate; }
  // Test-only: once this rank has posted `sends` more sends, the next post throws instead, as a
  // failure part-way through an exchange would. Negative: never.
  void setFailSendPostAfter(int sends) { sendsBeforeFailure_ = sends; }
  // Test-only: the same for posting receives (a staging buffer that cannot be allocated).
  void setFailReceivePostAfter(int receives) { receivesBeforeFailure_ = receives; }

  // Messages at or above this size travel as several MPI messages with the same tag.
  static constexpr size_t ChunkBytes = size_t{ 1 } << 30;

private:
  void postSendChunks(RequestSet& set, int destination, int tag, const void* data, size_t bytes, size_t capacity);
  int startMessage(RequestSet& set, size_t chunks);
  static void reserveChunks(RequestSet& set, size_t chunks);
  bool completeRequest(RequestSet& set, size_t request, const MPI_Status& status);
  void clear(RequestSet& set);

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0;
  int size_ = 1;
  TrafficCounters traffic_;
  bool truncateNextBoundedReceive_ = false;
  std::vector<uint8_t> discarded_; // what discardReceiveUpTo received
  int sendsBeforeFailure_ = -1;
  int receivesBeforeFailure_ = -1;
};

} // namespace slic
