#include "report/param_space_figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <cairo.h>

#include "core/error.h"
#include "core/file_io.h"

namespace kw {
namespace {

struct Rgb {
  double r, g, b;
};

// A perceptually ordered scale (five stops of matplotlib's viridis, interpolated): dark is low E
Rgb colour_of(double E, double top) {
  static const std::array<Rgb, 5> stops = {{{0.267, 0.005, 0.329},
                                            {0.229, 0.322, 0.546},
                                            {0.128, 0.567, 0.551},
                                            {0.369, 0.789, 0.383},
                                            {0.993, 0.906, 0.144}}};
  const double t = std::clamp(E / top, 0.0, 1.0) * (stops.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), stops.size() - 2);
  const double f = t - i;
  return {stops[i].r + f * (stops[i + 1].r - stops[i].r),
          stops[i].g + f * (stops[i + 1].g - stops[i].g),
          stops[i].b + f * (stops[i + 1].b - stops[i].b)};
}

void set(cairo_t* cr, const Rgb& c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align = 0.0,
          bool bold = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
  cairo_new_path(cr);  // show_text leaves a current point that the next shape would join
}

// "×0.8", "×0.8²", … for stage s
std::string scale_label(int stage) {
  static const char* superscript[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string label = "×0.8";
  if (stage > 1) {
    const std::string digits = std::to_string(stage);
    for (char d : digits) label += superscript[d - '0'];
  }
  return label;
}

std::string fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// One panel's mapping from (P_z, P_y) to pixels.
struct Panel {
  double left, top, size;
  double z0, z1, y0, y1;  // the axes' ranges, padded
  double px(double z) const { return left + (z - z0) / (z1 - z0) * size; }
  double py(double y) const { return top + (y1 - y) / (y1 - y0) * size; }  // P_y = 0 at the top
};

void draw_axes(cairo_t* cr, const Panel& p, const GridDefinition& grid, const std::string& title) {
  cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
  cairo_rectangle(cr, p.left, p.top, p.size, p.size);
  cairo_fill(cr);
  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
  for (double z : grid.z) {
    cairo_move_to(cr, p.px(z), p.top);
    cairo_line_to(cr, p.px(z), p.top + p.size);
  }
  for (double y : grid.y) {
    cairo_move_to(cr, p.left, p.py(y));
    cairo_line_to(cr, p.left + p.size, p.py(y));
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_rectangle(cr, p.left, p.top, p.size, p.size);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, p.left + p.size / 2, p.top - 12, title, 16, 0.5, true);
  for (double z : grid.z) text(cr, p.px(z), p.top + p.size + 18, fixed(z, 1), 12, 0.5);
  for (double y : grid.y) text(cr, p.left - 6, p.py(y) + 4, fixed(y, 1), 12, 1.0);
  text(cr, p.left + p.size / 2, p.top + p.size + 38, "P_z (m): lean, + is forward", 13, 0.5);
  cairo_save(cr);
  cairo_move_to(cr, 0, 0);
  cairo_translate(cr, p.left - 40, p.top + p.size / 2);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, "P_y (m): pelvis height", 13, 0.5);
  cairo_restore(cr);
}

void disc(cairo_t* cr, double x, double y, double r, const Rgb& fill) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0, 2 * M_PI);
  set(cr, fill);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 1.2);
  cairo_stroke(cr);
}

void draw_point(cairo_t* cr, const Panel& p, const TablePoint& point, const ParamSpaceFigure& f) {
  const double x = p.px(point.requested_P.z), y = p.py(point.requested_P.y);
  if (!point.success) {  // every stage failed
    cairo_set_source_rgb(cr, 0.75, 0.1, 0.1);
    cairo_set_line_width(cr, 3.0);
    cairo_move_to(cr, x - 10, y - 10), cairo_line_to(cr, x + 10, y + 10);
    cairo_move_to(cr, x + 10, y - 10), cairo_line_to(cr, x - 10, y + 10);
    cairo_stroke(cr);
    return;
  }
  const Rgb c = colour_of(point.E, f.failure_E);
  double ex = x, ey = y;
  if (point.stage > 0) {  // a ring at the requested P, joined to the effective P it succeeded at
    ex = p.px(point.effective_P.z), ey = p.py(point.effective_P.y);
    cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, x, y), cairo_line_to(cr, ex, ey);
    cairo_stroke(cr);
    cairo_new_sub_path(cr);
    cairo_arc(cr, x, y, 13, 0, 2 * M_PI);
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
    disc(cr, ex, ey, 8, c);
    // the stage above the ring on the side away from P_z = 0: the dot moves toward P = 0 (up,
    // and sideways toward the middle column), so that corner stays free
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    const bool right = point.requested_P.z > 0;
    text(cr, right ? x + 11 : x - 11, y - 11, scale_label(point.stage), 10.5, right ? 0.0 : 1.0);
  } else {
    disc(cr, x, y, 13, c);
  }
  // E below the grid point (its ring), not the dot: the dots of neighbouring points can lie
  // close together, the grid points never do
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, x, y + 27, fixed(point.E, 0), 11, 0.5);
}

