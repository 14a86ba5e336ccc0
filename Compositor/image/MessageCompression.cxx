#include "image/MessageCompression.h"

#include <lz4.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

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
} // namespace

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
    uint8_t* data = cursor + BlockHeaderBytes;
    size_t packed = 0;
    if (compression_ == Compression::LZ4)
    {
      packed = size_t(LZ4_compress_default(
        reinterpret_cast<const char*>(payload + done), reinterpret_cast<char*>(data), int(block), int(block)));
    }
    else
    {
      const size_t result = ZSTD_compressCCtx(contexts_->compress, data, block, payload + done, block, ZstdLevel);
      packed = ZSTD_isError(result) ? 0 : result;
    }
    if (packed == 0 || packed >= block)
    {
      std::memcpy(data, payload + done, block);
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
    cursor = data + packed;
  }
  *payload = length;
  return cursor == end;
}

} // namespace slic
