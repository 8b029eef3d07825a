#pragma once
// Counter-based random numbers for styling tools: value = hash(seed, stream, index), so the
// result of a parallel loop does not depend on the thread schedule and the numbers are the same
// on every platform (std:: distributions are not specified bit for bit across libraries).
#include <cstdint>

namespace coif::styling {

/// splitmix64 finaliser of seed mixed with a and b.
inline std::uint64_t hash64(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0) {
  std::uint64_t z = seed ^ (a * 0x9E3779B97F4A7C15ull) ^ (b * 0xC2B2AE3D27D4EB4Full);
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform double in [0, 1) from hash64(seed, a, b) (53 random bits).
inline double uniform01(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0) {
  return double(hash64(seed, a, b) >> 11) * 0x1.0p-53;
}

}  // namespace coif::styling
