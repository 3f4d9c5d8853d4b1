#include "fdem/bc/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fdem {

double Waveform::operator()(double t) const {
  const double phase = 2.0 * std::numbers::pi * frequency * t;
  switch (shape) {
    case Shape::cosine:
      return amplitude * std::cos(phase);
    case Shape::sine:
      return amplitude * std::sin(phase);
    case Shape::burst:
      if (t < 0 || t >= cycles / frequency) return 0.0;
      return amplitude * 0.5 * (1.0 - std::cos(phase / cycles)) * std::sin(phase);
    case Shape::ramp:
      return amplitude * std::clamp(t / ramp_time, 0.0, 1.0);
  }
  return 0.0;
}

Waveform make_waveform(const ExcitationSpec& spec, double extent) {
  Waveform w;
  w.frequency = spec.frequency;
  w.cycles = spec.cycles;
  w.ramp_time = spec.ramp_time > 0 ? spec.ramp_time : 1.0 / spec.frequency;
  if (spec.waveform == "sine") w.shape = Waveform::Shape::sine;
  if (spec.waveform == "burst") w.shape = Waveform::Shape::burst;
  if (spec.waveform == "ramp") w.shape = Waveform::Shape::ramp;
  const double omega = 2.0 * std::numbers::pi * spec.frequency;
  if (spec.velocity_amplitude) w.amplitude = *spec.velocity_amplitude;
  if (spec.displacement_amplitude) w.amplitude = omega * *spec.displacement_amplitude;  // eq. 8
  if (spec.strain) w.amplitude = omega * extent * *spec.strain;                         // eq. 9
  return w;
}

}  // namespace fdem
