#include "synth/output/report/bar_chart.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "synth/io/text_escape.hpp"
#include "synth/output/svg_format.hpp"

namespace vj {

std::string bar_chart_svg(const BarChart& c, int width_px) {
  const double label_w = 260, value_w = 90, bar_h = 16, gap = 6, top = 28, bottom = 28;
  const std::size_t n = c.labels.size();
  const double height = top + bottom + static_cast<double>(n) * (bar_h + gap);
  const double pw = width_px - label_w - value_w - 10;
  double vmax = 0.0;
  for (double v : c.values) vmax = std::max(vmax, v);
  if (!(vmax > 0.0)) vmax = 1.0;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_px << "\" height=\"" << svg_num(height) << "\" viewBox=\"0 0 "
    << width_px << " " << svg_num(height) << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"4\" y=\"16\" font-weight=\"bold\">" << markup_escape(c.title) << "</text>\n";
  for (std::size_t k = 0; k < n; ++k) {
    const double y = top + static_cast<double>(k) * (bar_h + gap);
    const double v = k < c.values.size() ? c.values[k] : 0.0;
    const double w = std::max(0.0, v / vmax * pw);
    s << "<text x=\"" << svg_num(label_w - 6) << "\" y=\"" << svg_num(y + bar_h - 4) << "\" text-anchor=\"end\">" << markup_escape(c.labels[k])
      << "</text>\n<rect x=\"" << svg_num(label_w) << "\" y=\"" << svg_num(y) << "\" width=\"" << svg_num(w) << "\" height=\"" << svg_num(bar_h)
      << "\" fill=\"#1f5fbf\"><title>" << markup_escape(c.labels[k]) << ": " << svg_num_short(v) << " " << markup_escape(c.unit)
      << "</title></rect>\n<text x=\"" << svg_num(label_w + w + 4) << "\" y=\"" << svg_num(y + bar_h - 4) << "\">" << svg_num_short(v) << " "
      << markup_escape(c.unit) << "</text>\n";
  }
  s << "<path d=\"M" << svg_num(label_w) << "," << svg_num(top - 4) << "v" << svg_num(height - top - bottom + 4) << "\" stroke=\"#888\"/>\n"
    << "<text x=\"" << svg_num(label_w) << "\" y=\"" << svg_num(height - 8) << "\">0</text>\n"
    << "<text x=\"" << svg_num(label_w + pw) << "\" y=\"" << svg_num(height - 8) << "\" text-anchor=\"end\">" << svg_num_short(vmax) << " "
    << markup_escape(c.unit) << "</text>\n</svg>\n";
  return s.str();
}

}  // namespace vj
