// SVG log-log plot of relMSE against render time, one polyline per strategy (no plotting
// library: the axes are decades, the lines straight segments between measured points).
#include "app/bench/bench_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace lancer::app {
namespace {

constexpr double width = 720, height = 420, left = 70, right = 280, top = 30, bottom = 50;
const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

std::string decade_label(int k) {
  if (k >= 0 && k <= 3) return fmt::format("{}", int(std::pow(10.0, k)));
  if (k < 0 && k >= -3) return fmt::format("{:.{}f}", std::pow(10.0, k), -k);
  return fmt::format("1e{}", k);
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

}  // namespace

std::string bench_svg(const SceneBench& scene, double target) {
  double x_lo = 1e300, x_hi = 0, y_lo = target, y_hi = target;
  for (const BenchRow& r : scene.rows) {
    if (r.seconds.median <= 0.0 || r.relmse <= 0.0) continue;
    x_lo = std::min(x_lo, r.seconds.median), x_hi = std::max(x_hi, r.seconds.median);
    y_lo = std::min(y_lo, r.relmse), y_hi = std::max(y_hi, r.relmse);
  }
  if (x_hi <= 0.0) x_lo = 0.1, x_hi = 1.0;
  const int dx0 = int(std::floor(std::log10(x_lo))), dx1 = std::max(dx0 + 1, int(std::ceil(std::log10(x_hi))));
  const int dy0 = int(std::floor(std::log10(y_lo))), dy1 = std::max(dy0 + 1, int(std::ceil(std::log10(y_hi))));
  const double pw = width - left - right, ph = height - top - bottom;
  auto px = [&](double t) { return left + (std::log10(t) - dx0) / double(dx1 - dx0) * pw; };
  auto py = [&](double e) { return top + (dy1 - std::log10(e)) / double(dy1 - dy0) * ph; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" font-family=\"sans-serif\" "
      "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      width, height, width, height);
  svg += fmt::format("<text x=\"{}\" y=\"18\" font-size=\"14\">{}: relMSE against render time ({}×{})</text>\n", left,
                     escape(scene.name), scene.width, scene.height);
  for (int k = dx0; k <= dx1; ++k) {
    const double x = left + double(k - dx0) / double(dx1 - dx0) * pw;
    svg += fmt::format("<line x1=\"{:.1f}\" y1=\"{}\" x2=\"{:.1f}\" y2=\"{}\" stroke=\"#ddd\"/>\n", x, top, x, top + ph);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", x, top + ph + 16, decade_label(k));
  }
  for (int k = dy0; k <= dy1; ++k) {
    const double y = top + double(dy1 - k) / double(dy1 - dy0) * ph;
    svg += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"#ddd\"/>\n", left, y, left + pw, y);
    svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", left - 6, y + 4, decade_label(k));
  }
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", left, top, pw, ph);
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">render time (s, median of repeats)</text>\n",
                     left + pw / 2, height - 10);
  svg += fmt::format("<text x=\"16\" y=\"{}\" transform=\"rotate(-90 16 {})\" text-anchor=\"middle\">relMSE</text>\n",
                     top + ph / 2, top + ph / 2);
  const double ty = py(target);
  svg += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"#888\" stroke-dasharray=\"5,4\"/>\n", left, ty,
                     left + pw, ty);
  svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" fill=\"#666\">target {:.3g}</text>\n", left + 4, ty - 4, target);

  // one polyline per strategy, in the order rows first name it
  std::vector<std::string> labels;
  for (const BenchRow& r : scene.rows)
    if (std::find(labels.begin(), labels.end(), r.strategy.label()) == labels.end()) labels.push_back(r.strategy.label());
  for (size_t i = 0; i < labels.size(); ++i) {
    const char* colour = colours[i % std::size(colours)];
    std::vector<std::pair<double, double>> pts;
    for (const BenchRow& r : scene.rows)
      if (r.strategy.label() == labels[i] && r.seconds.median > 0.0 && r.relmse > 0.0) pts.push_back({r.seconds.median, r.relmse});
    std::sort(pts.begin(), pts.end());
    std::string path;
    for (const auto& [t, e] : pts) path += fmt::format("{:.1f},{:.1f} ", px(t), py(e));
    svg += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", path, colour);
    for (const auto& [t, e] : pts) svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"/>\n", px(t), py(e), colour);
    const double ly = top + 10 + 18 * double(i);
    svg += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"2\"/>\n", left + pw + 10,
                       ly, left + pw + 30, ly, colour);
    svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\">{}</text>\n", left + pw + 35, ly + 4, escape(labels[i]));
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace lancer::app
