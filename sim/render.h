// Offscreen rendering of the MuJoCo world in an OSMesa context (software GL: no window, display or GPU), and the H.264
// encoder pipe. The render loop stays on MuJoCo's C API, as its own sample/record.cc does.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/util/process.h"
#include "sim/panel_text.h"

namespace imubench {

struct RenderSettings {
  int width = 640, height = 480;
  std::string camera = "front";  // a camera of the model, or "free" (the three values below), or "track"
  double azimuth_deg = 135, elevation_deg = -25, distance_m = 0.35;
  bool high_quality = false;     // 4x MSAA, shadows, reflections (slow on llvmpipe) instead of none of them
  std::string track_body = "board";
  std::string font_path = defaultPanelFontPath();  // the side panel's TrueType font (sim/panel_text.h)
  bool panel = true;  // false: no side panel, the scene fills the frame
};

// What the video draws beside the scene, in a side panel on the left: the scene is rendered in the rest of the frame, so
// no text ever covers the model. Text is UTF-8, drawn with FreeType in DejaVu Sans (sim/panel_text.h): accents, the
// degree sign and ± as written. (MuJoCo's own ASCII font only labels the axes in the scene: X0, X_IMU...)
struct HudRow {
  std::string label;
  std::string cells[3];  // right-aligned in three columns
};
struct Overlay {
  std::string title;             // the first line (the time)
  HudRow header;                 // the columns' names
  std::vector<HudRow> rows;
  std::vector<std::string> notes;  // warnings, in red under the table (SATURATED, gimbal lock)
  // A 16x2 character display like the rig's Grove LCD: each line's first 16 characters, one per cell.
  bool lcd = false;
  std::string lcd_caption;
  std::string lcd_line[2];
  float lcd_backlight[3] = {0.10f, 0.25f, 0.95f}, lcd_ink[3] = {0.92f, 0.95f, 1.0f};
  std::string legend;            // the last line (the axes' colours)
  // What the scenario shows (its description), wrapped into the panel's free space above the legend; the lines that do
  // not fit are left out, the last shown ending in "…".
  std::string caption;
};

class Renderer {
 public:
  // Creates the GL context and MuJoCo's rendering context for `m` (sets m->vis.global.offwidth/offheight).
  // Throws std::runtime_error naming what failed (the font file when it is missing, before any GL context is made).
  Renderer(mjModel* m, const RenderSettings& s);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // One frame of the state in d (positions as of the last mj_forward / mj_step1). `ghost` (w, x, y, z; may be null): the
  // attitude of a translucent board drawn at `ghost_pos`. The body axes X_IMU, Y_IMU, Z_IMU are drawn at the site `imu`
  // (its world orientation: the true attitude) and the world axes X0, Y0, Z0 at the site `axes0` (the world origin if the
  // model has none), X red, Y green, Z blue. rgb: width * height * 3 bytes, top row first.
  void render(const mjModel* m, mjData* d, const double* ghost, const double* ghost_pos, const Overlay& overlay,
              std::vector<unsigned char>& rgb);
  // The same with a plain two-column HUD (labels, values) and a warning line: for callers that only need a frame.
  void render(const mjModel* m, mjData* d, const double* ghost, const double* ghost_pos, const std::string& hud_labels,
              const std::string& hud_values, const std::string& warning, std::vector<unsigned char>& rgb);

  // How many GL contexts this process has made (tests: --no-video makes none).
  static int contextsCreated();
  // The side panel's width [px] (the scene fills the rest, to its right).
  int panelWidth() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderSettings s_;
};

// The axis arrows added to a scene (sim/render.cc draws them; tests check their directions): from `origin` along each
// column of the 3x3 row-major rotation `mat`, `length` long. Returns the number of geoms added (0 when the scene is full).
int addAxes(mjvScene* scn, const mjtNum origin[3], const mjtNum mat[9], mjtNum length, mjtNum width,
            const char* const labels[3]);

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
