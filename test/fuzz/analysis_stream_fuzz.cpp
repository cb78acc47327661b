// libFuzzer target: the analysis of a stream of samples. The input is read as (stamp, value)
// pairs of doubles (NaN, Inf, backwards stamps, gaps, huge values all included); the buffer,
// the free-decay detector, window extraction, filters, FFT and damping estimate must never
// crash, hang or produce a non-finite identified frequency.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "vbi_monitor/core/signal/butterworth.h"
#include "vbi_monitor/core/signal/free_decay_detector.h"
#include "vbi_monitor/core/signal/modal_identification.h"
#include "vbi_monitor/core/signal/sample_buffer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vbi::SampleBuffer buffer(60.0);
  vbi::FreeDecayDetector detector;
  const std::size_t n = std::min<std::size_t>(size / 16, 20000);
  for (std::size_t i = 0; i < n; ++i) {
    double t = 0.0, v = 0.0;
    std::memcpy(&t, data + 16 * i, 8);
    std::memcpy(&v, data + 16 * i + 8, 8);
    if (buffer.push(t, v) == vbi::SampleBuffer::PushResult::kAccepted) detector.push(t, v);
  }
  if (buffer.empty()) return 0;
  const double interval = buffer.medianInterval();
  if (!(interval > 1e-4) || !(interval < 1.0)) return 0;  // the node refuses such streams
  const double fs = 1.0 / interval;
  const double t1 = buffer.latest(), t0 = std::max(buffer.earliest(), t1 - 20.0);
  if (!(t1 - t0 > 1.0)) return 0;
  Eigen::VectorXd x;
  std::string why;
  if (!buffer.extract(t0, t1, fs, 0.05, x, why)) return 0;
  try {
    const double hp = 0.5, lp = std::min(20.0, 0.4 * fs);
    if (!(lp > hp)) return 0;
    const auto h = vbi::designButterworth(4, hp, fs, vbi::FilterType::kHighPass);
    const auto l = vbi::designButterworth(4, lp, fs, vbi::FilterType::kLowPass);
    const Eigen::VectorXd band = vbi::zeroPhaseFilter(l, vbi::zeroPhaseFilter(h, x));
    if (!band.allFinite()) return 0;  // overflow of huge inputs: the node discards such windows
    vbi::ModalIdentificationOptions o;
    o.peaks.min_hz = hp;
    o.peaks.max_hz = lp;
    for (const auto& m : vbi::identifyModes(band, fs, o)) {
      if (!std::isfinite(m.frequency_hz)) std::abort();
    }
  } catch (const std::invalid_argument&) {
    // documented refusals (too few samples for the filter padding, bad cut-offs)
  }
  return 0;
}
