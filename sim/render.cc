#include "sim/render.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "app/util/lang.h"

namespace imubench {

struct Renderer::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's colour buffer (RGBA)
  mjvScene scn;
  mjrContext con;
  mjvCamera cam;
  mjvOption opt;
  bool made = false;
  int panel_w = -1;         // fixed at the first frame
  int imu_site = -1, axes_site = -1;
};

namespace {
int g_contexts = 0;
}

int Renderer::contextsCreated() { return g_contexts; }

Renderer::Renderer(mjModel* m, const RenderSettings& s) : impl_(new Impl), s_(s) {
  Impl& r = *impl_;
  r.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!r.ctx) throw std::runtime_error("OSMesa: cannot create a GL context");
  ++g_contexts;
  r.buffer.resize(static_cast<size_t>(s.width) * s.height * 4);
  if (!OSMesaMakeCurrent(r.ctx, r.buffer.data(), GL_UNSIGNED_BYTE, s.width, s.height))
    throw std::runtime_error("OSMesa: cannot make the context current");
  m->vis.global.offwidth = s.width;
  m->vis.global.offheight = s.height;
  m->vis.quality.offsamples = s.high_quality ? 4 : 0;
  mjv_defaultScene(&r.scn);
  mjr_defaultContext(&r.con);
  mjv_defaultOption(&r.opt);
  mjv_defaultCamera(&r.cam);
  mjv_makeScene(m, &r.scn, 2000);
  // The font grows with the frame: 480 lines -> 100 %, 720 -> 150 %, 1080 -> 200 %.
  const int fontscale = s.height < 360 ? mjFONTSCALE_50 : s.height < 600 ? mjFONTSCALE_100
                        : s.height < 900 ? mjFONTSCALE_150 : mjFONTSCALE_200;
  mjr_makeContext(m, &r.con, fontscale);
  r.imu_site = mj_name2id(m, mjOBJ_SITE, "imu");
  r.axes_site = mj_name2id(m, mjOBJ_SITE, "axes0");
  r.made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &r.con);
  if (r.con.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo: no offscreen buffer");
  r.scn.flags[mjRND_SHADOW] = s.high_quality;
  r.scn.flags[mjRND_REFLECTION] = s.high_quality;
  if (s.camera == "free" || s.camera == "track") {
    r.cam.type = s.camera == "track" ? mjCAMERA_TRACKING : mjCAMERA_FREE;
    r.cam.azimuth = s.azimuth_deg;
    r.cam.elevation = s.elevation_deg;
    r.cam.distance = s.distance_m;
    const int body = mj_name2id(m, mjOBJ_BODY, s.track_body.c_str());
    if (s.camera == "track") {
      if (body < 0)
        throw std::runtime_error(msgText("the model has no body '", "le modèle n'a pas de corps « ") + s.track_body +
                                 msgText("' to track", " » à suivre"));
      r.cam.trackbodyid = body;
    }
  } else {
    const int id = mj_name2id(m, mjOBJ_CAMERA, s.camera.c_str());
    if (id < 0)
      throw std::runtime_error(msgText("the model has no camera '", "le modèle n'a pas de caméra « ") + s.camera +
                               msgText("' (outputs.video.camera)", " » (outputs.video.camera)"));
    r.cam.type = mjCAMERA_FIXED;
    r.cam.fixedcamid = id;
  }
}

