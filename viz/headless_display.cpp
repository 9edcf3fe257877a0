#include "viz/headless_display.h"

// Xlib's macros (None, Bool, Status ...) stay in this file: nothing else here includes it.
#include <X11/Xlib.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace pdamp::viz {
namespace {

constexpr int kStartTimeoutMs = 20000;

// The last lines Xvfb wrote, for an error message.
std::string tail_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  std::string text;
  for (size_t i = lines.size() > 4 ? lines.size() - 4 : 0; i < lines.size(); ++i) text += "\n  " + lines[i];
  return text;
}

}  // namespace

bool display_answers(const std::string& display) {
  Display* d = XOpenDisplay(display.empty() ? nullptr : display.c_str());
  if (!d) return false;
  XCloseDisplay(d);
  return true;
}

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

HeadlessDisplay::HeadlessDisplay(int width, int height) {
  const char* current = std::getenv("DISPLAY");
  had_display_ = current != nullptr;
  if (current) saved_display_ = current;
  if (current && *current && display_answers(current)) {
    display_ = current;
    return;
  }
  start_xvfb(width, height);
}

void HeadlessDisplay::start_xvfb(int width, int height) {
  const std::string xvfb = find_on_path("Xvfb");
  if (xvfb.empty())
    throw InputError("render: no X display (DISPLAY is " + std::string(had_display_ ? "not answering" : "unset") +
                     ") and Xvfb is not installed (apt-get install xvfb)");
  char log_path[] = "/tmp/pdamp_xvfb_XXXXXX";
  const int log_fd = ::mkstemp(log_path);
  int ready[2];
  if (::pipe(ready) != 0) throw RunError(std::string("render: pipe: ") + std::strerror(errno));
  // The virtual screen need not be as large as the image (frames are drawn off-screen), but a
  // screen at least that large avoids surprises with drivers that clamp to it.
  const std::string screen = std::to_string(std::max(width, 640)) + "x" + std::to_string(std::max(height, 480)) + "x24";
  const std::string fd_text = std::to_string(ready[1]);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw RunError(std::string("render: fork: ") + std::strerror(errno));
  if (pid == 0) {
    // The server goes when pdamp goes, however pdamp ends.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(1);
    ::close(ready[0]);
    const int null_fd = ::open("/dev/null", O_RDWR);
    ::dup2(null_fd, 0);
    ::dup2(log_fd >= 0 ? log_fd : null_fd, 1);
    ::dup2(log_fd >= 0 ? log_fd : null_fd, 2);
    ::setsid();  // a terminal's Ctrl-C reaches pdamp, which then stops the server itself
    std::vector<std::string> args = {xvfb,   "-displayfd", fd_text, "-screen", "0",
                                     screen, "-nolisten",  "tcp",   "-noreset"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(xvfb.c_str(), argv.data());
    ::_exit(127);
  }
  xvfb_ = pid;
  ::close(ready[1]);
  if (log_fd >= 0) ::close(log_fd);

  // Xvfb writes its display number to the pipe once it accepts connections.
  std::string number;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kStartTimeoutMs);
  bool done = false;
  while (!done) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) break;
    pollfd p{ready[0], POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    char buffer[32];
    const ssize_t got = ::read(ready[0], buffer, sizeof buffer);
    if (got <= 0) break;  // the server exited
    for (ssize_t i = 0; i < got; ++i) {
      if (buffer[i] == '\n')
        done = true;
      else if (!done)
        number += buffer[i];
    }
  }
  ::close(ready[0]);
  if (!done || number.empty()) {
    const std::string why = tail_of(log_path);
    ::kill(xvfb_, SIGTERM);
    ::waitpid(xvfb_, nullptr, 0);
    xvfb_ = -1;
    ::unlink(log_path);
    throw RunError("render: no X display and Xvfb did not start" + (why.empty() ? std::string() : ":" + why));
  }
  ::unlink(log_path);  // Xvfb keeps writing to the open file; the name is not needed
  display_ = ":" + number;
  ::setenv("DISPLAY", display_.c_str(), 1);
}

HeadlessDisplay::~HeadlessDisplay() {
  if (xvfb_ > 0) {
    ::kill(xvfb_, SIGTERM);
    ::waitpid(xvfb_, nullptr, 0);
    if (had_display_)
      ::setenv("DISPLAY", saved_display_.c_str(), 1);
    else
      ::unsetenv("DISPLAY");
  }
}

}  // namespace pdamp::viz
