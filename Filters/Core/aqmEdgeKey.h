// The key of an undirected edge between two node indices, for sorting or hashing edges.
#ifndef aqmEdgeKey_h
#define aqmEdgeKey_h

#include <algorithm>
#include <cstdint>

namespace aqm
{
/// The smaller index in the high 32 bits, the larger in the low ones: (a, b) and (b, a) give the
/// same key, and keys sort as the edges' (smaller, larger) pairs.
inline std::uint64_t EdgeKey(int a, int b)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) |
    static_cast<std::uint32_t>(std::max(a, b));
}
}

#endif
