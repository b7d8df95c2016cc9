// Random numbers for the sampled study designs, reproducible on every platform.
//
// The standard library's distributions (std::uniform_real_distribution, std::shuffle, ...) are
// implementation-defined, so a seed would give other cases with another compiler. Here every step
// is written out: SplitMix64 (Steele, Lea & Flood 2014; the generator of Java's SplittableRandom)
// for the 64-bit words, the top 53 bits for a double in [0, 1), and Fisher-Yates for permutations.
#pragma once

#include <cstdint>
#include <vector>

namespace spine::study {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : m_state(seed) {}
  std::uint64_t next();
  double uniform();                       // in [0, 1): (next() >> 11) * 2^-53
  std::uint64_t below(std::uint64_t n);   // in [0, n), n >= 1: floor(uniform() * n)
  // A random permutation of 0..n-1: Fisher-Yates from the last element down, swap i with below(i + 1).
  std::vector<int> permutation(int n);

 private:
  std::uint64_t m_state;
};

// The standard normal quantile Phi^-1(p) for p in (0, 1) (Acklam's rational approximation,
// relative error < 1.2e-9, refined by one Halley step on erfc).
double normalQuantile(double p);
// The standard normal distribution function Phi(x).
double normalCdf(double x);

}  // namespace spine::study
