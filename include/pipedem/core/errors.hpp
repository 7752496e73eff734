#pragma once
/// \file
/// \brief The two errors users see: bad input before the first step, and a run that went unstable.
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pipedem {

/// \brief Invalid input, raised before the first step. The message names the field, its value and
/// the allowed range.
class input_error : public std::invalid_argument {
 public:
  input_error(std::string_view field, double value, std::string_view allowed)
      : std::invalid_argument(compose(field, value, allowed)), field_(field) {}
  input_error(std::string_view field, std::string_view value, std::string_view allowed)
      : std::invalid_argument(std::string(field) + " = " + std::string(value) + " is invalid; allowed: " +
                              std::string(allowed)),
        field_(field) {}
  const std::string& field() const noexcept { return field_; }

 private:
  static std::string compose(std::string_view field, double value, std::string_view allowed) {
    std::ostringstream s;
    s.precision(6);
    s << field << " = " << value << " is invalid; allowed: " << allowed;
    return s.str();
  }
  std::string field_;
};

/// \brief A run that became unstable: names the step, the simulated time and the entity.
class instability_error : public std::runtime_error {
 public:
  instability_error(std::size_t step, double time_s, std::string_view entity, std::string_view what)
      : std::runtime_error(compose(step, time_s, entity, what)), step_(step), time_s_(time_s) {}
  std::size_t step() const noexcept { return step_; }
  double time_s() const noexcept { return time_s_; }

 private:
  static std::string compose(std::size_t step, double t, std::string_view entity, std::string_view what) {
    std::ostringstream s;
    s.precision(9);
    s << "unstable at step " << step << ", t = " << t << " s, " << entity << ": " << what;
    return s.str();
  }
  std::size_t step_;
  double time_s_;
};

namespace check {
// Validation helpers: each throws input_error naming the field. NaN fails every test.
inline void positive(std::string_view field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) throw input_error(field, v, "finite and > 0");
}
inline void non_negative(std::string_view field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) throw input_error(field, v, "finite and >= 0");
}
inline void finite(std::string_view field, double v) {
  if (!std::isfinite(v)) throw input_error(field, v, "a finite number");
}
inline void in_range(std::string_view field, double v, double lo, double hi, std::string_view allowed) {
  if (!(v >= lo && v <= hi)) throw input_error(field, v, allowed);
}
}  // namespace check

}  // namespace pipedem
