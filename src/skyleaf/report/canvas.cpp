#include "skyleaf/report/canvas.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/error.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace skyleaf {
namespace {

// One family, no hinting, greyscale antialiasing: text measures and draws the same
// on every canvas and machine with the font, whatever the output size.
constexpr const char* kFontFamily = "DejaVu Sans";
constexpr double kCapHeightEm = 0.729;  // DejaVu Sans's capital height
constexpr double kDashGapFraction = 0.6;

void set_font(cairo_t* cr, double size_px, bool bold) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

void set_colour(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0); }

void set_stroke(cairo_t* cr, Rgb c, double line_px, double dash_px) {
  set_colour(cr, c);
  cairo_set_line_width(cr, line_px);
  if (dash_px > 0.0) {
    const double pattern[2] = {dash_px, kDashGapFraction * dash_px};
    cairo_set_dash(cr, pattern, 2, 0.0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
}

// A surface and a context that free themselves.
struct SurfaceRef {
  cairo_surface_t* s = nullptr;
  explicit SurfaceRef(cairo_surface_t* surface) : s(surface) {}
  ~SurfaceRef() { cairo_surface_destroy(s); }
  SurfaceRef(const SurfaceRef&) = delete;
  SurfaceRef& operator=(const SurfaceRef&) = delete;
};
struct ContextRef {
  cairo_t* c = nullptr;
  explicit ContextRef(cairo_surface_t* surface) : c(cairo_create(surface)) {}
  ~ContextRef() { cairo_destroy(c); }
  ContextRef(const ContextRef&) = delete;
  ContextRef& operator=(const ContextRef&) = delete;
};

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

RgbImage image_from_surface(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  const int w = cairo_image_surface_get_width(surface);
  const int h = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const bool alpha = cairo_image_surface_get_format(surface) == CAIRO_FORMAT_ARGB32;
  const unsigned char* data = cairo_image_surface_get_data(surface);
  RgbImage image = make_rgb_image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint32_t p = 0;  // native-endian 0xAARRGGBB
      std::memcpy(&p, data + static_cast<std::size_t>(y) * static_cast<std::size_t>(stride) + 4u * x, 4);
      const unsigned a = alpha ? p >> 24 : 255u;
      const auto channel = [&](int shift) {  // undo Cairo's premultiplied alpha
        const unsigned v = (p >> shift) & 0xffu;
        return static_cast<std::uint8_t>(a == 0 ? 0 : (v * 255u + a / 2) / a);
      };
      image.set(x, y, Rgb{channel(16), channel(8), channel(0)});
    }
  return image;
}

}  // namespace

// The recording of everything drawn, and the labels (for SVG's text layer).
struct Canvas::Impl {
  struct Label {
    Point anchor;
    Point offset;  // of the baseline's start from the anchor, along the turned text
    std::string text;
    TextStyle style;
  };
  int width = 0;
  int height = 0;
  cairo_surface_t* recording = nullptr;
  cairo_t* cr = nullptr;
  std::vector<Label> labels;

  ~Impl() {
    cairo_destroy(cr);
    cairo_surface_destroy(recording);
  }

  // Replays the drawing onto `target` (a page of the same size) and checks it. A
  // vector surface is finished (its stream complete); an image one stays readable.
  void replay(cairo_surface_t* target, const std::string& what) const {
    ContextRef out(target);
    cairo_set_source_surface(out.c, recording, 0.0, 0.0);
    cairo_paint(out.c);
    cairo_status_t status = cairo_status(out.c);
    if (status == CAIRO_STATUS_SUCCESS) {
      if (cairo_surface_get_type(target) == CAIRO_SURFACE_TYPE_IMAGE) cairo_surface_flush(target);
      else cairo_surface_finish(target);
      status = cairo_surface_status(target);
    }
    if (status != CAIRO_STATUS_SUCCESS)
      throw IoError("cannot draw " + what + ": " + cairo_status_to_string(status));
  }

  std::string svg_text_layer() const {
    std::ostringstream os;
    os.precision(6);
    os << "<g id=\"skyleaf-text\" fill-opacity=\"0\" font-family=\"" << kFontFamily << "\">\n";
    for (const Label& l : labels) {
      os << "<text transform=\"translate(" << l.anchor.x << " " << l.anchor.y << ")";
      if (l.style.angle_deg != 0.0) os << " rotate(" << -l.style.angle_deg << ")";
      os << "\" x=\"" << l.offset.x << "\" y=\"" << l.offset.y << "\" font-size=\"" << l.style.size_px << "\""
         << (l.style.bold ? " font-weight=\"bold\"" : "") << ">" << xml_escaped(l.text) << "</text>\n";
    }
    os << "</g>\n";
    return os.str();
  }
};

