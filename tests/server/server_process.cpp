#include "tests/server/server_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <random>
#include <regex>
#include <stdexcept>

#include "tests/support/test_paths.hpp"

extern char** environ;

namespace sms::test {

namespace {

pid_t spawn(const std::vector<std::string>& args, int stdout_fd, int stderr_fd) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdout_fd >= 0) posix_spawn_file_actions_adddup2(&actions, stdout_fd, 1);
  if (stderr_fd >= 0) posix_spawn_file_actions_adddup2(&actions, stderr_fd, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
  return pid;
}

// Reads from fd until `done` says the text is complete or the deadline passes.
std::string read_until(int fd, std::chrono::seconds limit, const std::function<bool(const std::string&)>& done) {
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!done(text) && std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    char buffer[4096];
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace

TempDir::TempDir() {
  std::random_device device;
  path_ = std::filesystem::temp_directory_path() / ("sms-test-" + std::to_string(getpid()) + "-" + std::to_string(device()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

ServerProcess::ServerProcess(const std::filesystem::path& data, const std::vector<std::string>& extra_args) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> args{sms::test::studio_binary().string(), "serve", "--port", "0", "--data", data.string(), "--job-threads", "2"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  pid_ = spawn(args, fds[1], -1);
  close(fds[1]);
  output_ = fds[0];
  const std::regex announced(R"(http://[^:]+:(\d+) \(WebSocket ws://[^:]+:(\d+)\))");
  const std::string text = read_until(output_, std::chrono::seconds(30), [&](const std::string& t) { return std::regex_search(t, announced); });
  std::smatch m;
  if (!std::regex_search(text, m, announced)) {
    kill_hard();
    throw std::runtime_error("studio serve did not announce its ports; it printed: " + text);
  }
  http_port_ = std::stoi(m[1]);
  ws_port_ = std::stoi(m[2]);
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) stop();
  if (output_ >= 0) close(output_);
}

int ServerProcess::stop() {
  if (pid_ <= 0) return -1;
  kill(pid_, SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return status;
}

void ServerProcess::kill_hard() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

int run_serve_to_end(const std::vector<std::string>& args, std::string& error) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> full{sms::test::studio_binary().string(), "serve"};
  full.insert(full.end(), args.begin(), args.end());
  const int null_fd = open("/dev/null", O_WRONLY);
  const pid_t pid = spawn(full, null_fd, fds[1]);
  close(fds[1]);
  close(null_fd);
  error = read_until(fds[0], std::chrono::seconds(30), [](const std::string&) { return false; });
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace sms::test
