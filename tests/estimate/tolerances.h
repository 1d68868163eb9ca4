// Every tolerance of the estimator tests, in one place (STYLE 14), with the reason for its size.
#pragma once

namespace alphred::test {

// Central finite differences of the process and measurement functions: truncation ~h^2 |f'''|
// and rounding ~eps |f| / h are both near 1e-10 at h = 1e-5 (the functions are O(1)).
inline constexpr double kFdStep = 1e-5;
inline constexpr double kFdTol = 1e-7;

// x [+] (y [-] x) = y to rounding (Log near identity keeps full precision).
inline constexpr double kBoxTol = 1e-12;

// Monte Carlo consistency: M runs; the mean NEES over runs at a time t is chi^2(M n) / M for a
// consistent filter. With M = 24 and n = 27 the two-sided 95 % band of chi^2(648) / 24 is
// [24.1, 30.0] (Wilson-Hilferty). The test asserts the band on the time average over the
// checkpoints (tighter in truth, so the band is conservative) and that at most a quarter of the
// checkpoints fall outside it (5 % expected).
inline constexpr int kNeesRuns = 24;
inline constexpr double kNeesLow = 24.1;
inline constexpr double kNeesHigh = 30.0;

// The UKF and the EKF on a near-linear case (small attitude motion, small noise): the means
// differ by second-order terms, a small fraction of the estimated std (measured: 1e-3 sigma;
// with a ten times wider initial covariance 0.16 sigma, so the bound does discriminate).
inline constexpr double kUkfEkfSigmaFraction = 0.02;
inline constexpr double kUkfEkfCovRelTol = 0.01;

}  // namespace alphred::test
