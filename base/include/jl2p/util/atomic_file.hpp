// Writing a file so that it is either complete or not there at all.
//
// The data goes to a temporary file in the target's directory; commit() flushes it to disk
// and renames it over the target in one step. If anything fails before that (an exception in
// the writer, a full disk, the process dying), the target is untouched: an existing file keeps
// its old content and a new one is never created half-written.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>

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

// Makes SIGINT, SIGTERM and SIGHUP remove the temporary file of every AtomicFile still open
// before the process ends as the signal says (the handler re-raises it with the default
// action); signals ignored on entry stay ignored. A program calls it once at start; a handler
// installed later for a while (a command's Ctrl-C handling) takes precedence meanwhile.
void remove_temporary_files_on_signals();

// Runs `write` on the stream of an AtomicFile for `target` and commits it.
void write_file_atomically(const std::filesystem::path& target, Overwrite overwrite,
                           const std::function<void(std::ostream&)>& write);

}  // namespace jl2p
