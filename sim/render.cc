#include "sim/render.h"

#include "sim/panel_text.h"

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
  std::unique_ptr<PanelFont> font;  // the side panel's text
};

namespace {
int g_contexts = 0;
}

int Renderer::contextsCreated() { return g_contexts; }

Renderer::Renderer(mjModel* m, const RenderSettings& s) : impl_(new Impl), s_(s) {
  Impl& r = *impl_;
  // The panel's text grows with the frame: 14 px an em at 480 lines, 21 at 720, 32 at 1080 (the French table's labels
  // and three angles then fit in the half frame the panel may take). The font first: a missing font file is said before
  // any GL context is made.
  r.font = std::make_unique<PanelFont>(s.font_path, std::max(8, static_cast<int>(std::lround(s.height * 14.0 / 480.0))));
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

const float kWhite[3] = {0.95f, 0.95f, 0.95f}, kGrey[3] = {0.65f, 0.68f, 0.72f}, kRed[3] = {1.0f, 0.35f, 0.3f},
            kPanel[3] = {0.10f, 0.11f, 0.13f}, kBezel[3] = {0.04f, 0.04f, 0.05f};

}  // namespace

void Renderer::render(const mjModel* m, mjData* d, const double* ghost, const double* ghost_pos, const Overlay& overlay,
                      std::vector<unsigned char>& rgb) {
  Impl& r = *impl_;
  const PanelFont& f = *r.font;
  const int pad = std::max(2, f.lineHeight() / 2);
  std::vector<HudRow> rows;
  rows.push_back(overlay.header);
  for (const HudRow& row : overlay.rows) rows.push_back(row);
  // Column widths: the widest label, and room for "+000.0" in each number column (DejaVu's '+' is wider than its '-',
  // and the panel's width is fixed at the first frame, before the angles are known). The header's words may be wider
  // than their column: they are drawn right to left, each moved left of the next (over the label column if need be).
  int label_w = 0, cell_w = std::max(f.width("+000.0"), f.width("-000.0"));
  for (size_t i = 0; i < rows.size(); ++i) {
    label_w = std::max(label_w, f.width(rows[i].label));
    if (i > 0)
      for (const auto& c : rows[i].cells) cell_w = std::max(cell_w, f.width(c));
  }
  cell_w += pad / 2 + 2;
  // An LCD cell: a digit and a margin (wider letters overhang it a little, as they are centred).
  const int lcd_cell = f.width("0") + 2;
  if (r.panel_w < 0 && !s_.panel) r.panel_w = 0;  // the scene alone (imubench live draws its own panel)
  if (r.panel_w < 0) {
    // The header's words in a row, each a pad from the next, never over its label ("degrés").
    int header = 2 * pad + f.width(overlay.header.label);
    for (const auto& w : overlay.header.cells) header += pad + f.width(w);
    const int table = std::max(pad + label_w + 3 * cell_w + pad, header);
    const int lcd = overlay.lcd ? 16 * (lcd_cell + 1) + 4 * pad : 0;
    const int words = 2 * pad + f.width(overlay.title);  // the caption and legend are cut if longer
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
  rgb.resize(static_cast<size_t>(s_.width) * s_.height * 3);
  std::vector<unsigned char> tmp(rgb.size());
  mjr_readPixels(tmp.data(), nullptr, full, &r.con);
  // mjr_readPixels returns rows bottom-up.
  const size_t row_bytes = static_cast<size_t>(s_.width) * 3;
  for (int yy = 0; yy < s_.height; ++yy)
    std::memcpy(rgb.data() + row_bytes * yy, tmp.data() + row_bytes * (s_.height - 1 - yy), row_bytes);

  if (pw == 0) return;
  // The side panel, drawn on the frame (rows from the top) with FreeType: UTF-8 as it is, accents and all.
  Canvas c{rgb.data(), s_.width, s_.height};
  c.clip_right = pw;
  c.fill(0, 0, pw, s_.height, kPanel);
  const int lh = f.lineHeight() + f.lineHeight() / 4;
  int top = pad;  // the top of the next line
  f.draw(c, pad, top + f.ascent(), overlay.title, kWhite);
  top += lh + pad / 2;
  for (size_t i = 0; i < rows.size(); ++i) {
    const float* colour = i == 0 ? kGrey : kWhite;
    const int base = top + f.ascent();
    f.draw(c, pad, base, rows[i].label, colour);
    int left_limit = pw;
    for (int k = 2; k >= 0; --k) {
      const int right = std::min(pw - pad - (2 - k) * cell_w, left_limit - pad);  // columns against the right edge
      const int x = right - f.width(rows[i].cells[k]);
      f.draw(c, x, base, rows[i].cells[k], colour);
      left_limit = x;
    }
    top += lh;
  }
  for (const std::string& note : overlay.notes) {
    f.draw(c, pad, top + f.ascent(), note, kRed);
    top += lh;
  }
  if (overlay.lcd) {
    top += pad;
    f.draw(c, pad, top + f.ascent(), overlay.lcd_caption, kGrey);
    top += lh;
    // The module: a dark bezel, the backlit glass, 16 x 2 character cells (faint blocks, as an HD44780's unlit dots).
    const int cell_h = f.lineHeight() + 4, gap = 1;
    const int glass_w = 16 * (lcd_cell + gap) + gap + 2 * pad, glass_h = 2 * (cell_h + gap) + gap + 2 * pad;
    const int x0 = std::max(pad, (pw - glass_w) / 2), gtop = top + pad / 2;
    c.fill(x0 - pad / 2, gtop - pad / 2, glass_w + pad, glass_h + pad, kBezel);
    const float* b = overlay.lcd_backlight;
    c.fill(x0, gtop, glass_w, glass_h, b);
    const float cell_colour[3] = {b[0] * 1.12f + 0.03f, b[1] * 1.12f + 0.03f, b[2] * 1.12f + 0.03f};
    for (int row = 0; row < 2; ++row) {
      const std::vector<char32_t> line = decodeUtf8(overlay.lcd_line[row]);
      const int cy = gtop + pad + gap + row * (cell_h + gap);
      for (int col = 0; col < 16; ++col) {
        const int cx = x0 + pad + gap + col * (lcd_cell + gap);
        c.fill(cx, cy, lcd_cell, cell_h, cell_colour);
        if (col < int(line.size()) && line[col] != U' ') {
          std::string ch;  // the one character, back to UTF-8
          const char32_t u = line[col];
          if (u < 0x80) ch = std::string(1, static_cast<char>(u));
          else if (u < 0x800) ch = {static_cast<char>(0xC0 | (u >> 6)), static_cast<char>(0x80 | (u & 0x3F))};
          else ch = {static_cast<char>(0xE0 | (u >> 12)), static_cast<char>(0x80 | ((u >> 6) & 0x3F)),
                     static_cast<char>(0x80 | (u & 0x3F))};
          f.draw(c, cx + (lcd_cell - f.width(ch)) / 2, cy + 2 + f.ascent(), ch, overlay.lcd_ink);
        }
      }
    }
    top = gtop + glass_h + pad;
  }
  if (!overlay.caption.empty()) {
    // Words wrapped to the panel's width, as many lines as fit above the legend.
    const int bottom = s_.height - pad - f.lineHeight() - pad / 2, width = pw - 2 * pad;
    const int room = std::max(0, (bottom - top - pad) / lh);
    std::vector<std::string> lines(1);
    size_t at = 0;
    const std::string& text = overlay.caption;
    while (at < text.size()) {
      const size_t sp = text.find(' ', at);
      const std::string word = text.substr(at, sp == std::string::npos ? std::string::npos : sp - at);
      at = sp == std::string::npos ? text.size() : sp + 1;
      const std::string joined = lines.back().empty() ? word : lines.back() + " " + word;
      if (lines.back().empty() || f.width(joined) <= width) lines.back() = joined;
      else lines.push_back(word);
    }
    if (static_cast<int>(lines.size()) > room) {
      lines.resize(static_cast<size_t>(room));
      if (!lines.empty()) {
        std::string& last = lines.back();
        while (!last.empty() && f.width(last + " …") > width) {
          const size_t cut = last.find_last_of(' ');
          last = cut == std::string::npos ? std::string() : last.substr(0, cut);
        }
        last += last.empty() ? "…" : " …";
      }
    }
    top += pad;
    for (const std::string& line : lines) {
      f.draw(c, pad, top + f.ascent(), line, kGrey);
      top += lh;
    }
  }
  if (!overlay.legend.empty()) f.draw(c, pad, s_.height - pad - f.descent(), overlay.legend, kGrey);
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
