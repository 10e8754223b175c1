#pragma once
// What the drillstring needs to know about the bit: how fast it drills and how much torque it
// takes, as functions of weight on bit, bit speed and bottomhole pressure. The drillstring never
// sees a bit layout: the app fills this interface from the bit model (through a response surface),
// tests and quick studies use the analytic laws beside it.
//
// Convention: `omega` >= 0 is the forward bit speed. The caller (bit_contact.hpp) applies the
// stick regularisation and the direction of rotation; a response only describes a turning bit.
#include <string>

namespace drillsim::drillstring {

class BitResponse {
 public:
  virtual ~BitResponse() = default;
  /// Rate of penetration, m/s, for WOB (N, >= 0), forward bit speed omega (rad/s, >= 0), BHP (Pa).
  /// Must be 0 at WOB = 0 and at omega = 0 and continuous, so that the hole stops with the bit.
  virtual double rop(double wob, double omega, double bhp) const = 0;
  /// Torque on bit, N m, for a turning bit (the sign of rotation is applied by the caller).
  virtual double tob(double wob, double omega, double bhp) const = 0;
  /// One line for logs and summaries.
  virtual std::string describe() const = 0;
  /// Queries that left the response's range and were clamped (tabulated responses only).
  virtual long clamped_queries() const { return 0; }
};

}  // namespace drillsim::drillstring
