#include "image/MessageCompression.h"

#include <lz4.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace slic
{
namespace
{
constexpr size_t HeaderBytes = sizeof(uint64_t);
constexpr size_t BlockHeaderBytes = sizeof(uint32_t);
constexpr uint32_t StoredRaw = uint32_t{ 1 } << 31; // a block the codec could not shrink travels as it is
constexpr int ZstdLevel = 1;

size_t blockCount(size_t payload)
{
  return (payload + MessageCompressor::BlockBytes - 1) / MessageCompressor::BlockBytes;
}

template <typename T>
T readAt(const uint8_t* at)
{
  T value;
  std::memcpy(&value, at, sizeof(T));
  return value;
}

template <typename T>
void writeAt(uint8_t* at, T value)
{
  std::memcpy(at, &value, sizeof(T));
}

// The filter's byte loops, readable: each byte less (or plus, restored) the byte a stride before.
void subtractBytes(const uint8_t* in, size_t from, size_t bytes, uint8_t* out)
{
  for (size_t i = from; i < bytes; ++i)
  {
    out[i] = uint8_t(in[i] - (i >= FilterStride ? in[i - FilterStride] : 0));
  }
}

void addBytes(uint8_t* bytes, size_t from, size_t count)
{
  for (size_t i = from; i < count; ++i)
  {
    bytes[i] = uint8_t(bytes[i] + (i >= FilterStride ? bytes[i - FilterStride] : 0));
  }
}
static_assert(FilterStride == 4, "the vector filter shifts by one 32-bit lane");
} // namespace

// Fast path (SSE2, every x86-64) for the byte loops: 16 bytes a step. The inverse is a prefix sum
// over the four 32-bit lanes (shift and add twice), plus the last lane restored before it.
// Filtering whole images at 16 ranks on 2 cores, the word-wise loops cost more than the bytes
// they saved (Benchmarks.md, "The delta filter").
void subtractPrevious(const uint8_t* in, size_t bytes, uint8_t* out)
{
  size_t done = 0;
#if defined(__SSE2__)
  for (; done + 16 <= bytes; done += 16)
  {
    const __m128i now = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + done));
    const __m128i before = done == 0 ? _mm_slli_si128(now, 4)
                                     : _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + done - FilterStride));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + done), _mm_sub_epi8(now, before));
  }
#endif
  subtractBytes(in, done, bytes, out);
}

void addPrevious(uint8_t* bytes, size_t count)
{
  size_t done = 0;
#if defined(__SSE2__)
  __m128i restored = _mm_setzero_si128();
  for (; done + 16 <= count; done += 16)
  {
    __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bytes + done));
    x = _mm_add_epi8(x, _mm_slli_si128(x, 4));
    x = _mm_add_epi8(x, _mm_slli_si128(x, 8));
    restored = _mm_add_epi8(x, _mm_shuffle_epi32(restored, 0xff));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(bytes + done), restored);
  }
#endif
  addBytes(bytes, done, count);
}

const char* nameOf(Compression compression)
{
  switch (compression)
  {
    case Compression::Off: return "off";
    case Compression::LZ4: return "lz4";
    case Compression::Zstd: return "zstd";
    case Compression::Auto: return "auto";
  }
  return "";
}

Compression compressionNamed(const char* name)
{
  for (const Compression c : { Compression::Off, Compression::LZ4, Compression::Zstd, Compression::Auto })
  {
    if (std::strcmp(name, nameOf(c)) == 0)
    {
      return c;
    }
  }
  throw std::invalid_argument(std::string("SLIC: no compression is called '") + name + "' (off, lz4, zstd, auto)");
}

struct MessageCompressor::Contexts
{
  ZSTD_CCtx* compress = ZSTD_createCCtx();
  ZSTD_DCtx* decompress = ZSTD_createDCtx();
  ~Contexts()
  {
    ZSTD_freeCCtx(compress);
    ZSTD_freeDCtx(decompress);
  }
};

MessageCompressor::MessageCompressor(Compression compression)
  : compression_(compression)
{
  if (compression == Compression::Auto)
  {
    throw std::invalid_argument("SLIC: a message compressor needs a codec, not auto");
  }
  if (compression == Compression::Zstd)
  {
    contexts_ = std::make_unique<Contexts>();
    if (!contexts_->compress || !contexts_->decompress)
    {
      throw std::bad_alloc();
    }
  }
}

