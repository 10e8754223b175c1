#pragma once
// A prescribed quantity as a function of time: the cutter's force F(t), speed V(t), pressure P(t),
// or a drillstring boundary. Forms (docs/configuration.md, "Time profiles"):
//   constant                 value
//   sine sum                 mean · (1 + Σ_k P_k sin(2π f_k t + φ_k))
//   tabulated                linear interpolation in (t_i, v_i), held at the last value after the end
// A profile is plain data: reading it from YAML/CSV/HDF5 is in time_profile_config.hpp.
#include <string>
#include <vector>

namespace drillsim {

struct SineTerm {
  double amplitude = 0.0;  // P_k, as a fraction of the mean (-)
  double frequency = 0.0;  // f_k (Hz)
  double phase = 0.0;      // φ_k (rad)
};

class TimeProfile {
 public:
  enum class Kind { Constant, Sines, Tabulated };

  TimeProfile() = default;
  static TimeProfile constant(double value);
  static TimeProfile sines(double mean, std::vector<SineTerm> terms);
  /// `t` strictly increasing, same length as `v`, at least one point.
  static TimeProfile tabulated(std::vector<double> t, std::vector<double> v, std::string source = {});

  /// The value at time t (s).
  double operator()(double t) const;
  /// Its time derivative at t (per s); used by integrators that want it.
  double derivative(double t) const;
  Kind kind() const { return kind_; }
  /// The nominal mean: the constant, the sine mean, or the time average of the table.
  double mean() const;
  /// A lower and an upper bound of the values the profile takes.
  double lower_bound() const;
  double upper_bound() const;
  /// The shortest period present (s): 1/max f for sines, the smallest sample spacing of a table,
  /// infinity for a constant. Scenes refuse periods that span only a few timesteps.
  double shortest_period() const;
  /// The end of a table (s); infinity for the analytic forms.
  double end_time() const;
  const std::vector<SineTerm>& terms() const { return terms_; }
  const std::string& source() const { return source_; }
  /// One line for logs: "1e+06 · (1 + 0.2 sin 2π·300 t)".
  std::string describe() const;

 private:
  Kind kind_ = Kind::Constant;
  double mean_ = 0.0;
  std::vector<SineTerm> terms_;
  std::vector<double> t_, v_;
  std::string source_;
};

}  // namespace drillsim
