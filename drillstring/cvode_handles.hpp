#pragma once
// RAII for the SUNDIALS objects the drillstring uses: each handle frees itself, so an exception
// thrown between CVodeCreate and the end of a run leaks nothing. The context comes from
// SUNDIALS' own C++ wrapper (sundials::Context).
#include <memory>
#include <string>

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.hpp>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace drillsim::drillstring::sun {

struct NVectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDeleter>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using Cvode = std::unique_ptr<void, CvodeDeleter>;

/// CVODE's name for a return flag ("CV_TOO_MUCH_WORK"); CVodeGetReturnFlagName allocates it.
inline std::string cvode_flag_name(int flag) {
  char* s = CVodeGetReturnFlagName(flag);
  std::string out = s ? s : "unknown flag";
  free(s);
  return out;
}

}  // namespace drillsim::drillstring::sun
