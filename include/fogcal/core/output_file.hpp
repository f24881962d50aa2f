/// @file
/// Safe output: nothing half-written, nothing overwritten without --force, no input replaced.
/// Content goes to a fresh temporary file beside the target (`.<name>.fogcal-XXXXXX`, created
/// with O_EXCL, so a planted file or symlink is never followed and concurrent runs never share
/// it) and is renamed into place only when complete. Inside an `OutputTransaction` (every CLI
/// command runs in one) the renames wait for the transaction's `commit`, so a command that
/// fails, or is killed, leaves none of its outputs behind; a writer destroyed before `commit`
/// removes its temporary file.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fogcal {

/// Throws InputError if `path` exists and `force` is false, if its folder does not exist, if it
/// is a directory, or if it is one of this process's input files (`is_input_file`).
void check_output_path(const std::filesystem::path& path, bool force);

/// All outputs of one job, committed together. While a transaction is open (one per process at
/// a time), `AtomicOutputFile::commit` stages its file here instead of renaming it; `commit`
/// renames every staged file into place; the destructor removes whatever was not committed.
class OutputTransaction {
 public:
  OutputTransaction();
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  /// The open transaction, or nullptr.
  static OutputTransaction* active();

  /// Declares the outputs of the job before any work: each is checked (check_output_path) and
  /// two that name the same file are refused, naming `what` (e.g. "--json/--out").
  void declare(const std::vector<std::filesystem::path>& paths, bool force,
               std::string_view what = "outputs");

  /// Renames every staged file into place (checking again that none replaces an input).
  void commit();

  /// Used by AtomicOutputFile and external writers: reserves `final` for this job (a second
  /// writer of the same file is an InputError) ...
  void reserve(const std::filesystem::path& final);
  /// ... and hands over a finished temporary file.
  void stage(const std::filesystem::path& tmp, const std::filesystem::path& final);
  /// The staged temporary file of `final`, or an empty path.
  std::filesystem::path staged(const std::filesystem::path& final) const;
  /// Records a folder this job created (create_output_folder): removed again, when empty, if
  /// the transaction is not committed.
  void created_folder(const std::filesystem::path& dir);

 private:
  struct Staged {
    std::filesystem::path tmp, final;
  };
  std::vector<std::filesystem::path> reserved_;
  std::vector<Staged> staged_;
  std::vector<std::filesystem::path> created_folders_;
  bool committed_ = false;
};

/// Creates the output folder `dir` and its missing parents (InputError naming `dir` when it
/// cannot); inside an OutputTransaction the folders it created are removed again if the job
/// fails, so a refused or failed command leaves no empty folder behind.
void create_output_folder(const std::filesystem::path& dir);

/// Where an output this job has written can be read now: its staged temporary file while the
/// open transaction has not committed it, else `final` itself.
std::filesystem::path written_output(const std::filesystem::path& final);

/// A fresh temporary file beside `final` (created empty with O_EXCL and the usual permissions),
/// named `.<name>.fogcal-XXXXXX<ext>` (the extension kept for tools that look at it).
std::filesystem::path make_temp_beside(const std::filesystem::path& final);

/// A scratch file beside `near` (make_temp_beside), removed when destroyed.
class TempFile {
 public:
  explicit TempFile(const std::filesystem::path& near);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A streaming, atomic output file: `write` appends (buffered), `commit` renames into place
/// (or stages the file in the open OutputTransaction).
class AtomicOutputFile {
 public:
  /// Checks the path (check_output_path) and opens the temporary file; InputError on failure.
  AtomicOutputFile(std::filesystem::path path, bool force);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  void write(std::string_view text);
  /// Flushes, closes and renames the file into place; InputError when any write failed.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  void flush();
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  bool ok_ = true;
  bool committed_ = false;
};

/// An output written by another program (gnuplot): `temp()` is where it writes, `commit` moves
/// it into place (or stages it). Removed when not committed.
class ExternalOutputFile {
 public:
  ExternalOutputFile(std::filesystem::path path, bool force);
  ~ExternalOutputFile();
  ExternalOutputFile(const ExternalOutputFile&) = delete;
  ExternalOutputFile& operator=(const ExternalOutputFile&) = delete;

  const std::filesystem::path& temp() const { return tmp_; }
  const std::filesystem::path& path() const { return path_; }
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  bool committed_ = false;
};

/// Writes `content` atomically (AtomicOutputFile). Checks the path first.
void write_text_file(const std::filesystem::path& path, std::string_view content, bool force);

/// Reads a whole text file (a regular file within the input cap, see input_file.hpp);
/// InputError naming the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace fogcal
