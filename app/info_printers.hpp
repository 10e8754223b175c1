#pragma once
// `drillsim info` for files whose kind drillsim knows (a surrogate table, a specimen): a readable
// account instead of the plain listing of datasets.
#include "core/hdf5_io.hpp"

namespace drillsim::app {
/// Prints the account and returns true when the file is of a known kind (its "/" attribute
/// `kind`); returns false to fall back to the plain listing.
bool print_specialised_info(const h5::Reader& reader);
}  // namespace drillsim::app
