#include "studio/server/launched_design.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace sms::server {

namespace {

constexpr std::size_t kStderrKept = 8192;

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

struct Pipe {
  int read = -1, write = -1;
  Pipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
    read = fds[0];
    write = fds[1];
  }
};

// Appends what a descriptor has to `buffer`; false at end of file (or an error).
bool drain(int fd, std::string& buffer) {
  char chunk[65536];
  const ssize_t n = ::read(fd, chunk, sizeof chunk);
  if (n > 0) {
    buffer.append(chunk, static_cast<std::size_t>(n));
    return true;
  }
  return n < 0 && (errno == EINTR || errno == EAGAIN);
}

std::string tail_lines(const std::string& text) {
  // mpirun frames its messages with lines of dashes; only the words are worth keeping.
  std::istringstream in(text);
  std::vector<std::string> kept;
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" -\t\r") == std::string::npos) continue;
    kept.push_back(line);
  }
  std::string out;
  for (std::size_t i = kept.size() > 6 ? kept.size() - 6 : 0; i < kept.size(); ++i) out += (out.empty() ? "" : "\n") + kept[i];
  return out;
}

}  // namespace

std::vector<std::string> split_launch_command(std::string_view text) {
  std::vector<std::string> words;
  std::istringstream in{std::string(text)};
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

LaunchedDesign::LaunchedDesign(const std::vector<std::string>& argv, std::string stdin_text) : stdin_text_(std::move(stdin_text)) {
  if (argv.empty()) throw std::invalid_argument("an empty launch command");
  Pipe in, out, err;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in.read, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out.write, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err.write, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // Its own process group (so that it can be killed with its children) and default signal
  // actions: the server ignores SIGPIPE, and a design must not inherit that.
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int s : {SIGPIPE, SIGINT, SIGTERM, SIGUSR1, SIGHUP}) sigaddset(&defaults, s);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setpgroup(&attributes, 0);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int failed = posix_spawnp(&pid_, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(in.read);
  ::close(out.write);
  ::close(err.write);
  stdin_ = in.write;
  stdout_ = out.read;
  stderr_ = err.read;
  if (failed != 0) {
    pid_ = -1;
    close_fd(stdin_);
    close_fd(stdout_);
    close_fd(stderr_);
    throw std::runtime_error("cannot start '" + argv[0] + "': " + std::strerror(failed));
  }
  ::fcntl(stdin_, F_SETFL, O_NONBLOCK);
}

LaunchedDesign::~LaunchedDesign() {
  close_fd(stdin_);
  close_fd(stdout_);
  close_fd(stderr_);
  if (pid_ > 0) {
    ::kill(-pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void LaunchedDesign::request_stop(std::chrono::seconds grace) {
  grace_seconds_.store(grace.count());
  stop_requested_.store(true);
}

LaunchedDesign::Ended LaunchedDesign::run(const std::function<void(std::string_view line)>& on_line) {
  std::string out_buffer, err_buffer;
  std::size_t written = 0;
  bool stop_sent = false;
  std::chrono::steady_clock::time_point kill_at = std::chrono::steady_clock::time_point::max();
  // A stop request becomes SIGUSR1 once, and SIGKILL of the group after the grace time.
  auto enforce_stop = [&] {
    if (stop_requested_.load() && !stop_sent) {
      ::kill(pid_, SIGUSR1);
      stop_sent = true;
      kill_at = std::chrono::steady_clock::now() + std::chrono::seconds(grace_seconds_.load());
    }
    if (std::chrono::steady_clock::now() >= kill_at) {
      ::kill(-pid_, SIGKILL);
      kill_at = std::chrono::steady_clock::time_point::max();
    }
  };
  while (stdout_ >= 0 || stderr_ >= 0) {
    enforce_stop();
    pollfd fds[3] = {{stdout_, POLLIN, 0}, {stderr_, POLLIN, 0}, {stdin_, POLLOUT, 0}};
    ::poll(fds, 3, 200);
    if (stdin_ >= 0 && (fds[2].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::write(stdin_, stdin_text_.data() + written, stdin_text_.size() - written);
      if (n > 0) written += static_cast<std::size_t>(n);
      if (written == stdin_text_.size() || (n < 0 && errno != EAGAIN && errno != EINTR)) close_fd(stdin_);
    }
    if (stdout_ >= 0 && (fds[0].revents & (POLLIN | POLLHUP | POLLERR))) {
      if (!drain(stdout_, out_buffer)) close_fd(stdout_);
      for (std::size_t end; (end = out_buffer.find('\n')) != std::string::npos;) {
        on_line(std::string_view(out_buffer).substr(0, end));
        out_buffer.erase(0, end + 1);
      }
    }
    if (stderr_ >= 0 && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) {
      if (!drain(stderr_, err_buffer)) close_fd(stderr_);
      if (err_buffer.size() > 2 * kStderrKept) err_buffer.erase(0, err_buffer.size() - kStderrKept);
    }
  }
  if (!out_buffer.empty()) on_line(out_buffer);
  close_fd(stdin_);
  // Its pipes are closed; it may still be on its way out (or, being odd, go on without them).
  int status = 0;
  while (::waitpid(pid_, &status, WNOHANG) == 0) {
    enforce_stop();
    ::usleep(50'000);
  }
  pid_ = -1;
  Ended ended;
  if (WIFEXITED(status)) ended.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) ended.signal = WTERMSIG(status);
  ended.stderr_tail = tail_lines(err_buffer);
  return ended;
}

}  // namespace sms::server
