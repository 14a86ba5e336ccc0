#pragma once
// FNV-1a over bytes: how ranks compare what they must hold alike without sending it.
#include <cstddef>
#include <cstdint>

namespace slic
{

constexpr uint64_t ChecksumBasis = 14695981039346656037ull;

inline uint64_t checksum(uint64_t hash, const void* data, size_t bytes)
{
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i)
  {
    hash = (hash ^ p[i]) * 1099511628211ull;
  }
  return hash;
}

} // namespace slic
