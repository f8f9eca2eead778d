#include "jl2p/util/atomic_file.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <deque>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

// What a signal handler removes before the process ends: the temporary files of the AtomicFiles
// open now, and the files and folders of the OutputGroups not finished. The paths are owned by
// their AtomicFile or OutputGroup, which take them out before they change or free them.
std::array<std::atomic<const char*>, 64> g_files_to_remove{};
std::array<std::atomic<const char*>, 16> g_folders_to_remove{};  // removed last, newest first
static_assert(std::atomic<const char*>::is_always_lock_free, "read by a signal handler");

template <std::size_t N>
void register_path(std::array<std::atomic<const char*>, N>& slots, const char* path) {
  for (auto& slot : slots) {
    const char* empty = nullptr;
    if (slot.compare_exchange_strong(empty, path)) return;
  }  // more than N at once: this one is not removed on a signal
}

template <std::size_t N>
void unregister_path(std::array<std::atomic<const char*>, N>& slots, const char* path) {
  for (auto& slot : slots) {
    const char* expected = path;
    slot.compare_exchange_strong(expected, nullptr);
  }
}

void register_temporary(const char* path) {
  register_path(g_files_to_remove, path);
}
void unregister_temporary(const char* path) {
  unregister_path(g_files_to_remove, path);
}

// A signal no longer removes these (an output group's files and folders).
void unregister_group(const std::deque<std::string>& files,
                      const std::deque<std::string>& folders) {
  for (const std::string& path : files) unregister_path(g_files_to_remove, path.c_str());
  for (const std::string& path : folders) unregister_path(g_folders_to_remove, path.c_str());
}

}  // namespace

void refuse_to_overwrite(const std::filesystem::path& target) {
  throw InputError(target.string(), "exists; pass --force to replace it");
}

// A stream buffer over a POSIX file descriptor that remembers the first write error, so that
// commit() can report it (std::ofstream would only say "failbit").
class AtomicFile::FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  ~FdBuffer() override { close_fd(); }

  int error() const { return error_; }

  // Writes what is buffered, then fsyncs and closes. Returns 0 or the first errno seen.
  int finish() {
    flush_buffer();
    if (error_ == 0 && ::fsync(fd_) != 0) error_ = errno;
    if (close_fd() != 0 && error_ == 0) error_ = errno;
    return error_;
  }

 protected:
  int_type overflow(int_type ch) override {
    if (!flush_buffer()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override { return flush_buffer() ? 0 : -1; }

 private:
  bool flush_buffer() {
    const char* data = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0 && error_ == 0) {
      const ssize_t n = ::write(fd_, data, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        break;
      }
      data += n;
      left -= static_cast<std::size_t>(n);
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }
  int close_fd() {
    if (fd_ < 0) return 0;
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }

  int fd_;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

void check_output_file(const std::filesystem::path& target, Overwrite overwrite) {
  if (target.empty()) throw InputError("output path is empty");
  if (std::filesystem::is_directory(target)) {
    throw InputError(target.string(), "is a directory, expected a file path");
  }
  if (overwrite == Overwrite::kRefuse && std::filesystem::exists(target)) {
    refuse_to_overwrite(target);
  }
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(target.string(), "directory '" + dir.string() + "' does not exist");
  }
}

void check_output_folder(const std::filesystem::path& folder) {
  if (folder.empty()) throw InputError("output folder is empty");
  if (std::filesystem::exists(folder) && !std::filesystem::is_directory(folder)) {
    throw InputError(folder.string(), "exists and is not a folder");
  }
}

AtomicFile::AtomicFile(std::filesystem::path target, Overwrite overwrite)
    : target_(std::move(target)), overwrite_(overwrite) {
  check_output_file(target_, overwrite_);
  const std::filesystem::path dir =
      target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
  const std::string pattern = (dir / ("." + target_.filename().string() + ".tmp.XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw_system_error(target_, "cannot create a temporary file beside it", errno);
  ::fchmod(fd, 0644);
  temp_ = name.data();
  buffer_ = std::make_unique<FdBuffer>(fd);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
  register_temporary(temp_.c_str());  // last: from here on the destructor unregisters it
}

AtomicFile::~AtomicFile() {
  unregister_temporary(temp_.c_str());
  if (!committed_) {
    stream_.reset();
    buffer_.reset();
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
}

std::ostream& AtomicFile::stream() {
  return *stream_;
}

void AtomicFile::commit() {
  if (committed_) return;
  stream_->flush();
  const int error = buffer_->finish();
  if (error != 0) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
    throw_system_error(target_, "write failed", error);
  }
  int rename_error = 0;
  if (overwrite_ == Overwrite::kRefuse) {
    // Keep the refusal true at the moment of the rename, not only when we started.
    if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) != 0) {
      rename_error = errno;
      if (rename_error == EINVAL) {  // file system without RENAME_NOREPLACE
        rename_error = std::filesystem::exists(target_) ? EEXIST : 0;
        if (rename_error == 0 && ::rename(temp_.c_str(), target_.c_str()) != 0)
          rename_error = errno;
      }
    }
  } else if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    rename_error = errno;
  }
  if (rename_error != 0) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
    if (rename_error == EEXIST) refuse_to_overwrite(target_);
    throw_system_error(target_, "cannot move the finished file into place", rename_error);
  }
  committed_ = true;
  unregister_temporary(temp_.c_str());
}

void remove_open_temporary_files() noexcept {
  for (auto& slot : g_files_to_remove) {
    if (const char* path = slot.load()) ::unlink(path);  // async-signal-safe
  }
  for (auto it = g_folders_to_remove.rbegin(); it != g_folders_to_remove.rend(); ++it) {
    if (const char* path = it->load()) ::rmdir(path);  // empty by now, or left alone
  }
}

OutputGroup::~OutputGroup() {
  if (finished_) return;  // unregistered by finish()
  unregister_group(files_, folders_);
  std::error_code ignored;
  for (const std::string& path : files_) std::filesystem::remove(path, ignored);
  for (auto it = folders_.rbegin(); it != folders_.rend(); ++it)
    std::filesystem::remove(*it, ignored);
}

void OutputGroup::finish() {
  unregister_group(files_, folders_);
  finished_ = true;
}

void OutputGroup::make_folders(const std::filesystem::path& folder) {
  if (finished_) throw std::logic_error("OutputGroup::make_folders after finish()");
  std::vector<std::filesystem::path> missing;  // innermost first
  for (std::filesystem::path p = folder; !p.empty() && !std::filesystem::exists(p);
       p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    std::error_code error;
    std::filesystem::create_directory(*it, error);
    if (error) throw_system_error(*it, "create folder", error.value());
    folders_.push_back(it->string());
    register_path(g_folders_to_remove, folders_.back().c_str());
  }
}

void OutputGroup::add(const std::filesystem::path& written) {
  // Registered after finish(), the path would stay in the signal handler's table past the group.
  if (finished_) throw std::logic_error("OutputGroup::add after finish()");
  files_.push_back(written.string());
  register_path(g_files_to_remove, files_.back().c_str());
}

void write_file_atomically(const std::filesystem::path& target, Overwrite overwrite,
                           const std::function<void(std::ostream&)>& write) {
  AtomicFile file(target, overwrite);
  write(file.stream());
  file.commit();
}

}  // namespace jl2p
