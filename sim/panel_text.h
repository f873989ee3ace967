// Text for the video's side panel: UTF-8 drawn with FreeType from a TrueType font (DejaVu Sans, Debian's
// fonts-dejavu-core) straight into an RGB frame, anti-aliased, so that the French panel keeps its accents (é, è, à, ç),
// its degree sign and ±, which MuJoCo's ASCII overlay font cannot draw. FreeType's rasteriser is deterministic: the same
// text at the same place gives the same bytes.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace imubench {

// Debian's DejaVu Sans (fonts-dejavu-core).
std::string defaultPanelFontPath();

// UTF-8 to code points; a byte that starts no valid sequence is U+FFFD (the font's replacement glyph).
std::vector<char32_t> decodeUtf8(const std::string& utf8);

// An RGB frame, top row first, 3 bytes a pixel (what the renderer hands the encoder).
struct Canvas {
  unsigned char* rgb;
  int width, height;
  int clip_right = 1 << 30;  // nothing is drawn at or right of this column (the side panel's edge)
  // Fills [x, x + w) x [y, y + h) (y down from the top row), clipped to the frame. Colours in 0..1.
  void fill(int x, int y, int w, int h, const float colour[3]) const;
};

class PanelFont {
 public:
  // Opens the font at `pixel_height` pixels an em. Throws std::runtime_error naming the file when it is missing or is no
  // font FreeType reads.
  PanelFont(const std::string& ttf_path, int pixel_height);
  ~PanelFont();
  PanelFont(const PanelFont&) = delete;
  PanelFont& operator=(const PanelFont&) = delete;

  // One drawn glyph: its code point and its box in the frame, [x0, x1) x [y0, y1) (y down), as draw() placed it.
  struct GlyphBox {
    char32_t code;
    int x0, y0, x1, y1;
  };
  // The pen's advance over `utf8` [px].
  int width(const std::string& utf8) const;
  int ascent() const { return ascent_; }    // above the baseline [px]
  int descent() const { return descent_; }  // below it [px], positive
  int lineHeight() const { return ascent_ + descent_; }
  // Draws `utf8` with its baseline at row `baseline` (y down), starting at column x; returns the boxes of the glyphs
  // that have ink (a space has none).
  std::vector<GlyphBox> draw(const Canvas& c, int x, int baseline, const std::string& utf8, const float colour[3]) const;

 private:
  struct Glyph {
    int left = 0, top = 0, w = 0, h = 0, advance = 0;  // bearing, bitmap size, advance [px]
    std::vector<uint8_t> coverage;                       // w * h, 0..255
  };
  const Glyph& glyph(char32_t code) const;

  struct Face;
  std::unique_ptr<Face> face_;
  mutable std::map<char32_t, Glyph> cache_;
  int ascent_ = 0, descent_ = 0;
  std::string path_;
};

}  // namespace imubench
