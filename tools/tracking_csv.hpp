// tracking_csv.hpp — a tracking series (runtime/tracking.hpp) as CSV: t, the error, one column
// per actuator (17 digits), written whole or not at all (tools/atomic_file.hpp).
#pragma once

#include "runtime/tracking.hpp"

#include <string>
#include <string_view>

namespace mechgen::tools {

// Throws std::runtime_error when the file cannot be written. error_scale multiplies the error
// column (1000: metres to millimetres), named `error_column`.
void write_csv(const std::string& path, const runtime::TrackingSeries& series, double error_scale = 1.0,
               std::string_view error_column = "error");

}  // namespace mechgen::tools
