#include "jl2p/util/data_dir.hpp"

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace jl2p {
namespace {

namespace fs = std::filesystem;

// The running program's folder (Linux: /proc/self/exe), or nothing.
std::optional<fs::path> program_dir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error || exe.empty()) return std::nullopt;
  return exe.parent_path();
}

// PREFIX/share/jl2p for a program in PREFIX/bin or PREFIX/lib/jl2p.
std::optional<fs::path> installed_share(const fs::path& dir) {
  for (const fs::path& prefix : {dir.parent_path(), dir.parent_path().parent_path()}) {
    const fs::path share = prefix / "share" / "jl2p";
    std::error_code error;
    if (fs::is_directory(share / "models", error)) return share;
  }
  return std::nullopt;
}

bool is_within(const fs::path& dir, const fs::path& root) {
  std::error_code error;
  const fs::path a = fs::weakly_canonical(dir, error);
  const fs::path b = fs::weakly_canonical(root, error);
  if (error) return false;
  const auto mismatch = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
  return mismatch.first == b.end();
}

}  // namespace

std::optional<DataDir> find_data_dir() {
  if (const char* env = std::getenv("JL2P_DATA_DIR"); env && *env) {
    std::error_code error;
    if (!fs::is_directory(env, error)) return std::nullopt;  // see describe_data_dir()
    return DataDir{env, "JL2P_DATA_DIR"};
  }
  const auto dir = program_dir();
  if (!dir) return std::nullopt;
  if (const auto share = installed_share(*dir)) return DataDir{*share, "installed"};
  if (is_within(*dir, JL2P_BUILD_DIR)) {
    return DataDir{
        JL2P_SOURCE_DIR,
        std::string("source tree; the program runs from its build folder ") + JL2P_BUILD_DIR};
  }
  return std::nullopt;
}

fs::path shipped_file(const fs::path& relative) {
  if (const auto data = find_data_dir()) return data->path / relative;
  if (const char* env = std::getenv("JL2P_DATA_DIR"); env && *env) return fs::path(env) / relative;
  const auto dir = program_dir();
  return (dir ? dir->parent_path() / "share" / "jl2p" : fs::path("share/jl2p")) / relative;
}

std::string describe_data_dir() {
  if (const auto data = find_data_dir()) return data->path.string() + " (" + data->origin + ")";
  if (const char* env = std::getenv("JL2P_DATA_DIR"); env && *env)
    return std::string("not found: JL2P_DATA_DIR is ") + env + ", which is not a folder";
  const auto dir = program_dir();
  return "not found: JL2P_DATA_DIR is unset, " +
         (dir ? (dir->parent_path() / "share" / "jl2p").string() : std::string("share/jl2p")) +
         " does not exist, and this program is not in the build folder " + JL2P_BUILD_DIR;
}

}  // namespace jl2p
