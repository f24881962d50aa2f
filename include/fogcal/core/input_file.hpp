/// @file
/// Inputs are regular files of bounded size. Every reader opens its file through
/// `check_input_file`, which refuses FIFOs, devices and directories (a FIFO would block, a device
/// never ends), refuses files above the cap (`max_input_bytes`, default 64 GiB; the CLI's
/// `--max-input-gib` raises it), and, while an OutputTransaction (one CLI job) is open, records
/// the file as an input of that job so that none of its outputs may replace it
/// (`is_input_file`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace fogcal {

/// Default cap on the size of one input file, bytes (64 GiB).
inline constexpr std::uintmax_t kDefaultMaxInputBytes = std::uintmax_t{64} << 30;

/// The current cap on one input file's size, bytes.
std::uintmax_t max_input_bytes();
/// Sets the cap (> 0); OptionError otherwise.
void set_max_input_bytes(std::uintmax_t bytes);

/// Checks that `path` is an existing regular file (symlinks followed) no larger than the cap,
/// records it as an input of the open job (if any), and returns its size. InputError naming the
/// file otherwise.
std::uintmax_t check_input_file(const std::filesystem::path& path);

/// The first line of `path` (without its line break or a leading UTF-8 BOM), read from at most its
/// first `max_bytes` bytes: format sniffing that neither blocks on a FIFO nor reads a huge file
/// without newlines. Checks the file as `check_input_file` does.
std::string read_first_line(const std::filesystem::path& path, std::size_t max_bytes = 65536);

/// True when `path` names (by `std::filesystem::equivalent`) a recorded input of the open job.
bool is_input_file(const std::filesystem::path& path);

/// Starts (true) or ends (false) recording inputs; either forgets those recorded so far.
/// Called by OutputTransaction.
void record_input_files(bool on);
/// Forgets the recorded inputs.
void clear_input_files();

}  // namespace fogcal
