#pragma once
// The seed mixing the synthetic scenes share (textures, sequences): not a public API.

#include <cstdint>

namespace packbot::perception::internal {

/// splitmix64's finaliser: a bijection that spreads every input bit over the output, so
/// nearby seeds (frame numbers, cell coordinates) give unrelated streams.
inline std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace packbot::perception::internal
