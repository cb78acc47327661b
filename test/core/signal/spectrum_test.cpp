#include <gtest/gtest.h>

#include <cmath>

#include "vbi_monitor/core/signal/spectrum.h"

namespace vbi {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Spectrum, SinusoidPeakIsLocatedWellBelowABinAndAmplitudeIsScaled) {
  const double fs = 100.0, f0 = 4.7779, amp = 0.3;
  const int n = 1000;  // 10 s, as the paper's free-decay window
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = amp * std::sin(2.0 * kPi * f0 * i / fs + 0.4);
  const AmplitudeSpectrum s = amplitudeSpectrum(x, fs);
  const auto peaks = findSpectralPeaks(s, {});
  ASSERT_FALSE(peaks.empty());
  // A bin of the padded FFT is fs / 4096 = 0.0244 Hz; Hann + 4x padding bias < 0.1 % of a bin
  // (field reference), so 1e-3 of the raw resolution 0.1 Hz is generous: 1e-4 Hz.
  EXPECT_NEAR(peaks[0].frequency_hz, f0, 1e-4);
  EXPECT_NEAR(peaks[0].amplitude, amp, 0.02 * amp);  // scalloping at the peak bin < 2 %
}

TEST(Spectrum, TwoModesAreFoundLargestFirst) {
  const double fs = 200.0;
  const int n = 4000;
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) {
    const double t = i / fs;
    x[i] = 1.0 * std::exp(-0.1 * t) * std::sin(2 * kPi * 3.1 * t) +
           0.4 * std::exp(-0.2 * t) * std::sin(2 * kPi * 11.3 * t);
  }
  PeakOptions o;
  o.max_peaks = 2;
  const auto p = findSpectralPeaks(amplitudeSpectrum(x, fs), o);
  ASSERT_EQ(p.size(), 2u);
  // Damped: the peak sits at the damped frequency, within a few thousandths of a Hz here.
  EXPECT_NEAR(p[0].frequency_hz, 3.1, 5e-3);
  EXPECT_NEAR(p[1].frequency_hz, 11.3, 5e-3);
}

TEST(Spectrum, BadInputIsRejected) {
  EXPECT_THROW(amplitudeSpectrum(Eigen::VectorXd::Zero(3), 100.0), std::invalid_argument);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(64);
  x[5] = std::nan("");
  EXPECT_THROW(amplitudeSpectrum(x, 100.0), std::invalid_argument);
  EXPECT_THROW(amplitudeSpectrum(Eigen::VectorXd::Zero(64), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace vbi
