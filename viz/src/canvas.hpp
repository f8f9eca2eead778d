// A cairo drawing surface whose picture ends up in a file atomically (PNG, SVG or PDF by the
// extension), and the small drawing helpers every picture of jl2p_viz shares.
//
// Coordinates: cairo's, origin top left, y down; units are pixels for PNG and points (1/72
// inch) for SVG and PDF, so one layout serves all three.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/util/atomic_file.hpp"

namespace jl2p::viz {

enum class PictureFormat { kPng, kSvg, kPdf };

// The extension of `path` in lower case, with its dot (".png"), or "".
std::string lower_extension(const std::filesystem::path& path);

// By extension (.png, .svg, .pdf, case-insensitive); InputError naming the file otherwise.
PictureFormat picture_format(const std::filesystem::path& out);

class Canvas {
 public:
  // Checks the extension and opens the AtomicFile first, so a bad name or an existing file
  // (kRefuse) fails before any drawing. The canvas starts filled with white.
  Canvas(const std::filesystem::path& out, double width, double height, Overwrite overwrite);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }
  double width() const { return width_; }
  double height() const { return height_; }

  // Finishes the picture and renames it onto the target. RuntimeError if cairo reports an
  // error (naming the target and cairo's reason); the target is then untouched.
  void commit();

 private:
  std::unique_ptr<AtomicFile> file_;
  PictureFormat format_;
  double width_, height_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

struct Rgb {
  double r, g, b;
};

// Distinguishable line colours (Tableau 10), cycled by index.
Rgb palette_color(std::size_t index);
void set_color(cairo_t* cr, const Rgb& color, double alpha = 1.0);

enum class Align { kLeft, kCenter, kRight };
// Draws one line of text in DejaVu Sans of `size` with its baseline at y.
void draw_text(cairo_t* cr, double x, double y, std::string_view text, double size,
               Align align = Align::kLeft, bool bold = false);
double text_width(cairo_t* cr, std::string_view text, double size, bool bold = false);
// Splits `text` at spaces into lines no wider than `max_width` (a longer word stays whole).
std::vector<std::string> wrap_text(cairo_t* cr, std::string_view text, double size,
                                   double max_width);

// Tick values: multiples of a step of 1, 2 or 5 times a power of ten, about `target_count`
// of them, covering [lo, hi] (the first <= lo, the last >= hi). lo == hi gets a unit range.
std::vector<double> nice_ticks(double lo, double hi, int target_count);
// A tick label: the shortest of fixed notation that shows the step's precision.
std::string format_tick(double value, double step);

}  // namespace jl2p::viz
