#pragma once
// Lossless compression of whole messages, after packing (dense or active-pixel encoded), for links
// slow enough that bytes cost more than the codec's time. A message is its payload's length, then
// blocks of at most BlockBytes of payload, each filtered, then its compressed length and the
// codec's bytes; an empty payload is an empty message. The filter replaces every byte of a block
// but the first FilterStride with its difference from the byte FilterStride before it (modulo
// 256): RGBA8 volume pixels change slowly along a row, so the differences are small, repeat, and
// compress further, with zstd's entropy stage most of all.
// Sender and receiver derive the same bound from the payload's capacity, so a compressed message
// is still a bounded message of known capacity.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace slic
{

enum class Compression
{
  Off,
  LZ4,  // about 0.5 GB/s per core here, for links below a few Gbit/s
  Zstd, // level 1: smaller than LZ4 and slower, for the slowest links
  Auto, // chosen per frame from the measured link and codec (Strategy)
};

// One RGBA8 pixel, one float: the byte before in the same channel.
constexpr size_t FilterStride = 4;

// The filter and its inverse; out may not overlap in. Exposed for tests.
void subtractPrevious(const uint8_t* in, size_t bytes, uint8_t* out);
void addPrevious(uint8_t* bytes, size_t count);

const char* nameOf(Compression compression);
// "off", "lz4", "zstd" or "auto"; throws std::invalid_argument for any other name.
Compression compressionNamed(const char* name);

class MessageCompressor
{
public:
  // Blocks bound what one codec call handles (LZ4 takes int sizes) and the memory it touches.
  static constexpr size_t BlockBytes = size_t{ 1 } << 26;

  // compression is Off, LZ4 or Zstd; Off passes payloads through unchanged.
  explicit MessageCompressor(Compression compression = Compression::Off);
  ~MessageCompressor();
  MessageCompressor(MessageCompressor&&) noexcept;
  MessageCompressor& operator=(MessageCompressor&&) noexcept;

  Compression compression() const { return compression_; }
  bool compresses() const { return compression_ != Compression::Off; }

  // The most bytes a message of at most payloadCapacity payload bytes takes.
  size_t capacity(size_t payloadCapacity) const;
  // Writes the message for payload[0, bytes) to out, which holds capacity(bytes); returns its length.
  size_t compress(const uint8_t* payload, size_t bytes, uint8_t* out);
  // Writes the payload of message[0, bytes) to out, which holds payloadCapacity bytes; returns its
  // length, or false when the message does not decode into that.
  bool decompress(const uint8_t* message, size_t bytes, uint8_t* out, size_t payloadCapacity, size_t* payload);

private:
  struct Contexts; // the codec's reusable state (zstd's contexts)
  Compression compression_;
  std::unique_ptr<Contexts> contexts_;
  std::vector<uint8_t> filtered_; // the payload being compressed, filtered; reused
};

} // namespace slic
