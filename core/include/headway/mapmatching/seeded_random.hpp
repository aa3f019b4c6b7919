// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A small seeded random source whose sequence is the same on every platform and standard library
// (std::normal_distribution is not): xoshiro256** seeded by splitmix64, uniform doubles from its
// top 53 bits, and standard normals by Marsaglia and Tsang's ziggurat (128 layers), a few
// nanoseconds each, which is what a particle filter moving thousands of particles a step needs.
#include <array>
#include <cstdint>

namespace headway {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed = 1);
  std::uint64_t next_u64();
  double uniform();  ///< in [0, 1)
  double normal();   ///< mean 0, sd 1

 private:
  double normal_tail_or_wedge(std::int32_t hz, std::uint32_t layer);
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace headway
