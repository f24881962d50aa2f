#include "fogcal/report/build_info.hpp"

#include <fmt/format.h>

#include "fogcal_build_info.hpp"

namespace fogcal::report {

std::string_view fogcal_version() {
  return FOGCAL_VERSION_STRING;
}

std::string_view git_commit() {
  return FOGCAL_GIT_COMMIT;
}

std::string version_line() {
  return fmt::format("fogcal {} (commit {})", fogcal_version(), git_commit());
}

}  // namespace fogcal::report
