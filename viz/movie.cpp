#include "viz/movie.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace pdamp::viz {

namespace fs = std::filesystem;

namespace {

// ffconcat's quoting: inside single quotes, a quote is written '\''.
std::string quoted(const std::string& path) {
  std::string q = "'";
  for (char c : path) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void assemble_movie(const std::string& ffmpeg, const std::vector<std::string>& frames, double fps,
                    const std::string& movie) {
  if (frames.empty()) throw RunError("render: no frames to make " + movie + " from");
  const fs::path list = fs::path(frames.front()).parent_path() / "movie_frames.ffconcat";
  {
    // The concat demuxer takes the frames as listed, so --every K (numbers with gaps) works and
    // PNGs left from an earlier render are not swept in.
    std::ofstream out(list);
    char duration[64];
    std::snprintf(duration, sizeof duration, "duration %.9g\n", 1.0 / fps);
    out << "ffconcat version 1.0\n";
    for (const std::string& f : frames) out << "file " << quoted(fs::absolute(f).string()) << "\n" << duration;
    if (!out) throw RunError("render: cannot write " + list.string());
  }
  const std::string tmp = movie + ".tmp";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.9g", fps);
  std::vector<std::string> args = {ffmpeg, "-y", "-loglevel", "error", "-f", "concat", "-safe", "0", "-i",
                                   list.string(),
                                   // H.264 with yuv420p needs even sizes; pad by a pixel if odd.
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-r", rate, "-c:v", "libx264", "-pix_fmt",
                                   "yuv420p", "-movflags", "+faststart", "-f", "mp4", tmp};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw RunError(std::string("render: fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::execv(ffmpeg.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::error_code ec;
  fs::remove(list, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(tmp, ec);
    throw RunError("render: ffmpeg failed making " + movie + " (exit status " +
                   std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  fs::rename(tmp, movie, ec);
  if (ec) throw RunError("render: cannot rename " + tmp + " to " + movie + ": " + ec.message());
}

}  // namespace pdamp::viz
