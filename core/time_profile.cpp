#include "core/time_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace drillsim {

TimeProfile TimeProfile::constant(double value) {
  TimeProfile p;
  p.kind_ = Kind::Constant;
  p.mean_ = value;
  return p;
}

TimeProfile TimeProfile::sines(double mean, std::vector<SineTerm> terms) {
  TimeProfile p;
  p.kind_ = terms.empty() ? Kind::Constant : Kind::Sines;
  p.mean_ = mean;
  p.terms_ = std::move(terms);
  return p;
}

TimeProfile TimeProfile::tabulated(std::vector<double> t, std::vector<double> v, std::string source) {
  if (t.empty() || t.size() != v.size()) throw std::invalid_argument("tabulated profile: t and v must match and not be empty");
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) throw std::invalid_argument("tabulated profile: times must increase strictly");
  }
  TimeProfile p;
  p.kind_ = Kind::Tabulated;
  p.t_ = std::move(t);
  p.v_ = std::move(v);
  p.source_ = std::move(source);
  return p;
}

double TimeProfile::operator()(double t) const {
  switch (kind_) {
    case Kind::Constant:
      return mean_;
    case Kind::Sines: {
      double s = 1.0;
      for (const auto& k : terms_) s += k.amplitude * std::sin(2.0 * std::numbers::pi * k.frequency * t + k.phase);
      return mean_ * s;
    }
    case Kind::Tabulated: {
      if (t <= t_.front()) return v_.front();
      if (t >= t_.back()) return v_.back();
      const auto it = std::upper_bound(t_.begin(), t_.end(), t);
      const std::size_t i = static_cast<std::size_t>(it - t_.begin());
      const double w = (t - t_[i - 1]) / (t_[i] - t_[i - 1]);
      return v_[i - 1] + w * (v_[i] - v_[i - 1]);
    }
  }
  return mean_;
}

double TimeProfile::derivative(double t) const {
  switch (kind_) {
    case Kind::Constant:
      return 0.0;
    case Kind::Sines: {
      double s = 0.0;
      for (const auto& k : terms_) {
        const double w = 2.0 * std::numbers::pi * k.frequency;
        s += k.amplitude * w * std::cos(w * t + k.phase);
      }
      return mean_ * s;
    }
    case Kind::Tabulated: {
      if (t < t_.front() || t >= t_.back() || t_.size() < 2) return 0.0;
      const auto it = std::upper_bound(t_.begin(), t_.end(), t);
      const std::size_t i = static_cast<std::size_t>(it - t_.begin());
      return (v_[i] - v_[i - 1]) / (t_[i] - t_[i - 1]);
    }
  }
  return 0.0;
}

double TimeProfile::mean() const {
  if (kind_ != Kind::Tabulated) return mean_;
  if (t_.size() == 1) return v_.front();
  double area = 0.0;
  for (std::size_t i = 1; i < t_.size(); ++i) area += 0.5 * (v_[i] + v_[i - 1]) * (t_[i] - t_[i - 1]);
  return area / (t_.back() - t_.front());
}

double TimeProfile::lower_bound() const {
  if (kind_ == Kind::Tabulated) return *std::min_element(v_.begin(), v_.end());
  double a = 0.0;
  for (const auto& k : terms_) a += std::abs(k.amplitude);
  return mean_ >= 0 ? mean_ * (1.0 - a) : mean_ * (1.0 + a);
}

double TimeProfile::upper_bound() const {
  if (kind_ == Kind::Tabulated) return *std::max_element(v_.begin(), v_.end());
  double a = 0.0;
  for (const auto& k : terms_) a += std::abs(k.amplitude);
  return mean_ >= 0 ? mean_ * (1.0 + a) : mean_ * (1.0 - a);
}

double TimeProfile::shortest_period() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  switch (kind_) {
    case Kind::Constant:
      return inf;
    case Kind::Sines: {
      double fmax = 0.0;
      for (const auto& k : terms_) {
        if (k.amplitude != 0.0) fmax = std::max(fmax, k.frequency);
      }
      return fmax > 0 ? 1.0 / fmax : inf;
    }
    case Kind::Tabulated: {
      double dt = inf;
      for (std::size_t i = 1; i < t_.size(); ++i) dt = std::min(dt, t_[i] - t_[i - 1]);
      // A sampled signal resolves periods down to two samples (Nyquist).
      return 2.0 * dt;
    }
  }
  return inf;
}

double TimeProfile::end_time() const {
  return kind_ == Kind::Tabulated ? t_.back() : std::numeric_limits<double>::infinity();
}

std::string TimeProfile::describe() const {
  switch (kind_) {
    case Kind::Constant:
      return fmt::format("{:g}", mean_);
    case Kind::Sines: {
      std::string s = fmt::format("{:g} · (1", mean_);
      for (const auto& k : terms_) s += fmt::format(" + {:g} sin(2π·{:g} t{})", k.amplitude, k.frequency,
                                                   k.phase != 0 ? fmt::format(" + {:g}", k.phase) : "");
      return s + ")";
    }
    case Kind::Tabulated:
      return fmt::format("table of {} points over [{:g}, {:g}] s{}", t_.size(), t_.front(), t_.back(),
                         source_.empty() ? "" : " from " + source_);
  }
  return "";
}

}  // namespace drillsim
