// Test helper of the writer plugins: builds a writer class directly from its
// own declaration (defaults filled in), without the plugin loader, so a
// writer's logic is tested apart from loading.
#pragma once
#include <map>
#include <memory>
#include <string>

#include "ovoid/params.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid::output::testing {

template <class WriterClass>
std::unique_ptr<WriterClass> make_writer(const std::map<std::string, std::string>& values,
                                         const PluginContext& ctx) {
  ParamSpecs specs;
  WriterClass::declare(specs);
  return std::make_unique<WriterClass>(ParamSet("output.test", specs, values), ctx);
}

inline PluginContext context_in(const std::string& folder) {
  PluginContext ctx;
  ctx.output_dir = folder;
  return ctx;
}

}  // namespace ovoid::output::testing