void draw_pending(cairo_t* cr, const Panel& p, const ModulationParams& P) {
  const double x = p.px(P.z), y = p.py(P.y);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  const double dash[] = {3.0, 3.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.2);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 13, 0, 2 * M_PI);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 2.5, 0, 2 * M_PI);
  cairo_fill(cr);
}

void draw_colour_bar(cairo_t* cr, double left, double top, double height,
                     const ParamSpaceFigure& f) {
  const double w = 18;
  for (int i = 0; i < static_cast<int>(height); ++i) {
    set(cr, colour_of(f.failure_E * (1.0 - i / height), f.failure_E));
    cairo_rectangle(cr, left, top + i, w, 1.2);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, w, height);
  cairo_stroke(cr);
  const auto tick = [&](double E, const std::string& label) {
    const double y = top + (1.0 - E / f.failure_E) * height;
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, left + w, y), cairo_line_to(cr, left + w + 5, y);
    cairo_stroke(cr);
    text(cr, left + w + 8, y + 4, label, 12);
  };
  tick(0, "0");
  tick(1000, "1000");
  tick(f.success_E, fixed(f.success_E, 0) + " stop");
  tick(f.failure_E, fixed(f.failure_E, 0) + " fail");
  text(cr, left - 4, top - 12, "E (eq. 6)", 13, 0.0, true);
}

void draw_legend(cairo_t* cr, double left, double y) {
  const Rgb mid = colour_of(1000, 3000);
  disc(cr, left, y - 4, 8, mid);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, left + 14, y, "succeeded at the requested P", 13);
  const double x2 = left + 250;
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  cairo_set_line_width(cr, 2.0);
  cairo_new_path(cr);
  cairo_arc(cr, x2, y - 4, 9, 0, 2 * M_PI);
  cairo_stroke(cr);
  disc(cr, x2 + 24, y - 4, 6, mid);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, x2 + 36, y, "failed there, succeeded at P·0.8ˢ (the dot; its P_x is scaled too)", 13);
  const double x3 = left + 790;
  cairo_set_source_rgb(cr, 0.75, 0.1, 0.1);
  cairo_set_line_width(cr, 3.0);
  cairo_move_to(cr, x3 - 7, y - 11), cairo_line_to(cr, x3 + 7, y + 3);
  cairo_move_to(cr, x3 + 7, y - 11), cairo_line_to(cr, x3 - 7, y + 3);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, x3 + 14, y, "never succeeded", 13);
  draw_pending(cr, Panel{x3 + 150 - 0.5, y - 4 - 0.5, 1, 0, 1, 0, 1}, {0.0, 0.5, 0.5});
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, x3 + 170, y, "not optimised yet", 13);
}

}  // namespace

void write_param_space_png(const ParamTable& table, const ParamSpaceFigure& f,
                           const std::string& path) {
  const GridDefinition& grid = table.grid;
  if (grid.x.empty() || grid.y.empty() || grid.z.empty())
    throw InputError(path, 0, "the table's grid has an empty axis");
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, f.width, f.height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()),
                                                             cairo_destroy);
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  text(cr, 24, 32, f.title, 18, 0.0, true);

  std::map<int, const TablePoint*> done;
  for (const TablePoint& p : table.points) done[p.grid_index] = &p;

  // panels share one scale, padded by half a grid step so the markers clear the frame
  const auto pad = [](const std::vector<double>& v) {
    const double step = v.size() > 1 ? (v.back() - v.front()) / (v.size() - 1) : 0.1;
    return std::pair{v.front() - 0.5 * step, v.back() + 0.5 * step};
  };
  const auto [z0, z1] = pad(grid.z);
  const auto [y0, y1] = pad(grid.y);
  const int n = static_cast<int>(grid.x.size());
  const double bar_space = 150, margin = 70, gap = 75;
  const double size =
      std::min((f.width - bar_space - margin - gap * (n - 1)) / n, f.height - 170.0);
  for (int ix = 0; ix < n; ++ix) {
    const Panel panel{margin + ix * (size + gap), 80, size, z0, z1, y0, y1};
    draw_axes(cr, panel, grid, "P_x = " + fixed(grid.x[ix], 2) + " m (lean sideways)");
    for (int index = 0; index < grid.size(); ++index) {
      const ModulationParams P = grid.point(index);
      if (std::abs(P.x - grid.x[ix]) > 1e-12) continue;
      const auto it = done.find(index);
      if (it == done.end())
        draw_pending(cr, panel, P);
      else
        draw_point(cr, panel, *it->second, f);
    }
  }
  draw_colour_bar(cr, f.width - bar_space + 20, 80, size, f);
  draw_legend(cr, margin, f.height - 22);

  cairo_surface_flush(surface.get());
  // encoded in memory, then written atomically like every other output
  std::string png;
  const cairo_status_t status = cairo_surface_write_to_png_stream(
      surface.get(),
      [](void* out, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(out)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  if (status != CAIRO_STATUS_SUCCESS)
    throw InputError(path, 0,
                     std::string("cannot encode the PNG: ") + cairo_status_to_string(status));
  create_parent_folder(path);
  write_file_atomic(path, png);
}

}  // namespace kw
