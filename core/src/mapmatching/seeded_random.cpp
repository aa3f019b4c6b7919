// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/mapmatching/seeded_random.hpp"

#include <cmath>
#include <cstdlib>

namespace headway {

namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// The ziggurat's tables: 128 layers of equal area under exp(−x²/2), the base layer holding the
// tail beyond r. k: acceptance thresholds (scaled to 2³¹), w: layer widths per unit of the 32-bit
// draw, f: exp(−x²/2) at each layer's edge.
struct Ziggurat {
  static constexpr double r = 3.442619855899;
  static constexpr double area = 9.91256303526217e-3;
  std::array<std::uint32_t, 128> k{};
  std::array<double, 128> w{}, f{};
  Ziggurat() {
    const double m = 2147483648.0;  // 2³¹
    double d = r, t = r;
    const double q = area / std::exp(-0.5 * d * d);
    k[0] = static_cast<std::uint32_t>((d / q) * m);
    k[1] = 0;
    w[0] = q / m;
    w[127] = d / m;
    f[0] = 1.0;
    f[127] = std::exp(-0.5 * d * d);
    for (int i = 126; i >= 1; --i) {
      d = std::sqrt(-2.0 * std::log(area / d + std::exp(-0.5 * d * d)));
      k[static_cast<std::size_t>(i) + 1] = static_cast<std::uint32_t>((d / t) * m);
      t = d;
      f[static_cast<std::size_t>(i)] = std::exp(-0.5 * d * d);
      w[static_cast<std::size_t>(i)] = d / m;
    }
  }
};

const Ziggurat& ziggurat() {
  static const Ziggurat z;
  return z;
}

}  // namespace

SeededRandom::SeededRandom(std::uint64_t seed) {
  for (auto& v : s_) v = splitmix64(seed);
}

std::uint64_t SeededRandom::next_u64() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double SeededRandom::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double SeededRandom::normal() {
  const Ziggurat& z = ziggurat();
  const auto hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(next_u64() >> 32));
  const std::uint32_t layer = static_cast<std::uint32_t>(hz) & 127u;
  if (static_cast<std::uint32_t>(std::abs(static_cast<std::int64_t>(hz))) < z.k[layer]) return hz * z.w[layer];
  return normal_tail_or_wedge(hz, layer);
}

double SeededRandom::normal_tail_or_wedge(std::int32_t hz, std::uint32_t layer) {
  const Ziggurat& z = ziggurat();
  for (;;) {
    const double x = hz * z.w[layer];
    if (layer == 0) {  // the tail beyond r (Marsaglia's method)
      double tx = 0.0, ty = 0.0;
      do {
        tx = -std::log(1.0 - uniform()) / Ziggurat::r;
        ty = -std::log(1.0 - uniform());
      } while (ty + ty < tx * tx);
      return hz > 0 ? Ziggurat::r + tx : -Ziggurat::r - tx;
    }
    if (z.f[layer] + uniform() * (z.f[layer - 1] - z.f[layer]) < std::exp(-0.5 * x * x)) return x;
    hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(next_u64() >> 32));
    layer = static_cast<std::uint32_t>(hz) & 127u;
    if (static_cast<std::uint32_t>(std::abs(static_cast<std::int64_t>(hz))) < z.k[layer]) return hz * z.w[layer];
  }
}

}  // namespace headway
