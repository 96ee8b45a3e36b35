#pragma once
// Reproducible random numbers, identical on every standard library: xoshiro256** seeded
// through SplitMix64, with our own conversions to doubles and bounded integers
// (std::uniform_*_distribution differ between libraries and are not used).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sf {

// Mixes a 64-bit value (SplitMix64 finaliser); used to derive independent stream seeds.
std::uint64_t mix64(std::uint64_t x);

class Rng {
public:
  // `stream` separates independent uses of one seed (network, cavities, tissue, ...).
  Rng(std::uint64_t seed, std::uint64_t stream);
  std::uint64_t next();
  double uniform();                           // in [0, 1), 53 random bits
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  std::uint64_t below(std::uint64_t n);       // uniform in [0, n), unbiased (rejection)
  bool bernoulli(double p) { return uniform() < p; }
  template <class T> void shuffle(T *first, std::size_t n)
  {
    for (std::size_t i = n; i > 1; --i) std::swap(first[i - 1], first[below(i)]);
  }

private:
  std::uint64_t s_[4];
};

// Named streams, so that adding a consumer never shifts another consumer's numbers.
enum class Stream : std::uint64_t { Network = 1, Cavities = 2, Tissue = 3, Linkers = 4, Inclusion = 5, NetworkLoops = 6 };
inline Rng make_rng(std::uint64_t seed, Stream s) { return Rng(seed, static_cast<std::uint64_t>(s)); }

// A -seed value: any integer in [0, 2^64), digits only (no sign, no truncation to PetscInt);
// otherwise InputError with the allowed range.
std::uint64_t parse_seed(const std::string &text);

// Seed of realisation `index` of an ensemble with base seed `seed` (independent of ranks).
inline std::uint64_t realisation_seed(std::uint64_t seed, std::uint64_t index) { return mix64(mix64(seed) ^ (index + 0x9e3779b97f4a7c15ULL)); }

} // namespace sf
