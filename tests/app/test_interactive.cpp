// `stance run --interactive` on a real pseudo-terminal: commands typed with Enter, and the
// e-stop key (space) acting at once without Enter.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace {

class PtyProcess {
 public:
  explicit PtyProcess(const std::vector<std::string>& argv) {
    pid_ = forkpty(&master_, nullptr, nullptr, nullptr);
    if (pid_ == 0) {
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~PtyProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (master_ >= 0) close(master_);
  }
  bool started() const { return pid_ > 0; }
  void type(const std::string& s) { (void)!write(master_, s.data(), s.size()); }
  // Reads whatever arrives for `d`.
  void pump(std::chrono::milliseconds d) {
    const auto end = std::chrono::steady_clock::now() + d;
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{master_, POLLIN, 0};
      if (poll(&p, 1, 20) > 0) {
        char buf[4096];
        const ssize_t n = read(master_, buf, sizeof buf);
        if (n > 0) out_.append(buf, static_cast<std::size_t>(n));
        if (n <= 0) break;
      }
    }
  }
  // Waits for `text` to appear in the output, up to `limit`.
  bool wait_for(const std::string& text, std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (out_.find(text) == std::string::npos && std::chrono::steady_clock::now() < end) {
      pump(std::chrono::milliseconds(50));
    }
    return out_.find(text) != std::string::npos;
  }
  int wait_exit(std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
      pump(std::chrono::milliseconds(50));
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        pump(std::chrono::milliseconds(100));
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
    }
    return -2;
  }
  const std::string& output() const { return out_; }

 private:
  pid_t pid_ = -1;
  int master_ = -1;
  bool exited_ = false;
  std::string out_;
};

// The fault this test expects is the e-stop's. A paced run's watchdog thread faults the
// session (hold_baseline) when a tick is over 100 ms late, which a time-shared process on a
// loaded 2-core CI machine can be (measured: docs/realtime.md); as root the session runs at
// SCHED_FIFO, as a bedside run would, so only the VM's own hiccups can delay it.
std::vector<std::string> interactive_session(const char* duration_s) {
  std::vector<std::string> argv{STANCE_EXE, "run", "--interactive", "--duration", duration_s};
  if (geteuid() == 0) {
    argv.emplace_back("--rt-priority");
    argv.emplace_back("10");
  }
  return argv;
}

TEST(Interactive, TypedCommandsRunAndSpaceIsEstopWithoutEnter) {
  PtyProcess p(interactive_session("12"));
  ASSERT_TRUE(p.started());
  ASSERT_TRUE(p.wait_for("SPACE or ESC", std::chrono::seconds(10))) << p.output();
  p.type("stand\r");
  ASSERT_TRUE(p.wait_for("sit -> stand", std::chrono::seconds(5))) << p.output();
  ASSERT_TRUE(p.wait_for("ramp_finished", std::chrono::seconds(8))) << p.output();
  p.type(" ");  // no Enter
  ASSERT_TRUE(p.wait_for("stand -> fault", std::chrono::seconds(2))) << p.output();
  EXPECT_NE(p.output().find("estop"), std::string::npos);
  EXPECT_TRUE(p.wait_for("stim_off", std::chrono::seconds(2))) << p.output();
  p.type("sit\r");
  EXPECT_EQ(p.wait_exit(std::chrono::seconds(15)), 0) << p.output();
}

TEST(Interactive, QuitIsRefusedWhileStanding) {
  PtyProcess p(interactive_session("8"));
  ASSERT_TRUE(p.started());
  ASSERT_TRUE(p.wait_for("SPACE or ESC", std::chrono::seconds(10))) << p.output();
  p.type("stand\r");
  ASSERT_TRUE(p.wait_for("sit -> stand", std::chrono::seconds(5))) << p.output();
  p.type("quit\r");
  EXPECT_TRUE(p.wait_for("quit refused", std::chrono::seconds(3))) << p.output();
  EXPECT_EQ(p.wait_exit(std::chrono::seconds(15)), 0);
}

}  // namespace
