#include "synth/output/report/line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "synth/io/text_escape.hpp"
#include "synth/output/svg_format.hpp"

namespace vj {

std::string line_chart_svg(const LineChart& c, int width_px, int height_px) {
  const double left = 70, right = 20, top = 30, bottom = 60;
  const double pw = width_px - left - right, ph = height_px - top - bottom;
  double x0 = INFINITY, x1 = -INFINITY, y0 = 0.0, y1 = -INFINITY;
  for (const LineChart::Series& s : c.series)
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      x0 = std::min(x0, s.x[k]);
      x1 = std::max(x1, s.x[k]);
      y0 = std::min(y0, s.y[k]);
      y1 = std::max(y1, s.y[k]);
    }
  if (!(x1 > x0)) { x0 = std::isfinite(x0) ? x0 - 1.0 : 0.0; x1 = x0 + 2.0; }
  if (!(y1 > y0)) y1 = y0 + 1.0;
  const double ystep = nice_length((y1 - y0) / 5.0);
  y0 = std::floor(y0 / ystep) * ystep;
  y1 = std::ceil(y1 / ystep) * ystep;
  auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto py = [&](double y) { return top + (y1 - y) / (y1 - y0) * ph; };
  static const char* colours[] = {"#1f5fbf", "#c0392b", "#27ae60", "#8e44ad", "#d35400", "#16a085"};
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_px << "\" height=\"" << height_px << "\" viewBox=\"0 0 "
    << width_px << " " << height_px << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"4\" y=\"16\" font-weight=\"bold\">" << markup_escape(c.title) << "</text>\n";
  for (double y = y0; y <= y1 + 1e-9 * ystep; y += ystep)
    s << "<path d=\"M" << svg_num(left) << "," << svg_num(py(y)) << "h" << svg_num(pw) << "\" stroke=\""
      << (std::fabs(y) < 1e-9 * ystep ? "#888" : "#e3e3e3") << "\"/>\n<text x=\"" << svg_num(left - 6) << "\" y=\""
      << svg_num(py(y) + 4) << "\" text-anchor=\"end\">" << svg_num_short(y) << "</text>\n";
  const double xstep = nice_length((x1 - x0) / 5.0);
  for (double x = std::ceil(x0 / xstep) * xstep; x <= x1 + 1e-9 * xstep; x += xstep)
    s << "<path d=\"M" << svg_num(px(x)) << "," << svg_num(top) << "v" << svg_num(ph) << "\" stroke=\"#e3e3e3\"/>\n<text x=\""
      << svg_num(px(x)) << "\" y=\"" << svg_num(top + ph + 16) << "\" text-anchor=\"middle\">" << svg_num_short(x) << "</text>\n";
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const LineChart::Series& ser = c.series[k];
    std::string d;
    for (std::size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i) d += (d.empty() ? "M" : "L") + svg_num(px(ser.x[i])) + "," + svg_num(py(ser.y[i]));
    const char* col = colours[k % 6];
    if (!d.empty()) s << "<path d=\"" << d << "\" fill=\"none\" stroke=\"" << col << "\" stroke-width=\"1.6\"/>\n";
    s << "<text x=\"" << svg_num(left + 8 + 150.0 * static_cast<double>(k)) << "\" y=\"" << svg_num(height_px - 8.0) << "\" fill=\"" << col << "\">"
      << markup_escape(ser.name) << "</text>\n";
  }
  s << "<text x=\"" << svg_num(left + pw / 2) << "\" y=\"" << svg_num(top + ph + 34) << "\" text-anchor=\"middle\">" << markup_escape(c.x_label)
    << "</text>\n<text transform=\"translate(14," << svg_num(top + ph / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
    << markup_escape(c.y_label) << "</text>\n</svg>\n";
  return s.str();
}

}  // namespace vj
