#include "hector/sweep/trial_rng.h"

namespace hector::sweep {
namespace {

// SplitMix64's output function
std::uint64_t Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

TrialRng::TrialRng(std::uint64_t seed, std::uint64_t trial)
    : state_(Mix(Mix(seed + 0x9E3779B97F4A7C15ULL) ^ (trial * 0xD1B54A32D192ED03ULL + 1))) {}

std::uint64_t TrialRng::Next() {
  state_ += 0x9E3779B97F4A7C15ULL;
  return Mix(state_);
}

double TrialRng::Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

}  // namespace hector::sweep
