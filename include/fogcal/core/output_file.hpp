/// @file
/// Safe output: nothing half-written, nothing overwritten without --force, no input replaced,
/// and the outputs of one command appear all together or not at all.
///
/// Content goes to a fresh temporary file beside the target (`.<name>.fogcal-XXXXXX`, created
/// with O_EXCL, so a planted file or symlink is never followed and concurrent runs never share
/// it). Inside an `OutputTransaction` (every CLI command runs in one) nothing is published
/// before the transaction's `commit`:
///  - a folder the command creates (`create_output_folder`) is built as a hidden sibling
///    (`.<name>.fogcal-XXXXXX/`) and renamed into place in one rename at commit; a report folder
///    replaced under --force (`create_report_folder`) is swapped with the old one in one
///    `renameat2(RENAME_EXCHANGE)`, the old one deleted after;
///  - a file in an existing folder is renamed into place at commit with
///    `renameat2(RENAME_NOREPLACE)` (link + unlink where the filesystem lacks it), so of two runs
///    writing one file without --force exactly one wins, the other fails naming the file; with
///    --force the old file is swapped out (RENAME_EXCHANGE) and deleted only when every output
///    is in place, so a commit that fails part way puts every old file back.
/// SIGINT, SIGTERM and SIGHUP (`remove_outputs_on_signals`) are taken by one thread that waits
/// for a commit in progress to finish, removes every staged file and folder, stops the programs
/// writing outputs (gnuplot), and ends the process with the same signal. Only SIGKILL (or a
/// crash) can leave hidden temporaries behind, never a visible partial output.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fogcal {

/// Throws InputError if `path` exists and `force` is false, if its folder does not exist, if it
/// is a directory, or if it is one of this process's input files (`is_input_file`). Inside a
/// folder the open transaction is building, its hidden copy is what is checked.
void check_output_path(const std::filesystem::path& path, bool force);

/// All outputs of one job, committed together. While a transaction is open (one per process at
/// a time), `AtomicOutputFile::commit` stages its file here instead of renaming it; `commit`
/// publishes every staged file and folder (see the file comment); the destructor removes
/// whatever was not committed.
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

  /// Publishes every staged file and folder, all or none: a failure (a file another run wrote
  /// meanwhile, an input among the targets, a rename refused) undoes what was already
  /// published and throws InputError naming the file.
  void commit();

  /// Used by AtomicOutputFile and external writers: reserves `final` for this job (a second
  /// writer of the same file is an InputError) ...
  void reserve(const std::filesystem::path& final);
  /// ... and hands over a finished temporary file, published at commit without replacing an
  /// existing file unless `force`.
  void stage(const std::filesystem::path& tmp, const std::filesystem::path& final, bool force);
  /// The staged file of `final` (where it can be read before commit), or an empty path.
  std::filesystem::path staged(const std::filesystem::path& final) const;
  /// Where a file meant for `final` is written before commit: inside the hidden copy of a
  /// folder this job builds, else `final` itself.
  std::filesystem::path location(const std::filesystem::path& final) const;

  /// Called by create_output_folder / create_report_folder: `root` (absolute, missing, or with
  /// `replace` an existing folder to be swapped) is built in the hidden sibling `staging`;
  /// `outputs` are the only names a replaced folder may hold.
  void build_folder(const std::filesystem::path& root, const std::filesystem::path& staging,
                    bool replace, std::vector<std::string> outputs = {});

  /// Removes everything staged and not committed (the destructor's work; the signal thread's
  /// too). Holds the transaction's lock while it runs.
  void discard();

 private:
  struct Staged {
    std::filesystem::path tmp, final;
    bool force = false;
  };
  struct Folder {
    std::filesystem::path root, staging;
    bool replace = false;
    std::vector<std::string> outputs;
  };
  void discard_locked();
  std::vector<std::filesystem::path> reserved_;
  std::vector<Staged> staged_;      ///< files outside the folders below, published one by one
  std::vector<Staged> in_folders_;  ///< files inside them (tmp: where they are now)
  std::vector<Folder> folders_;
  bool committed_ = false;
};

/// Creates the output folder `dir` and its missing parents (InputError naming `dir` when it
/// cannot). Inside an OutputTransaction a missing folder is built as a hidden sibling and
/// appears, with everything written into it, only at commit (one rename, refused like a file
/// when another run made the folder meanwhile); an existing folder is used as it is.
void create_output_folder(const std::filesystem::path& dir);

/// A folder holding the report of one run, `outputs` (paths inside `dir`): like
/// create_output_folder, and in addition, with `force` over an existing folder that holds
/// nothing but these outputs, the new folder is built beside it and swapped in whole at commit
/// (no moment with a mix of old and new files). A folder holding other files too is written
/// into file by file. Without `force` any existing output is refused now.
void create_report_folder(const std::filesystem::path& dir,
                          const std::vector<std::filesystem::path>& outputs, bool force);

/// Where an output this job has written can be read now: its staged file while the open
/// transaction has not committed it, else `final` itself.
std::filesystem::path written_output(const std::filesystem::path& final);

/// From now on SIGINT, SIGTERM and SIGHUP (those not ignored at start) remove the open
/// transaction's staged files and folders and every temporary file, stop the programs started
/// by run_output_program, and then end the process with the signal; a commit in progress is
/// finished first. Call once at the start of main, before any thread is started: it blocks
/// the signals in the calling thread (threads started later inherit that) and waits for them
/// on a thread of its own.
void remove_outputs_on_signals();

/// Runs `argv` (argv[0] looked up on PATH) with stdin and stdout on /dev/null and stderr into
/// `stderr_file`, the signals unblocked; an interrupt of this process stops it. Returns the
/// wait status, or -1 with `why` set when it could not be started.
int run_output_program(const std::vector<std::string>& argv,
                       const std::filesystem::path& stderr_file, std::string& why);

/// Writes `content` to the existing (temporary) file `path`; InputError naming `shown` with the
/// system's reason (e.g. "No space left on device") when it cannot.
void write_whole_file(const std::filesystem::path& path, std::string_view content,
                      const std::filesystem::path& shown);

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
  int errno_ = 0;  ///< the first failed write's reason
  bool force_ = false;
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
  bool force_ = false;
  bool committed_ = false;
};

/// Writes `content` atomically (AtomicOutputFile). Checks the path first.
void write_text_file(const std::filesystem::path& path, std::string_view content, bool force);

/// Reads a whole text file (a regular file within the input cap, see input_file.hpp);
/// InputError naming the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace fogcal
