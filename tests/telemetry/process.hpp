#pragma once
// Child processes for the DDS integration tests: started with stdout/stderr to files, waited
// for with a timeout (then killed), and their output read back. The tests run under
// scripts/netns-run, so every child shares one loopback-only network namespace.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace stance::test {

class Process {
 public:
  Process(std::vector<std::string> argv, const std::filesystem::path& log_prefix)
      : out_path_(log_prefix.string() + ".out"), err_path_(log_prefix.string() + ".err") {
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      const int out = open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in = open("/dev/null", O_RDONLY);
      dup2(in, 0);
      dup2(out, 1);
      dup2(err, 2);
      std::vector<char*> args;
      for (std::string& a : argv) args.push_back(a.data());
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  // A child still running is asked to stop (SIGTERM: DDS tools leave the domain cleanly),
  // then killed if it has not within 5 s.
  ~Process() {
    if (status_) return;
    kill(pid_, SIGTERM);
    if (!wait(std::chrono::seconds(5))) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  // The exit status (128 + signal when killed by one); nullopt if still running at timeout.
  std::optional<int> wait(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!status_) {
      int st = 0;
      const pid_t r = waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        break;
      }
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return status_;
  }
  // Waits; on timeout kills it and returns -1.
  int wait_or_kill(std::chrono::seconds timeout) {
    if (std::optional<int> s = wait(timeout)) return *s;
    kill(pid_, SIGKILL);
    wait(std::chrono::seconds(10));
    return -1;
  }
  void signal(int sig) { kill(pid_, sig); }

  std::string out() const { return slurp(out_path_); }
  std::string err() const { return slurp(err_path_); }
  // Waits until `needle` appears in stdout (true) or the timeout passes / the process ends.
  bool wait_for_output(const std::string& needle, std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (out().find(needle) != std::string::npos) return true;
      if (wait(std::chrono::seconds(0))) return out().find(needle) != std::string::npos;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

 private:
  static std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  std::string out_path_;
  std::string err_path_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

}  // namespace stance::test
