// Contact materials in the run file: the contact model declares its keys
// (MaterialKeys); [type.NAME] takes its type keys, [walls] (every wall) and
// [wall.FACE] (one box face, over [walls]) its wall keys. A wall key the run
// file does not give takes the touching particle's value, so by default a
// wall has the material of the particle it touches.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "ovoid/contact.hpp"
#include "ovoid/params.hpp"
#include "runfile/runfile.hpp"
#include "sim/box.hpp"

namespace ovoid::materials {

ParamSpecs type_keys(const MaterialKeys& keys);  // with their defaults
ParamSpecs wall_keys(const MaterialKeys& keys);  // without defaults

// The model's part of a validated [type.NAME] section.
ParamSet model_part(const ParamSet& type_section, const MaterialKeys& keys);

// One WallMaterial per wall of the box, from [walls] and [wall.FACE]; their
// specs go into schema (for the strict pass). `model` names the contact model
// for messages (empty: the scene has none, and wall sections are an error).
std::vector<WallMaterial> read_walls(const RawRunFile& file, const MaterialKeys& keys, const std::string& model,
                                     const std::vector<Wall>& walls, std::map<std::string, ParamSpecs>& schema);

// Hands the materials to the model; a combination it refuses becomes an
// InputError naming the run file.
void apply(const RawRunFile& file, ContactModel& model, const ContactMaterials& materials);

}  // namespace ovoid::materials
