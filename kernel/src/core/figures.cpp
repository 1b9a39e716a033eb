#include "ovoid/plugin.hpp"

namespace ovoid {

void Figures::set(const std::string& name, double value, const std::string& unit) {
  for (auto& f : items_)
    if (f.name == name) { f.value = value; if (!unit.empty()) f.unit = unit; return; }
  items_.push_back({name, unit, value});
}

const Figure* Figures::find(const std::string& name) const {
  for (const auto& f : items_)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace ovoid
