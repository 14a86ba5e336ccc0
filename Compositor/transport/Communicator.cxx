#include "transport/Communicator.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace slic
{
namespace
{
void check(int status, const char* what)
{
  if (status != MPI_SUCCESS)
  {
    throw std::runtime_error(std::string("SLIC: ") + what + " failed");
  }
}

size_t chunkCount(size_t bytes)
{
  return (bytes + Communicator::ChunkBytes - 1) / Communicator::ChunkBytes;
}
} // namespace

Communicator::Communicator(MPI_Comm comm)
{
  check(MPI_Comm_dup(comm, &comm_), "MPI_Comm_dup");
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

Communicator::~Communicator()
{
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized && comm_ != MPI_COMM_NULL)
  {
    MPI_Comm_free(&comm_);
  }
}

void Communicator::postSend(RequestSet& set, int destination, int tag, const void* data, size_t bytes)
{
  postSendUpTo(set, destination, tag, data, bytes, bytes);
}

void Communicator::postReceive(RequestSet& set, int source, int tag, void* data, size_t bytes)
{
  postReceiveUpTo(set, source, tag, data, bytes, nullptr);
  traffic_.bytesReceived += bytes;
}

// Room for a message of `chunks` requests, so that posting it cannot throw part-way: a message is
// posted whole or not at all, and a rank that fails knows which of its peers' messages it still owes.
void Communicator::reserveChunks(RequestSet& set, size_t chunks)
{
  // Growing by doubling, as push_back would: reserving exactly what is needed would copy every
  // vector on every post while a frame's sets grow.
  const auto reserve = [](auto& vector, size_t needed) {
    if (vector.capacity() < needed)
    {
      vector.reserve(std::max(needed, 2 * vector.capacity()));
    }
  };
  const size_t requests = set.requests_.size() + chunks;
  reserve(set.requests_, requests);
  reserve(set.receivedBytes_, requests);
  reserve(set.messageOf_, requests);
  reserve(set.completed_, requests);
  reserve(set.chunksLeft_, set.chunksLeft_.size() + 1);
  reserve(set.compressedOf_, set.compressedOf_.size() + 1);
}

int Communicator::startMessage(RequestSet& set, size_t chunks)
{
  if (chunks == 0)
  {
    return -1;
  }
  reserveChunks(set, chunks);
  set.chunksLeft_.push_back(uint32_t(chunks));
  set.compressedOf_.push_back(-1);
  return int(set.chunksLeft_.size() - 1);
}

void Communicator::postSendUpTo(
  RequestSet& set, int destination, int tag, const void* data, size_t bytes, size_t capacity)
{
  postSendChunks(set, destination, tag, data, bytes, capacity);
  traffic_.payloadBytesSent += bytes;
}

// Chunk i of a message carries bytes [i * ChunkBytes, (i + 1) * ChunkBytes) of it, possibly none
// when the message is shorter than its capacity. Counts the bytes on the wire.
void Communicator::postSendChunks(
  RequestSet& set, int destination, int tag, const void* data, size_t bytes, size_t capacity)
{
  if (sendsBeforeFailure_ >= 0 && sendsBeforeFailure_-- == 0)
  {
    throw std::runtime_error("SLIC: a send could not be posted (injected test fault)");
  }
  const char* base = static_cast<const char*>(data);
  const int message = startMessage(set, chunkCount(capacity)); // the last that can throw
  for (size_t chunk = 0, chunks = chunkCount(capacity); chunk < chunks; ++chunk)
  {
    const size_t start = std::min(bytes, chunk * ChunkBytes);
    const size_t length = std::min(ChunkBytes, bytes - start);
    set.requests_.emplace_back();
    set.receivedBytes_.push_back(nullptr);
    set.messageOf_.push_back(uint32_t(message));
    set.completed_.push_back(0);
    check(MPI_Isend(base + start, static_cast<int>(length), MPI_BYTE, destination, tag, comm_,
            &set.requests_.back()),
      "MPI_Isend");
    ++traffic_.messagesSent;
  }
  traffic_.bytesSent += bytes;
}

uint8_t* RequestSet::stage(size_t bytes)
{
  if (stagingUsed_ == staging_.size())
  {
    staging_.emplace_back(); // moving the others keeps their buffers where pending requests point
  }
  std::vector<uint8_t>& buffer = staging_[stagingUsed_++];
  buffer.resize(bytes);
  return buffer.data();
}

void Communicator::postCompressedSendUpTo(RequestSet& set, int destination, int tag, const void* data, size_t bytes,
  size_t capacity, MessageCompressor& compressor)
{
  if (!compressor.compresses() || capacity == 0 || bytes == 0)
  {
    // An empty payload is an empty message, compressed or not: no staging to allocate.
    postSendUpTo(set, destination, tag, data, bytes, compressor.capacity(capacity));
    return;
  }
  const double start = now();
  uint8_t* message = set.stage(compressor.capacity(capacity));
  const size_t length = compressor.compress(static_cast<const uint8_t*>(data), bytes, message);
  traffic_.codecSeconds += now() - start;
  postSendChunks(set, destination, tag, message, length, compressor.capacity(capacity));
  traffic_.payloadBytesSent += bytes;
}

int Communicator::postCompressedReceiveUpTo(RequestSet& set, int source, int tag, void* data, size_t capacity,
  size_t* received, MessageCompressor& compressor)
{
  if (!compressor.compresses() || capacity == 0)
  {
    return postReceiveUpTo(set, source, tag, data, capacity, received);
  }
  const size_t wire = compressor.capacity(capacity);
  uint8_t* staging = set.stage(wire);
  set.compressedReceives_.push_back({ &compressor, staging, 0, static_cast<uint8_t*>(data), capacity, received });
  *received = 0;
  const int message = postReceiveUpTo(set, source, tag, staging, wire, &set.compressedReceives_.back().arrived);
  set.compressedOf_[size_t(message)] = int32_t(set.compressedReceives_.size() - 1);
  return message;
}

int Communicator::postReceiveUpTo(RequestSet& set, int source, int tag, void* data, size_t capacity, size_t* received)
{
  if (receivesBeforeFailure_ >= 0 && receivesBeforeFailure_-- == 0)
  {
    throw std::runtime_error("SLIC: a receive could not be posted (injected test fault)");
  }
  char* cursor = static_cast<char*>(data);
  if (received)
  {
    *received = 0;
  }
  const int message = startMessage(set, chunkCount(capacity)); // the last that can throw
  for (size_t chunk = 0, chunks = chunkCount(capacity); chunk < chunks; ++chunk)
  {
    const size_t length = std::min(ChunkBytes, capacity - chunk * ChunkBytes);
    set.requests_.emplace_back();
    set.receivedBytes_.push_back(received);
    set.messageOf_.push_back(uint32_t(message));
    set.completed_.push_back(0);
    check(MPI_Irecv(cursor, static_cast<int>(length), MPI_BYTE, source, tag, comm_, &set.requests_.back()),
      "MPI_Irecv");
    cursor += length;
    ++traffic_.messagesReceived;
  }
  return message;
}

void Communicator::waitAll(RequestSet& set)
{
  if (!set.requests_.empty())
  {
    set.statuses_.resize(set.requests_.size());
    check(MPI_Waitall(static_cast<int>(set.requests_.size()), set.requests_.data(), set.statuses_.data()),
      "MPI_Waitall");
  }
  for (size_t i = 0; i < set.requests_.size(); ++i)
  {
    if (!set.completed_[i])
    {
      completeRequest(set, i, set.statuses_[i]);
    }
  }
  clear(set);
}

int Communicator::waitAnyMessage(RequestSet& set)
{
  while (!set.requests_.empty())
  {
    int index = MPI_UNDEFINED;
    MPI_Status status;
    check(MPI_Waitany(static_cast<int>(set.requests_.size()), set.requests_.data(), &index, &status), "MPI_Waitany");
    if (index == MPI_UNDEFINED)
    {
      break;
    }
    set.completed_[size_t(index)] = 1;
    if (completeRequest(set, size_t(index), status))
    {
      return int(set.messageOf_[size_t(index)]);
    }
  }
  clear(set);
  return -1;
}

// Counts what a request brought and, once its message is whole, decompresses it. True then.
bool Communicator::completeRequest(RequestSet& set, size_t request, const MPI_Status& status)
{
  if (set.receivedBytes_[request])
  {
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    if (truncateNextBoundedReceive_ && count > 0)
    {
      truncateNextBoundedReceive_ = false;
      count /= 2;
    }
    *set.receivedBytes_[request] += size_t(count);
    traffic_.bytesReceived += size_t(count);
  }
  const uint32_t message = set.messageOf_[request];
  if (--set.chunksLeft_[message] > 0)
  {
    return false;
  }
  if (set.compressedOf_[message] >= 0)
  {
    const double start = now();
    RequestSet::CompressedReceive& compressed = set.compressedReceives_[size_t(set.compressedOf_[message])];
    size_t payload = 0;
    const bool decoded = compressed.compressor->decompress(
      compressed.staging, compressed.arrived, compressed.payload, compressed.payloadCapacity, &payload);
    *compressed.received = decoded ? payload : 0;
    traffic_.codecSeconds += now() - start;
  }
  return true;
}

void Communicator::discardReceiveUpTo(int source, int tag, size_t capacity, const MessageCompressor& compressor)
{
  for (size_t chunk = 0, chunks = chunkCount(compressor.capacity(capacity)); chunk < chunks; ++chunk)
  {
    MPI_Message message;
    MPI_Status status;
    check(MPI_Mprobe(source, tag, comm_, &message, &status), "MPI_Mprobe");
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    discarded_.resize(size_t(count));
    check(MPI_Mrecv(discarded_.data(), count, MPI_BYTE, &message, &status), "MPI_Mrecv");
    traffic_.bytesReceived += size_t(count);
    ++traffic_.messagesReceived;
  }
}

void Communicator::clear(RequestSet& set)
{
  set.requests_.clear();
  set.receivedBytes_.clear();
  set.messageOf_.clear();
  set.completed_.clear();
  set.chunksLeft_.clear();
  set.compressedOf_.clear();
  set.compressedReceives_.clear();
  set.stagingUsed_ = 0;
}

void Communicator::barrier()
{
  check(MPI_Barrier(comm_), "MPI_Barrier");
}

void Communicator::allReduceMax(uint64_t* values, int count)
{
  check(MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_UINT64_T, MPI_MAX, comm_), "MPI_Allreduce");
}

void Communicator::allReduceMax(double* values, int count)
{
  check(MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_MAX, comm_), "MPI_Allreduce");
}

void Communicator::allReduceSum(uint64_t* values, int count)
{
  check(MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_UINT64_T, MPI_SUM, comm_), "MPI_Allreduce");
}

void Communicator::allGather(const void* local, size_t bytes, void* all)
{
  check(MPI_Allgather(local, static_cast<int>(bytes), MPI_BYTE, all, static_cast<int>(bytes), MPI_BYTE, comm_),
    "MPI_Allgather");
}

void Communicator::abort(const std::string& message)
{
  std::fprintf(stderr, "%s\n", message.c_str());
  std::fflush(stderr);
  MPI_Abort(comm_, 1);
  std::abort(); // MPI_Abort does not return; this tells the compiler so
}

double Communicator::now() const
{
  return MPI_Wtime();
}

} // namespace slic