double text_width_px(const std::string& text, double size_px, bool bold) {
  SurfaceRef surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
  ContextRef cr(surface.s);
  set_font(cr.c, size_px, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr.c, text.c_str(), &e);
  return e.x_advance;
}

double cap_height_px(double size_px) { return kCapHeightEm * size_px; }

double fitting_title_px(const std::string& title, double size_px, double available_px) {
  const double width = text_width_px(title, size_px, true);
  return width <= available_px ? size_px : std::max(8.0, size_px * available_px / width);
}

Canvas::Canvas(int width_px, int height_px, Rgb background) : impl_(std::make_unique<Impl>()) {
  SKYLEAF_CHECK_MSG(width_px >= 1 && height_px >= 1 && width_px <= 16384 && height_px <= 16384,
                    "bad canvas size " << width_px << "x" << height_px);
  impl_->width = width_px;
  impl_->height = height_px;
  const cairo_rectangle_t page{0.0, 0.0, static_cast<double>(width_px), static_cast<double>(height_px)};
  impl_->recording = cairo_recording_surface_create(CAIRO_CONTENT_COLOR, &page);
  impl_->cr = cairo_create(impl_->recording);
  cairo_set_line_join(impl_->cr, CAIRO_LINE_JOIN_ROUND);
  fill_rect(0.0, 0.0, width_px, height_px, background);
}

Canvas::~Canvas() = default;
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;

int Canvas::width() const { return impl_->width; }
int Canvas::height() const { return impl_->height; }

void Canvas::fill_rect(double x, double y, double w, double h, Rgb colour) {
  if (!(w > 0.0 && h > 0.0)) return;
  cairo_rectangle(impl_->cr, x, y, w, h);
  set_colour(impl_->cr, colour);
  cairo_fill(impl_->cr);
}

void Canvas::stroke_rect(double x, double y, double w, double h, Rgb colour, double line_px) {
  cairo_rectangle(impl_->cr, x, y, w, h);
  set_stroke(impl_->cr, colour, line_px, 0.0);
  cairo_stroke(impl_->cr);
}

void Canvas::line(Point a, Point b, Rgb colour, double line_px, double dash_px) {
  polyline({a, b}, colour, line_px, dash_px);
}