MessageCompressor::~MessageCompressor() = default;
MessageCompressor::MessageCompressor(MessageCompressor&&) noexcept = default;
MessageCompressor& MessageCompressor::operator=(MessageCompressor&&) noexcept = default;

// A block never takes more than its raw bytes: one the codec cannot shrink is stored raw. A
// message that can hold nothing is not sent at all, compressed or not.
size_t MessageCompressor::capacity(size_t payloadCapacity) const
{
  return compresses() && payloadCapacity > 0 ? HeaderBytes + blockCount(payloadCapacity) * BlockHeaderBytes + payloadCapacity
                      : payloadCapacity;
}

size_t MessageCompressor::compress(const uint8_t* payload, size_t bytes, uint8_t* out)
{
  if (bytes == 0)
  {
    return 0;
  }
  if (!compresses())
  {
    std::memcpy(out, payload, bytes);
    return bytes;
  }
  writeAt<uint64_t>(out, bytes);
  uint8_t* cursor = out + HeaderBytes;
  for (size_t done = 0; done < bytes; done += BlockBytes)
  {
    const size_t block = std::min(BlockBytes, bytes - done);
    // Filtered a block at a time, so that the scratch never exceeds one block.
    filtered_.resize(block);
    subtractPrevious(payload + done, block, filtered_.data());
    const uint8_t* filtered = filtered_.data();
    uint8_t* data = cursor + BlockHeaderBytes;
    size_t packed = 0;
    if (compression_ == Compression::LZ4)
    {
      packed = size_t(LZ4_compress_default(
        reinterpret_cast<const char*>(filtered), reinterpret_cast<char*>(data), int(block), int(block)));
    }
    else
    {
      const size_t result = ZSTD_compressCCtx(contexts_->compress, data, block, filtered, block, ZstdLevel);
      packed = ZSTD_isError(result) ? 0 : result;
    }
    if (packed == 0 || packed >= block)
    {
      std::memcpy(data, filtered, block);
      writeAt<uint32_t>(cursor, uint32_t(block) | StoredRaw);
      packed = block;
    }
    else
    {
      writeAt<uint32_t>(cursor, uint32_t(packed));
    }
    cursor = data + packed;
  }
  return size_t(cursor - out);
}

bool MessageCompressor::decompress(
  const uint8_t* message, size_t bytes, uint8_t* out, size_t payloadCapacity, size_t* payload)
{
  if (bytes == 0)
  {
    *payload = 0;
    return true;
  }
  if (!compresses())
  {
    if (bytes > payloadCapacity)
    {
      return false;
    }
    std::memcpy(out, message, bytes);
    *payload = bytes;
    return true;
  }
  if (bytes < HeaderBytes || readAt<uint64_t>(message) > payloadCapacity)
  {
    return false;
  }
  const size_t length = size_t(readAt<uint64_t>(message));
  const uint8_t* cursor = message + HeaderBytes;
  const uint8_t* end = message + bytes;
  for (size_t done = 0; done < length; done += BlockBytes)
  {
    const size_t block = std::min(BlockBytes, length - done);
    if (size_t(end - cursor) < BlockHeaderBytes)
    {
      return false;
    }
    const uint32_t header = readAt<uint32_t>(cursor);
    const size_t packed = header & ~StoredRaw;
    const uint8_t* data = cursor + BlockHeaderBytes;
    if (size_t(end - data) < packed)
    {
      return false;
    }
    size_t unpacked = 0;
    if (header & StoredRaw)
    {
      unpacked = packed == block ? (std::memcpy(out + done, data, block), block) : 0;
    }
    else if (compression_ == Compression::LZ4)
    {
      const int result = LZ4_decompress_safe(
        reinterpret_cast<const char*>(data), reinterpret_cast<char*>(out + done), int(packed), int(block));
      unpacked = result < 0 ? 0 : size_t(result);
    }
    else
    {
      const size_t result = ZSTD_decompressDCtx(contexts_->decompress, out + done, block, data, packed);
      unpacked = ZSTD_isError(result) ? 0 : result;
    }
    if (unpacked != block)
    {
      return false;
    }
    addPrevious(out + done, block);
    cursor = data + packed;
  }
  *payload = length;
  return cursor == end;
}

} // namespace slic
