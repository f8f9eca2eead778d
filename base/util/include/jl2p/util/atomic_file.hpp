// Writing a file so that it is either complete or not there at all.
//
// The data goes to a temporary file in the target's directory; commit() flushes it to disk
// and renames it over the target in one step. If anything fails before that (an exception in
// the writer, a full disk, the process dying), the target is untouched: an existing file keeps
// its old content and a new one is never created half-written.
#pragma once

#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>

namespace jl2p {

// What to do when the target already exists. Files a user made are never replaced silently,
// so commands refuse unless the user asked for replacement (e.g. `--force`).
enum class Overwrite { kRefuse, kReplace };

// The checks AtomicFile makes when it opens, for a command to make before any work: InputError
// if `target` is empty or a folder, if its folder does not exist, or if it exists and
// `overwrite` is kRefuse ("exists; pass --force to replace it").
void check_output_file(const std::filesystem::path& target, Overwrite overwrite);
// The one refusal of an existing output: InputError "`target`: exists; pass --force to replace it".
[[noreturn]] void refuse_to_overwrite(const std::filesystem::path& target);

// The same for an output folder (files go in it; it is created if missing): InputError if
// `folder` is empty or exists as something other than a folder.
void check_output_folder(const std::filesystem::path& folder);

class AtomicFile {
 public:
  // Opens a temporary file beside `target`. Throws InputError if the target exists and
  // `overwrite` is kRefuse, or if its directory does not exist; RuntimeError on I/O failure.
  explicit AtomicFile(std::filesystem::path target, Overwrite overwrite = Overwrite::kRefuse);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  // Flushes, syncs and renames onto the target. Throws RuntimeError (naming the target and
  // the system's reason) if any write failed; the target is then untouched.
  void commit();

  const std::filesystem::path& target() const { return target_; }

 private:
  class FdBuffer;
  std::filesystem::path target_;
  std::filesystem::path temp_;
  Overwrite overwrite_;
  std::unique_ptr<FdBuffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  bool committed_ = false;
};

// Outputs that exist together or not at all (a corpus folder): the files written for it and the
// folders it made are removed when it is destroyed unfinished (an exception, a full disk) and
// when a signal ends the process first. Files a user had are only ever replaced, never removed,
// when they were not written by this group.
class OutputGroup {
 public:
  OutputGroup() = default;
  ~OutputGroup();  // removes the group's files and folders unless finish() was called
  OutputGroup(const OutputGroup&) = delete;
  OutputGroup& operator=(const OutputGroup&) = delete;

  // Creates `folder` and its missing parents, each removed with the group.
  void make_folders(const std::filesystem::path& folder);
  // `written`, committed just now (by an AtomicFile), belongs to the group.
  void add(const std::filesystem::path& written);
  // The group is whole: from now on neither its destruction nor a signal removes it, and
  // add or make_folders throw std::logic_error.
  void finish();

 private:
  std::deque<std::string> files_;    // a deque: the signal handler holds c_str() pointers
  std::deque<std::string> folders_;  // outermost first
  bool finished_ = false;
};

// Removes the temporary file of every AtomicFile still open and the outputs of every OutputGroup
// not finished (at most 64 files and 16 folders are tracked), for a signal handler about to end
// the process (jl2p/util/stop_signal.hpp): async-signal-safe.
void remove_open_temporary_files() noexcept;

// Runs `write` on the stream of an AtomicFile for `target` and commits it.
void write_file_atomically(const std::filesystem::path& target, Overwrite overwrite,
                           const std::function<void(std::ostream&)>& write);

}  // namespace jl2p
