#include "tests/engine/eval/svg_test_support.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include "engine/eval/svg_figure.h"

namespace intentscope::eval::testing {
namespace {

std::string Decode(std::string s) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities)
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, std::string(from).size(), to);
  return s;
}

std::vector<double> Numbers(const std::string& s) {
  static const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  std::vector<double> out;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), number); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod(it->str()));
  return out;
}

Box Bounds(const std::vector<std::pair<double, double>>& points) {
  Box b{points[0].first, points[0].second, points[0].first, points[0].second};
  for (const auto& [x, y] : points) {
    b.x0 = std::min(b.x0, x);
    b.x1 = std::max(b.x1, x);
    b.y0 = std::min(b.y0, y);
    b.y1 = std::max(b.y1, y);
  }
  return b;
}

}  // namespace

std::optional<std::string> Element::Attr(const std::string& name) const {
  for (const auto& [k, v] : attrs)
    if (k == name) return v;
  return std::nullopt;
}

double Element::Number(const std::string& name, double fallback) const {
  const auto v = Attr(name);
  return v ? std::stod(*v) : fallback;
}

const Element* ParsedSvg::ById(const std::string& id) const {
  for (const Element& e : elements)
    if (e.Attr("id") == id) return &e;
  return nullptr;
}

std::vector<const Element*> ParsedSvg::Texts() const {
  std::vector<const Element*> out;
  for (const Element& e : elements)
    if (e.tag == "text") out.push_back(&e);
  return out;
}

ParsedSvg ParseSvg(const std::string& svg) {
  static const std::regex tag(R"(<([a-zA-Z]+)((\s+[\w:-]+="[^"]*")*)\s*(/?)>)");
  static const std::regex attr(R"(([\w:-]+)="([^"]*)\")");
  ParsedSvg out;
  bool root = true;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator(); ++it) {
    Element e;
    e.tag = (*it)[1].str();
    const std::string attrs = (*it)[2].str();
    for (auto a = std::sregex_iterator(attrs.begin(), attrs.end(), attr); a != std::sregex_iterator(); ++a)
      e.attrs.emplace_back((*a)[1].str(), Decode((*a)[2].str()));
    if (root) {
      root = false;
      out.width_in = std::stod(e.Attr("width").value_or("0"));
      out.height_in = std::stod(e.Attr("height").value_or("0"));
      const std::vector<double> box = Numbers(e.Attr("viewBox").value_or(""));
      if (box.size() == 4) {
        out.width = box[2];
        out.height = box[3];
      }
      continue;
    }
    if (e.tag == "text" || e.tag == "title") {
      const auto begin = static_cast<std::size_t>(it->position() + it->length());
      const std::size_t end = svg.find("</" + e.tag + ">", begin);
      e.text = Decode(svg.substr(begin, end - begin));
    }
    out.elements.push_back(std::move(e));
  }
  return out;
}

std::optional<Box> Extent(const Element& e) {
  if (e.tag == "rect") {
    const double x = e.Number("x"), y = e.Number("y");
    return Box{x, y, x + e.Number("width"), y + e.Number("height")};
  }
  if (e.tag == "line") return Bounds({{e.Number("x1"), e.Number("y1")}, {e.Number("x2"), e.Number("y2")}});
  if (e.tag == "circle") {
    const double cx = e.Number("cx"), cy = e.Number("cy"), r = e.Number("r");
    return Box{cx - r, cy - r, cx + r, cy + r};
  }
  if (e.tag == "path") {
    const std::vector<double> v = Numbers(e.Attr("d").value_or(""));
    std::vector<std::pair<double, double>> points;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) points.emplace_back(v[i], v[i + 1]);
    if (points.empty()) return std::nullopt;
    return Bounds(points);
  }
  if (e.tag != "text") return std::nullopt;
  const double size = e.Number("font-size", 12);
  const bool bold = e.Attr("font-weight") == "bold";
  const double w = TextWidth(e.text, size, bold);
  const std::string anchor = e.Attr("text-anchor").value_or("start");
  const double u0 = anchor == "middle" ? -w / 2 : anchor == "end" ? -w : 0;
  // Local box around (0, 0) on the baseline, then placed.
  double tx = e.Number("x"), ty = e.Number("y"), angle = 0;
  if (const auto transform = e.Attr("transform")) {
    const std::vector<double> t = Numbers(*transform);
    if (t.size() >= 2) {
      tx += t[0];
      ty += t[1];
    }
    if (t.size() >= 3) angle = t[2] * M_PI / 180;
  }
  std::vector<std::pair<double, double>> corners;
  for (const double u : {u0, u0 + w})
    for (const double v : {-0.93 * size, 0.24 * size})
      corners.emplace_back(tx + u * std::cos(angle) - v * std::sin(angle),
                           ty + u * std::sin(angle) + v * std::cos(angle));
  return Bounds(corners);
}

}  // namespace intentscope::eval::testing
