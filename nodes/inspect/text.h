#pragma once
// echo's shaping of a printed sample: one top-level field of it, or all its values on one line.
#include <string>

namespace rdh::nodes::inspect {

// The lines of one top-level field of a printed sample ("name: value", or "name:" and its "- "
// items); empty when it has no such field.
std::string FieldOf(const std::string& text, const std::string& field);

// A printed sample as `ros2 topic echo --csv` prints one: its values in order, nested ones
// flattened, comma-separated, no names, ending in a newline.
std::string CsvLine(const std::string& yaml);

}  // namespace rdh::nodes::inspect
