#include "jl2p/testing/process.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <optional>
#include <stdexcept>

namespace jl2p::testing {
namespace {

void make_pipe(std::array<int, 2>& fds) {
  if (::pipe(fds.data()) != 0) throw std::runtime_error("pipe failed");
}

struct Interruption {
  std::string ready;  // empty: none
  int signal = 0;
  double delay_s = 0;
};

ProcessResult run(const std::vector<std::string>& argv, const std::string& input,
                  const Interruption& interruption) {
  if (argv.empty()) throw std::invalid_argument("run_process: empty argv");
  std::array<int, 2> in_pipe{}, out_pipe{}, err_pipe{};
  make_pipe(in_pipe);
  make_pipe(out_pipe);
  make_pipe(err_pipe);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(in_pipe[0], STDIN_FILENO);
    ::dup2(out_pipe[1], STDOUT_FILENO);
    ::dup2(err_pipe[1], STDERR_FILENO);
    for (int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) {
      ::close(fd);
    }
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(in_pipe[0]);
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);

  // Feed standard input and drain both outputs together, so neither side blocks.
  ProcessResult result;
  std::size_t written = 0;
  int in_fd = in_pipe[1];
  if (input.empty()) {
    ::close(in_fd);
    in_fd = -1;
  }
  // A child that exits without reading its input must not kill the test with SIGPIPE.
  struct sigaction old_action = {};
  struct sigaction new_action = {};
  new_action.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &new_action, &old_action);
  std::array<char, 4096> buffer{};
  int open_outputs = 2;
  bool signalled = interruption.ready.empty();
  std::optional<std::chrono::steady_clock::time_point> signal_at;
  while (open_outputs > 0) {
    if (!signalled && !signal_at && result.out.find(interruption.ready) != std::string::npos) {
      signal_at = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(interruption.delay_s));
    }
    if (!signalled && signal_at && std::chrono::steady_clock::now() >= *signal_at) {
      ::kill(pid, interruption.signal);
      signalled = true;
    }
    std::array<pollfd, 3> fds{
        {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}, {in_fd, POLLOUT, 0}}};
    const int n = ::poll(fds.data(), in_fd >= 0 ? 3 : 2, signal_at && !signalled ? 10 : -1);
    if (n < 0 && errno == EINTR) continue;
    for (int i = 0; i < 2; ++i) {
      if ((fds[static_cast<std::size_t>(i)].revents & (POLLIN | POLLHUP)) == 0) continue;
      const int fd = fds[static_cast<std::size_t>(i)].fd;
      const ssize_t got = ::read(fd, buffer.data(), buffer.size());
      if (got > 0) {
        (i == 0 ? result.out : result.err).append(buffer.data(), static_cast<std::size_t>(got));
      } else {
        ::close(fd);
        (i == 0 ? out_pipe[0] : err_pipe[0]) = -1;
        --open_outputs;
      }
    }
    if (in_fd >= 0 && (fds[2].revents & (POLLOUT | POLLERR | POLLHUP)) != 0) {
      const ssize_t put = ::write(in_fd, input.data() + written, input.size() - written);
      if (put > 0) written += static_cast<std::size_t>(put);
      if (put < 0 || written == input.size()) {
        ::close(in_fd);
        in_fd = -1;
      }
    }
  }
  if (in_fd >= 0) ::close(in_fd);
  ::sigaction(SIGPIPE, &old_action, nullptr);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input) {
  return run(argv, input, {});
}

ProcessResult run_process_and_signal(const std::vector<std::string>& argv, const std::string& ready,
                                     int signal, double delay_s) {
  return run(argv, {}, {ready, signal, delay_s});
}

}  // namespace jl2p::testing
