#pragma once
// The same binary gives the same bits on any x86-64 machine: glibc's libm picks, when a program
// starts, between implementations of exp, log, sin, cos, atan2, acos, pow ... by the processor's
// optional instructions (FMA, AVX2), and those implementations round differently (measured: a 10 mm
// cut at 10 MPa gives 2.844 mm on this machine's FMA path and 2.873 mm with FMA masked off; the
// fluid-pressure arcs, bond strengths and time profiles call libm). pin_portable_math() re-executes
// the program once with those optional paths masked (GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,
// -FMA4), so every machine runs libm's baseline x86-64 code. docs/reproducibility.md.
namespace drillsim::app {

/// Call first in main(). Re-executes the program with libm pinned unless that is already so, or
/// DRILLSIM_NATIVE_MATH=1 asks for the machine's own paths (results may then differ between machines).
void pin_portable_math(char** argv);

/// True when this process runs with libm pinned to its baseline paths.
bool portable_math_pinned();

}  // namespace drillsim::app
