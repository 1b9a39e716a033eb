// Walls beyond the box faces: [plane.NAME] (a plane anywhere) and
// [cylinder.NAME] (a column, a drum, an immersed tube). Each is a wall of
// its own, named NAME, with its material in [wall.NAME] like a face.
#pragma once
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "ovoid/params.hpp"
#include "sim/box.hpp"

namespace ovoid {

struct RawRunFile;

// Appends the file's planes and cylinders to box.walls, in the file's order;
// throws InputError for a zero normal or axis, or a NAME another wall has.
void shaped_walls(const RawRunFile& file, Box& box, std::map<std::string, ParamSpecs>& schema);

// [run] wall_loads: the walls named (or all), as indices into box.walls;
// throws InputError naming a NAME that is no wall, with the walls there are.
std::vector<std::size_t> load_walls(const RawRunFile& file, const std::string& names, const Box& box);

}  // namespace ovoid
