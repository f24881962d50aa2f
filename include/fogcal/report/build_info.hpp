/// @file
/// What a report is stamped with: the fogcal version, the git commit it was built from
/// ("-dirty" when tracked files had changed; "unknown" outside a git checkout), and the
/// command line that produced it.
#pragma once

#include <string>
#include <string_view>

namespace fogcal::report {

std::string_view fogcal_version();
std::string_view git_commit();
/// "fogcal 0.1.0 (commit 1234abcd5678)".
std::string version_line();

}  // namespace fogcal::report
