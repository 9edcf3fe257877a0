#pragma once
// `pdamp render OUTDIR`: PNG frames of a run's *DATABASE_VTK output, drawn off-screen, on a machine
// with or without a display (docs/outputs.md).
#include <string>

namespace pdamp::viz {

struct RenderOptions {
  std::string out_dir;  ///< the run's output folder (holds frames.pvd)
  int every = 1;        ///< render frames 0, K, 2K, ...
  int width = 1280;     ///< image size, pixels
  int height = 720;
  std::string movie;  ///< when not empty: an MP4 assembled from the PNGs with ffmpeg
  double fps = 25.0;  ///< movie frames per second
};

struct RenderReport {
  int frames = 0;                     ///< PNGs written
  std::string folder;                 ///< where: OUT_DIR/render
  double seconds = 0.0;               ///< wall time of the whole command
  double first_frame_seconds = 0;     ///< the first frame, which also compiles the shaders
  double seconds_per_frame = 0;       ///< reading, drawing and writing one later frame (mean)
  double draw_seconds_per_frame = 0;  ///< of which drawing and writing the PNG
  std::string display;                ///< the X display used
  bool started_xvfb = false;          ///< whether a private Xvfb was started for it
};

/// Writes `OUT_DIR/render/frame_NNNNNN.png` (NNNNNN: the frame's place in frames.pvd, the same
/// number as its .vtp files) for every `every`-th frame: spheres of their true radius coloured by
/// speed (scale bar), the cavity see-through, one camera fitted to the cavity over all frames,
/// and the simulated time. Throws InputError for a missing series, bad options or a missing tool
/// (Xvfb with no display, ffmpeg for a movie) and RunError when a frame cannot be read or written.
RenderReport render_frames(const RenderOptions& options);

/// Parses `WxH` (e.g. `1280x720`); false when malformed or outside 16..16384.
bool parse_size(const std::string& text, int& width, int& height);

}  // namespace pdamp::viz
