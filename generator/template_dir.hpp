// template_dir.hpp — where mechgen finds its Mustache templates when --templates is not given.
#pragma once

#include <string>

namespace mechgen {

// The installed templates, MECHGEN_INSTALLED_TEMPLATE_DIR relative to the folder of the running
// executable (`<prefix>/bin/mechgen` finds `<prefix>/share/mechgen/templates`), when that folder
// holds kernel.hpp.mustache; otherwise the source tree's templates/ (MECHGEN_TEMPLATE_DIR), for a
// mechgen run from its build folder.
std::string default_template_dir();

}  // namespace mechgen