Renderer::~Renderer() {
  if (impl_->made) {
    mjr_freeContext(&impl_->con);
    mjv_freeScene(&impl_->scn);
  }
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

int Renderer::panelWidth() const { return std::max(impl_->panel_w, 0); }

std::string asciiForFont(const std::string& in) {
  std::string out;
  for (size_t i = 0; i < in.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(in[i]);
    if (c < 0x80) {
      out += static_cast<char>(c >= 32 || c == '\n' ? c : '?');
      continue;
    }
    size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;  // bytes of this UTF-8 sequence
    if (c == 0xC3 && i + 1 < in.size()) {
      // U+00C0..U+00FF: the Latin-1 letters, by their second byte.
      static const char* kFold = "AAAAAAACEEEEIIIIDNOOOOOxOUUUUYTsaaaaaaaceeeeiiiidnooooo/ouuuuyty";
      const unsigned char d = static_cast<unsigned char>(in[i + 1]);
      if (d >= 0x80 && d <= 0xBF) out += kFold[d - 0x80];
      else out += '?';
    } else if (c == 0xC5 && i + 1 < in.size() && (in[i + 1] == '\x92' || in[i + 1] == '\x93')) {
      out += in[i + 1] == '\x92' ? "OE" : "oe";
    } else if (c == 0xC2 && i + 1 < in.size() && in[i + 1] == '\xB0') {
      out += "deg";
    } else if (c == 0xC2 && i + 1 < in.size() && in[i + 1] == '\xB1') {
      out += "+-";
    } else if (c == 0xE2 && i + 2 < in.size() && in[i + 1] == '\x80' && (in[i + 2] == '\x93' || in[i + 2] == '\x94')) {
      out += '-';  // en and em dashes
    } else {
      out += '?';
    }
    i += n - 1;
  }
  return out;
}

int addAxes(mjvScene* scn, const mjtNum origin[3], const mjtNum mat[9], mjtNum length, mjtNum width,
            const char* const labels[3]) {
  static const float kColour[3][4] = {{0.95f, 0.15f, 0.15f, 1}, {0.10f, 0.80f, 0.15f, 1}, {0.15f, 0.35f, 1.0f, 1}};
  if (scn->ngeom + 6 > scn->maxgeom) return 0;
  for (int k = 0; k < 3; ++k) {
    // Column k of the rotation: where the frame's k-th axis points in the world.
    const mjtNum dir[3] = {mat[k], mat[3 + k], mat[6 + k]};
    mjtNum tip[3], at[3];
    for (int i = 0; i < 3; ++i) {
      tip[i] = origin[i] + length * dir[i];
      at[i] = origin[i] + (length + 2.5 * width) * dir[i];
    }
    mjvGeom* g = scn->geoms + scn->ngeom++;
    mjv_initGeom(g, mjGEOM_ARROW, nullptr, nullptr, nullptr, kColour[k]);
    mjv_makeConnector(g, mjGEOM_ARROW, width, origin[0], origin[1], origin[2], tip[0], tip[1], tip[2]);
    // MuJoCo's renderer draws an arrow half of size[2] long (a shaft of size[2]/3, a head of size[2]/6).
    g->size[2] = static_cast<float>(2 * length);
    g->category = mjCAT_DECOR;
    g->emission = 0.4f;
    mjvGeom* l = scn->geoms + scn->ngeom++;
    const mjtNum size[3] = {width, width, width};
    mjv_initGeom(l, mjGEOM_LABEL, size, at, nullptr, kColour[k]);
    std::snprintf(l->label, sizeof(l->label), "%s", labels[k]);
    l->category = mjCAT_DECOR;
  }
  return 6;
}

namespace {

// Pixel layout of the side panel, in GL's coordinates (y up from the bottom row).
struct Painter {
  const mjrContext& con;
  int W, H;
  int textWidth(const std::string& s, bool big = false) const {
    int w = 0;
    for (unsigned char c : s)
      if (c < 127) w += big ? con.charWidthBig[c] : con.charWidth[c];
    return w;
  }
  int lineHeight() const { return con.charHeight + con.charHeight / 3; }
  // Text with its baseline-ish bottom at pixel (x, y).
  void text(const std::string& s, int x, int y, const float rgb[3], int font = mjFONT_NORMAL) const {
    if (s.empty()) return;
    glViewport(0, 0, W, H);
    mjr_text(font, s.c_str(), &con, (x + 0.5f) / W, (y + 0.5f) / H, rgb[0], rgb[1], rgb[2]);
  }
  void rect(int x, int y, int w, int h, float r, float g, float b, float a = 1) const {
    mjr_rectangle(mjrRect{x, y, w, h}, r, g, b, a);
  }
};

const float kWhite[3] = {0.95f, 0.95f, 0.95f}, kGrey[3] = {0.65f, 0.68f, 0.72f}, kRed[3] = {1.0f, 0.35f, 0.3f};

}  // namespace

void Renderer::render(const mjModel* m, mjData* d, const double* ghost, const double* ghost_pos, const Overlay& overlay,
                      std::vector<unsigned char>& rgb) {
  Impl& r = *impl_;
  const Painter p{r.con, s_.width, s_.height};
  const int pad = std::max(2, r.con.charHeight / 2);
  const std::string title = asciiForFont(overlay.title), caption = asciiForFont(overlay.lcd_caption),
                    legend = asciiForFont(overlay.legend);
  std::vector<HudRow> rows;
  rows.push_back(overlay.header);
  for (const HudRow& row : overlay.rows) rows.push_back(row);
  for (HudRow& row : rows) {
    row.label = asciiForFont(row.label);
    for (auto& c : row.cells) c = asciiForFont(c);
  }
  // Column widths: the widest label, and room for "-000.0" in each number column. The header's words may be wider than
  // their column: they are drawn right to left, each moved left of the next (over the label column if need be).
  int label_w = 0, cell_w = p.textWidth("-000.0");
  for (size_t i = 0; i < rows.size(); ++i) {
    label_w = std::max(label_w, p.textWidth(rows[i].label));
    if (i > 0)
      for (const auto& c : rows[i].cells) cell_w = std::max(cell_w, p.textWidth(c));
  }
  cell_w += pad / 2 + 2;
  // An LCD cell: a digit and a margin (wider letters overhang it a little, as they are centred).
  const int lcd_cell = r.con.charWidth[static_cast<unsigned char>('0')] + 2;
  if (r.panel_w < 0) {
    const int table = pad + label_w + 3 * cell_w + pad;
    const int lcd = overlay.lcd ? 16 * (lcd_cell + 1) + 4 * pad : 0;
    const int words = 2 * pad + p.textWidth(title);  // the caption and legend are cut if longer
    r.panel_w = std::min(std::max({table, lcd, words}), s_.width / 2);
  }
  const int pw = r.panel_w;

  if (r.cam.type == mjCAMERA_FREE) {
    for (int k = 0; k < 3; ++k) r.cam.lookat[k] = r.imu_site >= 0 ? d->site_xpos[3 * r.imu_site + k] : 0;
  }
  mjv_updateScene(m, d, &r.opt, nullptr, &r.cam, mjCAT_ALL, &r.scn);
  // The world axes on the base (site axes0: its size is their length), the body axes on the chip.
  {
    static const char* const kWorld[3] = {"X0", "Y0", "Z0"};
    static const char* const kBody[3] = {"X_IMU", "Y_IMU", "Z_IMU"};
    const mjtNum eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, zero[3] = {0, 0, 0};
    const mjtNum len0 = r.axes_site >= 0 ? m->site_size[3 * r.axes_site] : 0.04;
    const mjtNum len_body = r.axes_site >= 0 ? m->site_size[3 * r.axes_site + 1] : 0.032;
    addAxes(&r.scn, r.axes_site >= 0 ? d->site_xpos + 3 * r.axes_site : zero, eye, len0, 0.03 * len0, kWorld);
    if (r.imu_site >= 0)
      addAxes(&r.scn, d->site_xpos + 3 * r.imu_site, d->site_xmat + 9 * r.imu_site, len_body, 0.03 * len_body, kBody);
  }
  if (ghost && ghost_pos && r.scn.ngeom < r.scn.maxgeom) {
    // A translucent board, a little larger than the real one so that both show, posed by the estimate.
    mjvGeom* g = r.scn.geoms + r.scn.ngeom++;
    const mjtNum size[3] = {0.026, 0.013, 0.0025};
    mjtNum mat[9];
    mju_quat2Mat(mat, ghost);
    const float rgba[4] = {1.0f, 0.55f, 0.1f, 0.35f};
    mjv_initGeom(g, mjGEOM_BOX, size, ghost_pos, mat, rgba);
    g->category = mjCAT_DECOR;
  }
  const mjrRect full = {0, 0, s_.width, s_.height};
  mjr_render(mjrRect{pw, 0, s_.width - pw, s_.height}, &r.scn, &r.con);

  // The side panel.
  p.rect(0, 0, pw, s_.height, 0.10f, 0.11f, 0.13f);
  const int lh = p.lineHeight();
  int y = s_.height - pad - r.con.charHeight;
  p.text(title, pad, y, kWhite);
  y -= lh + pad / 2;
  for (size_t i = 0; i < rows.size(); ++i) {
    const float* colour = i == 0 ? kGrey : kWhite;
    p.text(rows[i].label, pad, y, colour);
    int left_limit = pw;
    for (int k = 2; k >= 0; --k) {
      const int right = std::min(pad + label_w + (k + 1) * cell_w, left_limit - pad);
      const int x = right - p.textWidth(rows[i].cells[k]);
      p.text(rows[i].cells[k], x, y, colour);
      left_limit = x;
    }
    y -= lh;
  }
  for (const std::string& note : overlay.notes) {
    p.text(asciiForFont(note), pad, y, kRed);
    y -= lh;
  }
  if (overlay.lcd) {
    y -= pad;
    p.text(caption, pad, y, kGrey);
    // The module: a dark bezel, the backlit glass, 16 x 2 character cells (faint blocks, as an HD44780's unlit dots).
    const int cell_h = r.con.charHeight + 4, gap = 1;
    const int glass_w = 16 * (lcd_cell + gap) + gap + 2 * pad, glass_h = 2 * (cell_h + gap) + gap + 2 * pad;
    const int x0 = std::max(pad, (pw - glass_w) / 2), top = y - pad / 2;
    p.rect(x0 - pad / 2, top - glass_h - pad / 2, glass_w + pad, glass_h + pad, 0.04f, 0.04f, 0.05f);
    const float* b = overlay.lcd_backlight;
    p.rect(x0, top - glass_h, glass_w, glass_h, b[0], b[1], b[2]);
    for (int row = 0; row < 2; ++row) {
      const std::string line = asciiForFont(overlay.lcd_line[row]);
      const int cy = top - pad - (row + 1) * (cell_h + gap);
      for (int col = 0; col < 16; ++col) {
        const int cx = x0 + pad + gap + col * (lcd_cell + gap);
        p.rect(cx, cy, lcd_cell, cell_h, b[0] * 1.12f + 0.03f, b[1] * 1.12f + 0.03f, b[2] * 1.12f + 0.03f);
        if (col < int(line.size()) && line[col] != ' ') {
          const std::string ch(1, line[col]);
          p.text(ch, cx + (lcd_cell - p.textWidth(ch)) / 2, cy + 3, overlay.lcd_ink);
        }
      }
    }
    y = top - glass_h - pad - lh;
  }
  if (!legend.empty()) p.text(legend, pad, pad, kGrey);
  (void)y;
  rgb.resize(static_cast<size_t>(s_.width) * s_.height * 3);
  std::vector<unsigned char> tmp(rgb.size());
  mjr_readPixels(tmp.data(), nullptr, full, &r.con);
  // mjr_readPixels returns rows bottom-up.
  const size_t row = static_cast<size_t>(s_.width) * 3;
  for (int yy = 0; yy < s_.height; ++yy)
    std::memcpy(rgb.data() + row * yy, tmp.data() + row * (s_.height - 1 - yy), row);
}

void Renderer::render(const mjModel* m, mjData* d, const double* ghost, const double* ghost_pos,
                      const std::string& hud_labels, const std::string& hud_values, const std::string& warning,
                      std::vector<unsigned char>& rgb) {
  Overlay o;
  size_t a = 0, b = 0;
  while (a <= hud_labels.size() || b <= hud_values.size()) {
    const size_t ea = std::min(hud_labels.find('\n', a), hud_labels.size());
    const size_t eb = std::min(hud_values.find('\n', b), hud_values.size());
    HudRow row;
    if (a <= hud_labels.size()) row.label = hud_labels.substr(a, ea - a);
    if (b <= hud_values.size()) row.cells[2] = hud_values.substr(b, eb - b);
    o.rows.push_back(row);
    a = ea + 1;
    b = eb + 1;
  }
  if (!warning.empty()) o.notes.push_back(warning);
  render(m, d, ghost, ghost_pos, o, rgb);
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps)
    : path_(path), frame_bytes_(static_cast<size_t>(width) * height * 3) {
  // The output path is one argument of ffmpeg's argv (no shell): any name the file system takes works. "file:" keeps
  // ffmpeg from reading a protocol prefix ("x:y.mp4") out of it.
  try {
    ffmpeg_ = std::make_unique<PipedProcess>(std::vector<std::string>{
        "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
        std::to_string(width) + "x" + std::to_string(height), "-r", std::to_string(fps), "-i", "pipe:0", "-an", "-c:v",
        "libx264", "-preset", "veryfast", "-crf", "23", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
        "file:" + path});
  } catch (const SpawnError& e) {
    throw std::runtime_error(path + msgText(": cannot encode the video: ", ": impossible d'encoder la vidéo : ") +
                             e.what() +
                             msgText(" (install ffmpeg, or --no-video)", " (installez ffmpeg, ou --no-video)"));
  }
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::write(const std::vector<unsigned char>& rgb) {
  if (rgb.size() != frame_bytes_) throw std::logic_error("video frame of the wrong size");
  if (!ffmpeg_ || !ffmpeg_->write(rgb.data(), rgb.size()))
    throw std::runtime_error(path_ + msgText(": ffmpeg stopped taking frames", ": ffmpeg n'accepte plus d'images"));
  ++frames_;
}

void VideoEncoder::close() {
  if (!ffmpeg_) return;
  const ProcessResult r = ffmpeg_->finish();
  ffmpeg_.reset();
  if (!r.ok())
    throw std::runtime_error(path_ + msgText(": ffmpeg failed (", ": ffmpeg a échoué (") + r.describe() + ")");
}

}  // namespace imubench
