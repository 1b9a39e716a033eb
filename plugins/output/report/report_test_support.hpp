// Helpers of the report writer's tests: parse the page as XML and find
// elements in it, build particle stores and frames.
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "ovoid/writer.hpp"

namespace ovoid::output::testing {

using boost::property_tree::ptree;

// The page without its <!DOCTYPE html> line, parsed as XML (the writer emits
// XHTML-compatible HTML: a parse error is a malformed page).
inline ptree parse_page(const std::string& html) {
  const std::string doctype = "<!DOCTYPE html>\n";
  std::istringstream in(html.compare(0, doctype.size(), doctype) == 0 ? html.substr(doctype.size()) : html);
  ptree doc;
  boost::property_tree::read_xml(in, doc);
  return doc;
}

inline std::string attr(const ptree& e, const std::string& name) {
  return e.get<std::string>("<xmlattr>." + name, "");
}

// Every element below `root` (depth first) with its tag.
inline void each_element(const ptree& root, const std::function<void(const std::string&, const ptree&)>& f) {
  for (const auto& [tag, child] : root) {
    if (tag == "<xmlattr>" || tag == "<xmlcomment>") continue;
    f(tag, child);
    each_element(child, f);
  }
}

inline const ptree* find_id(const ptree& root, const std::string& id) {
  const ptree* found = nullptr;
  each_element(root, [&](const std::string&, const ptree& e) {
    if (!found && attr(e, "id") == id) found = &e;
  });
  return found;
}

inline std::vector<const ptree*> find_tag(const ptree& root, const std::string& tag) {
  std::vector<const ptree*> all;
  each_element(root, [&](const std::string& t, const ptree& e) {
    if (t == tag) all.push_back(&e);
  });
  return all;
}

inline std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

// Points of all polylines below an element.
inline std::size_t polyline_points(const ptree& root) {
  std::size_t n = 0;
  for (const ptree* e : find_tag(root, "polyline")) {
    std::istringstream pts(attr(*e, "points"));
    for (std::string p; pts >> p;) ++n;
  }
  return n;
}

// The monitors of a fluidized bed at frame k of a run (plausible values).
inline Figures bed_monitors(std::size_t k, std::size_t frames) {
  const double s = static_cast<double>(k) / static_cast<double>(frames);
  Figures m;
  m.set("particles", 3, "-");
  m.set("kinetic_energy", 1e-3 * std::exp(-8 * s) + 1e-7, "J");
  m.set("contacts", 400 * (1 - 0.5 * s), "-");
  m.set("wall_contacts", 60, "-");
  m.set("coordination_number", 5.2 * (1 - 0.5 * s), "-");
  m.set("bed_height", 0.05 + 0.02 * s, "m");
  m.set("porosity", 0.38 + 0.1 * s, "-");
  m.set("superficial_velocity", 1.5 * s, "m/s");
  m.set("pressure_drop", std::min(900.0, 1500 * s), "Pa");
  m.set("bed_weight_per_area", 900, "Pa");
  m.set("pressure_drop_per_weight", std::min(900.0, 1500 * s) / 900, "-");
  return m;
}

inline Frame frame_at(std::uint64_t step, double time, const ParticleStore* p, const Figures* m) {
  Frame f;
  f.step = step;
  f.time = time;
  f.particles = p;
  f.monitors = m;
  return f;
}

}  // namespace ovoid::output::testing