void Canvas::polyline(const std::vector<Point>& points, Rgb colour, double line_px, double dash_px) {
  if (points.size() < 2) return;
  cairo_move_to(impl_->cr, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(impl_->cr, points[i].x, points[i].y);
  set_stroke(impl_->cr, colour, line_px, dash_px);
  cairo_stroke(impl_->cr);
}

void Canvas::fill_polygon(const std::vector<Point>& points, Rgb colour) {
  if (points.size() < 3) return;
  cairo_move_to(impl_->cr, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(impl_->cr, points[i].x, points[i].y);
  cairo_close_path(impl_->cr);
  set_colour(impl_->cr, colour);
  cairo_fill(impl_->cr);
}

void Canvas::fill_triangle(Point a, Point b, Point c, Rgb colour) {
  cairo_t* cr = impl_->cr;
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  cairo_move_to(cr, a.x, a.y);
  cairo_line_to(cr, b.x, b.y);
  cairo_line_to(cr, c.x, c.y);
  cairo_close_path(cr);
  set_colour(cr, colour);
  cairo_fill(cr);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
}

void Canvas::fill_circle(Point centre, double radius_px, Rgb colour) {
  cairo_new_sub_path(impl_->cr);
  cairo_arc(impl_->cr, centre.x, centre.y, radius_px, 0.0, 2.0 * M_PI);
  set_colour(impl_->cr, colour);
  cairo_fill(impl_->cr);
}

void Canvas::stroke_circle(Point centre, double radius_px, Rgb colour, double line_px, double dash_px) {
  cairo_new_sub_path(impl_->cr);
  cairo_arc(impl_->cr, centre.x, centre.y, radius_px, 0.0, 2.0 * M_PI);
  set_stroke(impl_->cr, colour, line_px, dash_px);
  cairo_stroke(impl_->cr);
}

void Canvas::text(Point anchor, const std::string& text, const TextStyle& style) {
  if (text.empty()) return;
  cairo_t* cr = impl_->cr;
  set_font(cr, style.size_px, style.bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  Point offset;
  if (style.halign == HAlign::kCentre) offset.x = -0.5 * e.x_advance;
  if (style.halign == HAlign::kRight) offset.x = -e.x_advance;
  if (style.valign == VAlign::kTop) offset.y = cap_height_px(style.size_px);
  if (style.valign == VAlign::kMiddle) offset.y = 0.5 * cap_height_px(style.size_px);
  cairo_save(cr);
  cairo_translate(cr, anchor.x, anchor.y);
  cairo_rotate(cr, -style.angle_deg * M_PI / 180.0);
  cairo_move_to(cr, offset.x, offset.y);
  set_colour(cr, style.colour);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
  cairo_restore(cr);
  impl_->labels.push_back({anchor, offset, text, style});
}

void Canvas::title(const std::string& title, double size_px, double top_px) {
  TextStyle style;
  style.size_px = size_px;
  style.bold = true;
  style.halign = HAlign::kCentre;
  text({width() / 2.0, top_px}, title, style);
}

void Canvas::image(const RgbImage& image, double x, double y) {
  if (image.width <= 0 || image.height <= 0) return;
  SurfaceRef pixels(cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height));
  cairo_surface_flush(pixels.s);
  unsigned char* data = cairo_image_surface_get_data(pixels.s);
  const int stride = cairo_image_surface_get_stride(pixels.s);
  for (int row = 0; row < image.height; ++row)
    for (int col = 0; col < image.width; ++col) {
      const Rgb c = image.get(col, row);
      const std::uint32_t p = (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b;
      std::memcpy(data + static_cast<std::size_t>(row) * static_cast<std::size_t>(stride) + 4u * col, &p, 4);
    }
  cairo_surface_mark_dirty(pixels.s);
  cairo_set_source_surface(impl_->cr, pixels.s, x, y);
  cairo_pattern_set_filter(cairo_get_source(impl_->cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(impl_->cr, x, y, image.width, image.height);
  cairo_fill(impl_->cr);
}

void Canvas::paste(const Canvas& other, double x, double y) {
  cairo_set_source_surface(impl_->cr, other.impl_->recording, x, y);
  cairo_rectangle(impl_->cr, x, y, other.width(), other.height());
  cairo_fill(impl_->cr);
  for (Impl::Label l : other.impl_->labels) {
    l.anchor.x += x;
    l.anchor.y += y;
    impl_->labels.push_back(l);
  }
}

RgbImage Canvas::to_image() const {
  SurfaceRef page(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width(), height()));
  impl_->replay(page.s, "a picture");
  return image_from_surface(page.s);
}

void Canvas::save(const std::string& path, PictureFormat format) const {
  const std::string what = std::string(picture_extension(format)) + " '" + path + "'";
  std::string bytes;
  const double w = width(), h = height();
  try {
    if (format == PictureFormat::kPng) {
      SurfaceRef page(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width(), height()));
      impl_->replay(page.s, what);
      const cairo_status_t status = cairo_surface_write_to_png_stream(page.s, append_to_string, &bytes);
      if (status != CAIRO_STATUS_SUCCESS) throw IoError(std::string("cannot encode: ") + cairo_status_to_string(status));
    } else if (format == PictureFormat::kSvg) {
      SurfaceRef page(cairo_svg_surface_create_for_stream(append_to_string, &bytes, w, h));
      impl_->replay(page.s, what);
      const std::size_t end = bytes.rfind("</svg>");
      if (end == std::string::npos) throw IoError("Cairo wrote no </svg>");
      bytes.insert(end, impl_->svg_text_layer());
    } else {
      SurfaceRef page(cairo_pdf_surface_create_for_stream(append_to_string, &bytes, w, h));
      // No creation date: the same drawing gives the same bytes.
      cairo_pdf_surface_set_metadata(page.s, CAIRO_PDF_METADATA_CREATOR, "skyleaf");
      cairo_pdf_surface_set_metadata(page.s, CAIRO_PDF_METADATA_CREATE_DATE, "");
      impl_->replay(page.s, what);
    }
  } catch (const IoError& e) {
    throw IoError("cannot write " + what + ": " + e.what());
  }
  write_text_atomically(path, bytes);
}

RgbImage read_png(const std::string& path) {
  SurfaceRef surface(cairo_image_surface_create_from_png(path.c_str()));
  const cairo_status_t status = cairo_surface_status(surface.s);
  if (status != CAIRO_STATUS_SUCCESS)
    throw InputError("cannot read PNG '" + path + "': " + cairo_status_to_string(status));
  const cairo_format_t format = cairo_image_surface_get_format(surface.s);
  if (format != CAIRO_FORMAT_RGB24 && format != CAIRO_FORMAT_ARGB32)
    throw InputError("PNG '" + path + "' decodes to a Cairo format other than RGB");
  return image_from_surface(surface.s);
}

}  // namespace skyleaf
