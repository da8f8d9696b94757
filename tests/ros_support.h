// What the ROS tests share: a real rosmaster on 127.0.0.1 at a free port,
// started and stopped by the test, and the project's programs run as child
// processes with their output kept.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "ros_runtime.h"

#ifndef BAXTER_BIN_DIR
#error "BAXTER_BIN_DIR must name the folder of the built programs"
#endif

namespace baxter::test {

namespace fs = std::filesystem;

inline int freePort() { return freeLoopbackPort(); }
inline bool portOpen(int port) { return loopbackPortOpen(port); }

inline std::string program(const std::string& name) { return std::string(BAXTER_BIN_DIR) + "/" + name; }

inline std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A program run in the background, its stdout and stderr in one file.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const fs::path& log) : log_(log) {
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
      dup2(fd, 2);
      const int null = open("/dev/null", O_RDONLY);
      dup2(null, 0);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execvp(args[0], args.data());
      _exit(127);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    if (running()) {
      signal(SIGKILL);
      wait(5.0);
    }
  }

  bool running() {
    if (exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
      return false;
    }
    return true;
  }
  void signal(int number) {
    if (!exited_) kill(pid_, number);
  }
  // The exit status (-1: still running after timeout_s, 128+N: signal N).
  int wait(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (running()) {
      if (std::chrono::steady_clock::now() > deadline) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (WIFEXITED(status_)) return WEXITSTATUS(status_);
    if (WIFSIGNALED(status_)) return 128 + WTERMSIG(status_);
    return -2;
  }
  std::string output() const { return readFile(log_); }
  // Waits until the output contains text; false after timeout_s or exit.
  bool waitForOutput(const std::string& text, double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      if (output().find(text) != std::string::npos) return true;
      if (!running()) return output().find(text) != std::string::npos;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

// A folder of its own for one test, under the build tree.
inline fs::path testFolder(const std::string& name) {
  const fs::path folder = fs::path(BAXTER_TEST_OUTPUT_DIR) / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// A real rosmaster on 127.0.0.1 at a free port; ROS_MASTER_URI points at it
// for this process and its children while it lives.
class RosMaster {
 public:
  explicit RosMaster(const fs::path& folder) {
    port_ = freePort();
    uri_ = "http://127.0.0.1:" + std::to_string(port_);
    setenv("ROS_MASTER_URI", uri_.c_str(), 1);
    setenv("ROS_IP", "127.0.0.1", 1);
    setenv("ROS_HOME", folder.c_str(), 1);
    setenv("ROS_LOG_DIR", (folder / "log").c_str(), 1);
    process_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"rosmaster", "--core", "-p", std::to_string(port_)},
        folder / "rosmaster.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
    while (!portOpen(port_)) {
      if (std::chrono::steady_clock::now() > deadline || !process_->running()) {
        throw std::runtime_error("rosmaster did not start on port " + std::to_string(port_) + ": " +
                                 process_->output());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ~RosMaster() {
    process_->signal(SIGINT);
    if (process_->wait(5.0) < 0) process_->signal(SIGKILL);
  }
  const std::string& uri() const { return uri_; }
  int port() const { return port_; }

 private:
  int port_ = 0;
  std::string uri_;
  std::unique_ptr<ChildProcess> process_;
};

}  // namespace baxter::test
