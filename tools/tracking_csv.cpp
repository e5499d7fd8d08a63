// tracking_csv.cpp — see tracking_csv.hpp.
#include "tools/tracking_csv.hpp"

#include "tools/atomic_file.hpp"

#include <sstream>

namespace mechgen::tools {

void write_csv(const std::string& path, const runtime::TrackingSeries& series, double error_scale,
               std::string_view error_column) {
  std::ostringstream csv;
  csv << "t," << error_column;
  for (const std::string& a : series.actuators) csv << ',' << a;
  csv << '\n';
  csv.precision(17);
  for (std::size_t i = 0; i < series.t.size(); ++i) {
    csv << series.t[i] << ',' << series.error[i] * error_scale;
    for (const auto& column : series.effort) csv << ',' << column[i];
    csv << '\n';
  }
  AtomicFile file(path);
  file.write(csv.str());
  file.commit();
}

}  // namespace mechgen::tools
