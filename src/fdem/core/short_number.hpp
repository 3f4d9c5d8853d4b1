#pragma once
/// \file A number as messages show it.
#include <sstream>
#include <string>

namespace fdem {

/// `v` as an ostream writes it (6 significant digits: 0.0005, 1e-12), for
/// messages.
inline std::string short_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// A time t [s] as "<t> s" with `digits` significant digits, for messages
/// that must tell times a step apart.
inline std::string seconds_text(double t, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << t << " s";
  return s.str();
}

}  // namespace fdem
