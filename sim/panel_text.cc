#include "sim/panel_text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace imubench {

std::string defaultPanelFontPath() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

std::vector<char32_t> decodeUtf8(const std::string& in) {
  std::vector<char32_t> out;
  const size_t n = in.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = static_cast<unsigned char>(in[i]);
    int len = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
    char32_t code = len == 1 ? c : len == 2 ? c & 0x1F : len == 3 ? c & 0x0F : c & 0x07;
    bool ok = len > 0 && i + len <= n;
    for (int k = 1; ok && k < len; ++k) {
      const unsigned char d = static_cast<unsigned char>(in[i + k]);
      if ((d & 0xC0) != 0x80) ok = false;
      code = (code << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and code points beyond U+10FFFF are not text.
    static const char32_t kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (ok && (code < kMin[len] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF)) ok = false;
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(code);
    i += len;
  }
  return out;
}

void Canvas::fill(int x, int y, int w, int h, const float colour[3]) const {
  const int xa = std::max(0, x), xb = std::min({width, clip_right, x + w}), ya = std::max(0, y), yb = std::min(height, y + h);
  unsigned char v[3];
  for (int k = 0; k < 3; ++k) v[k] = static_cast<unsigned char>(std::lround(std::clamp(colour[k], 0.0f, 1.0f) * 255));
  for (int yy = ya; yy < yb; ++yy)
    for (int xx = xa; xx < xb; ++xx) {
      unsigned char* p = rgb + (static_cast<size_t>(yy) * width + xx) * 3;
      p[0] = v[0], p[1] = v[1], p[2] = v[2];
    }
}

struct PanelFont::Face {
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face) FT_Done_Face(face);
    if (lib) FT_Done_FreeType(lib);
  }
};

PanelFont::PanelFont(const std::string& path, int pixel_height) : face_(new Face), path_(path) {
  struct stat st;
  if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    throw std::runtime_error(path + ": the video panel's font is missing (install fonts-dejavu-core, or run with --no-video)");
  if (FT_Init_FreeType(&face_->lib) != 0) throw std::runtime_error("FreeType: cannot start the library");
  if (FT_New_Face(face_->lib, path.c_str(), 0, &face_->face) != 0)
    throw std::runtime_error(path + ": not a font FreeType can read (the video panel's font; reinstall fonts-dejavu-core)");
  if (FT_Set_Pixel_Sizes(face_->face, 0, static_cast<FT_UInt>(std::max(pixel_height, 4))) != 0)
    throw std::runtime_error(path + ": FreeType cannot scale this font to " + std::to_string(pixel_height) + " px");
  ascent_ = static_cast<int>((face_->face->size->metrics.ascender + 63) >> 6);
  descent_ = static_cast<int>((-face_->face->size->metrics.descender + 63) >> 6);
}

PanelFont::~PanelFont() = default;

const PanelFont::Glyph& PanelFont::glyph(char32_t code) const {
  auto it = cache_.find(code);
  if (it != cache_.end()) return it->second;
  Glyph g;
  FT_Face f = face_->face;
  if (FT_Load_Char(f, code, FT_LOAD_RENDER) == 0) {
    const FT_Bitmap& b = f->glyph->bitmap;
    g.left = f->glyph->bitmap_left;
    g.top = f->glyph->bitmap_top;
    g.advance = static_cast<int>((f->glyph->advance.x + 32) >> 6);
    if (b.pixel_mode == FT_PIXEL_MODE_GRAY) {
      g.w = static_cast<int>(b.width);
      g.h = static_cast<int>(b.rows);
      g.coverage.resize(static_cast<size_t>(g.w) * g.h);
      for (int y = 0; y < g.h; ++y)
        for (int x = 0; x < g.w; ++x)
          g.coverage[static_cast<size_t>(y) * g.w + x] = b.buffer[y * b.pitch + x];
    }
  }
  return cache_.emplace(code, std::move(g)).first->second;
}

int PanelFont::width(const std::string& utf8) const {
  int w = 0;
  for (char32_t c : decodeUtf8(utf8)) w += glyph(c).advance;
  return w;
}

std::vector<PanelFont::GlyphBox> PanelFont::draw(const Canvas& c, int x, int baseline, const std::string& utf8,
                                                 const float colour[3]) const {
  std::vector<GlyphBox> boxes;
  int ink[3];
  for (int k = 0; k < 3; ++k) ink[k] = static_cast<int>(std::lround(std::clamp(colour[k], 0.0f, 1.0f) * 255));
  for (char32_t code : decodeUtf8(utf8)) {
    const Glyph& g = glyph(code);
    const int gx = x + g.left, gy = baseline - g.top;
    if (g.w > 0 && g.h > 0) boxes.push_back({code, gx, gy, gx + g.w, gy + g.h});
    for (int yy = 0; yy < g.h; ++yy) {
      const int py = gy + yy;
      if (py < 0 || py >= c.height) continue;
      for (int xx = 0; xx < g.w; ++xx) {
        const int px = gx + xx;
        const int a = g.coverage[static_cast<size_t>(yy) * g.w + xx];
        if (px < 0 || px >= c.width || px >= c.clip_right || a == 0) continue;
        unsigned char* p = c.rgb + (static_cast<size_t>(py) * c.width + px) * 3;
        // Integer blending (ink over what is there, by the glyph's coverage): exact, the same bytes every time.
        for (int k = 0; k < 3; ++k) p[k] = static_cast<unsigned char>((ink[k] * a + p[k] * (255 - a) + 127) / 255);
      }
    }
    x += g.advance;
  }
  return boxes;
}

}  // namespace imubench
