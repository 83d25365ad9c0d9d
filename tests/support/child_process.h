#pragma once
// A program the tests start, kill and wait for: fork + exec (the child inherits none of the test's
// threads), its output on /dev/null (an orphan holds no pipe of ctest's open), killed and reaped
// when it goes out of scope, so no test leaves a process behind on any exit path.
//
//   ChildProcess child(program, {"arg"}, cwd, {"NAME=VALUE"});
//   child.kill(); const int status = child.wait();   // waitpid's status
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <vector>

namespace omni3d::testing {

class ChildProcess {
 public:
  ChildProcess(const std::string& program, const std::vector<std::string>& args,
               const std::filesystem::path& cwd = {}, const std::vector<std::string>& env = {}) {
    std::vector<char*> argv = {const_cast<char*>(program.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      if (null < 0 || (!cwd.empty() && ::chdir(cwd.c_str()) != 0)) ::_exit(126);
      for (const std::string& setting : env) ::putenv(const_cast<char*>(setting.c_str()));
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
      ::execv(program.c_str(), argv.data());
      ::_exit(127);
    }
  }
  ~ChildProcess() {
    if (pid_ > 0) {
      kill();
      wait();
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  void kill() const { signal(SIGKILL); }
  void signal(int number) const {
    if (pid_ > 0) ::kill(pid_, number);  // never kill(-1, ...): every process
  }
  // True once it has ended (then reaped; wait() returns its status).
  bool ended() {
    if (pid_ <= 0) return true;
    if (::waitpid(pid_, &status_, WNOHANG) != pid_) return false;
    pid_ = -1;
    return true;
  }
  int wait() {  // waitpid's status
    while (pid_ > 0 && ::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status_;
  }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
};

}  // namespace omni3d::testing
