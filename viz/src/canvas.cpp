#include "canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <ostream>

#include "jl2p/util/error.hpp"
#include "jl2p/viz/file_names.hpp"

namespace jl2p::viz {
namespace {

// cairo's stream callback: `closure` is the AtomicFile's std::ostream.
cairo_status_t write_to_ostream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
  return out->good() ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void check_status(cairo_status_t status, const std::filesystem::path& target) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw RuntimeError(target.string(),
                       std::string("drawing failed: ") + cairo_status_to_string(status));
  }
}

// cairo and fontconfig keep their font caches for the life of the process. Releasing them at
// exit (once, after every Canvas is gone) lets leak checkers, such as the sanitizer build, see
// a clean exit.
void release_font_caches_at_exit() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::atexit([] {
      cairo_debug_reset_static_data();
      FcFini();
    });
  });
}

}  // namespace

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

PictureFormat picture_format(const std::filesystem::path& out) {
  const std::string ext = lower_extension(out);
  if (ext == ".png") return PictureFormat::kPng;
  if (ext == ".svg") return PictureFormat::kSvg;
  if (ext == ".pdf") return PictureFormat::kPdf;
  throw InputError(out.string(), "unknown picture type '" + ext + "'; use .png, .svg or .pdf");
}

void check_picture_file_name(const std::filesystem::path& out) {
  picture_format(out);
}

Canvas::Canvas(const std::filesystem::path& out, double width, double height, Overwrite overwrite)
    : format_(picture_format(out)), width_(width), height_(height) {
  file_ = std::make_unique<AtomicFile>(out, overwrite);
  std::ostream* stream = &file_->stream();
  switch (format_) {
    case PictureFormat::kPng:
      surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(width)),
                                            static_cast<int>(std::ceil(height)));
      break;
    case PictureFormat::kSvg:
      surface_ = cairo_svg_surface_create_for_stream(write_to_ostream, stream, width, height);
      break;
    case PictureFormat::kPdf:
      surface_ = cairo_pdf_surface_create_for_stream(write_to_ostream, stream, width, height);
      break;
  }
  check_status(cairo_surface_status(surface_), out);
  cr_ = cairo_create(surface_);
  check_status(cairo_status(cr_), out);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

Canvas::~Canvas() {
  if (cr_ != nullptr) cairo_destroy(cr_);
  if (surface_ != nullptr) cairo_surface_destroy(surface_);
}

void Canvas::commit() {
  const std::filesystem::path& target = file_->target();
  check_status(cairo_status(cr_), target);
  if (format_ == PictureFormat::kPng) {
    cairo_surface_flush(surface_);
    check_status(cairo_surface_write_to_png_stream(surface_, write_to_ostream, &file_->stream()),
                 target);
  } else {
    cairo_surface_finish(surface_);  // the vector back ends write the rest of the file now
    check_status(cairo_surface_status(surface_), target);
  }
  file_->commit();
}

Rgb palette_color(std::size_t index) {
  static constexpr std::array<Rgb, 10> kTableau10 = {{{0.122, 0.467, 0.706},
                                                      {1.000, 0.498, 0.055},
                                                      {0.173, 0.627, 0.173},
                                                      {0.839, 0.153, 0.157},
                                                      {0.580, 0.404, 0.741},
                                                      {0.549, 0.337, 0.294},
                                                      {0.890, 0.467, 0.761},
                                                      {0.498, 0.498, 0.498},
                                                      {0.737, 0.741, 0.133},
                                                      {0.090, 0.745, 0.812}}};
  return kTableau10[index % kTableau10.size()];
}

void set_color(cairo_t* cr, const Rgb& color, double alpha) {
  cairo_set_source_rgba(cr, color.r, color.g, color.b, alpha);
}

namespace {
void select_font(cairo_t* cr, double size, bool bold) {
  release_font_caches_at_exit();
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}
}  // namespace

double text_width(cairo_t* cr, std::string_view text, double size, bool bold) {
  select_font(cr, size, bold);
  const std::string s(text);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, s.c_str(), &extents);
  return extents.x_advance;
}

void draw_text(cairo_t* cr, double x, double y, std::string_view text, double size, Align align,
               bool bold) {
  const double width = text_width(cr, text, size, bold);
  const double left = align == Align::kLeft     ? x
                      : align == Align::kCenter ? x - width / 2
                                                : x - width;
  const std::string s(text);
  cairo_move_to(cr, left, y);
  cairo_show_text(cr, s.c_str());
}

std::vector<std::string> wrap_text(cairo_t* cr, std::string_view text, double size,
                                   double max_width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string word(text.substr(start, end - start));
    start = end + 1;
    if (word.empty()) continue;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(cr, candidate, size) > max_width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<double> nice_ticks(double lo, double hi, int target_count) {
  if (!(hi > lo)) {  // a flat range: half a unit either side, or a relative margin far from 0
    const double pad = std::max(0.5, std::abs(lo) * 1e-3);
    lo -= pad;
    hi += pad;
  }
  const double raw_step = (hi - lo) / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw_step)));
  double step = magnitude;
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    step = factor * magnitude;
    if (step >= raw_step) break;
  }
  const double first = std::floor(lo / step + 1e-9);
  const double last = std::ceil(hi / step - 1e-9);
  // Ranges beyond double's reach (1e300, or a span below the values' rounding) get their two
  // ends as ticks instead of a runaway loop.
  constexpr double kMaxTicks = 1000;
  if (!std::isfinite(step) || !(step > 0) || !std::isfinite(first) || !std::isfinite(last) ||
      !(last - first < kMaxTicks))
    return {lo, hi};
  std::vector<double> ticks;
  for (double k = first; k <= last + 0.5; k += 1.0) ticks.push_back(k * step);
  return ticks;
}

std::string format_tick(double value, double step) {
  if (!(step > 0) || !std::isfinite(step) || !std::isfinite(value)) {  // the two-end fallback
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return buffer;
  }
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(value) < step * 1e-6) value = 0.0;  // no "-0"
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace jl2p::viz
