// Walls beyond the box faces: [plane.NAME] (a plane anywhere) and
// [cylinder.NAME] (a column, a drum, an immersed tube). Each is a wall of
// its own, named NAME, with its material in [wall.NAME] like a face.
#pragma once
#include <map>
#include <string>

#include "ovoid/params.hpp"
#include "sim/box.hpp"

namespace ovoid {

struct RawRunFile;

// Appends the file's planes and cylinders to box.walls, in the file's order;
// throws InputError for a zero normal or axis, or a NAME another wall has.
void shaped_walls(const RawRunFile& file, Box& box, std::map<std::string, ParamSpecs>& schema);

}  // namespace ovoid
