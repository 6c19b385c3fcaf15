// Per-trial random numbers of a sweep (issue #18): trial K of a sweep with seed S draws from its
// own stream, seeded by (S, K) alone, so any trial is reproducible without running the others
// and a sharded sweep draws exactly what the unsharded one draws. SplitMix64 (Steele, Lea and
// Flood 2014): the same numbers on every platform and standard library, unlike the
// distributions of <random>.
#pragma once

#include <cstdint>

namespace hector::sweep {

/// The random stream of one trial. Every draw of a distribution takes exactly one Next(), so
/// the draws of a sweep file keep their values when later draws are added.
class TrialRng {
 public:
  /// The stream of trial `trial` of a sweep seeded with `seed`.
  TrialRng(std::uint64_t seed, std::uint64_t trial);
  /// Next 64 random bits.
  std::uint64_t Next();
  /// Uniform in [0, 1), 53 random bits.
  double Uniform();

 private:
  std::uint64_t state_;
};

}  // namespace hector::sweep
