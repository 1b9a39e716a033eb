// The plugin objects a scene was built with: the models of a step and the
// writers with their intervals. They die before the registry that made them.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ovoid/contact.hpp"
#include "ovoid/drag.hpp"
#include "ovoid/fluid.hpp"
#include "ovoid/writer.hpp"

namespace ovoid {

struct WriterSlot {
  std::string label, name;
  std::uint64_t interval = 1000;
  std::unique_ptr<Writer> writer;
  // The writer's save_state from before it got the frame of step state_step:
  // what a checkpoint of that step holds (writer.hpp).
  std::string state_before_frame;
  std::optional<std::uint64_t> state_step;
};

struct ScenePlugins {
  std::unique_ptr<ContactModel> contact;  // null: a scene without particles
  std::unique_ptr<FluidSolver> fluid;
  std::unique_ptr<DragLaw> drag;          // scenes with gas only
  std::vector<WriterSlot> writers;
};

}  // namespace ovoid
