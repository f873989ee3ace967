// Offscreen rendering of the MuJoCo world in an OSMesa context (software GL: no window, display or GPU), and the H.264
// encoder pipe. The render loop stays on MuJoCo's C API, as its own sample/record.cc does.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/util/process.h"

namespace imubench {

struct RenderSettings {
  int width = 640, height = 480;
  std::string camera = "front";  // a camera of the model, or "free" (the three values below), or "track"
  double azimuth_deg = 135, elevation_deg = -25, distance_m = 0.35;
  bool high_quality = false;     // 4x MSAA, shadows, reflections (slow on llvmpipe) instead of none of them
  std::string track_body = "board";
};

class Renderer {
 public:
  // Creates the GL context and MuJoCo's rendering context for `m` (sets m->vis.global.offwidth/offheight).
  // Throws std::runtime_error naming what failed.
  Renderer(mjModel* m, const RenderSettings& s);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // One frame of the state in d (positions as of the last mj_forward / mj_step1). `ghost` (w, x, y, z; may be null): the
  // attitude of a translucent board drawn at `ghost_pos`. HUD: two text columns at the top left (labels, values), and a
  // warning line at the bottom (empty: none). rgb: width * height * 3 bytes, top row first.
  void render(const mjModel* m, mjData* d, const double* ghost, const double* ghost_pos, const std::string& hud_labels,
              const std::string& hud_values, const std::string& warning, std::vector<unsigned char>& rgb);

  // How many GL contexts this process has made (tests: --no-video makes none).
  static int contextsCreated();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderSettings s_;
};

// Frames in, MP4 out: raw RGB frames piped to Debian's ffmpeg (libx264, yuv420p). A pipe to the ffmpeg program rather
// than libavcodec: one well-kept encoder whose command line is stable across versions, no codec API to track, and the
// cost of the pipe (1 MB per 640x480 frame) is small against rendering it.
class VideoEncoder {
 public:
  VideoEncoder(const std::string& path, int width, int height, int fps);
  ~VideoEncoder();
  void write(const std::vector<unsigned char>& rgb);
  void close();  // waits for ffmpeg; throws if it failed
  long long frames() const { return frames_; }

 private:
  std::string path_;
  std::unique_ptr<PipedProcess> ffmpeg_;
  size_t frame_bytes_;
  long long frames_ = 0;
};

}  // namespace imubench
