#include "obj_loader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"

namespace omni3d::sim {

namespace {

long parse_index(const std::string& token, long vertex_count, const std::string& file, int line) {
  const std::string first = token.substr(0, token.find('/'));
  long index = 0;
  try {
    index = std::stol(first);
  } catch (const std::exception&) {
    throw InputError(file, line, "f", "bad vertex index '" + token + "'");
  }
  const long resolved = index < 0 ? vertex_count + index : index - 1;
  if (index == 0 || resolved < 0 || resolved >= vertex_count) {
    throw InputError(file, line, "f", "vertex index out of range: " + token);
  }
  return resolved;
}

}  // namespace

void load_obj(const std::filesystem::path& file, double scale,
              std::vector<Eigen::Vector3f>* vertices,
              std::vector<Eigen::Matrix<unsigned, 3, 1>>* triangles) {
  check_input_file(file, limits::kMaxTextFileBytes);
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, "", "cannot open OBJ file");
  std::string text;
  int line_number = 0;
  while (std::getline(in, text)) {
    ++line_number;
    std::istringstream line(text);
    std::string tag;
    if (!(line >> tag)) continue;
    if (tag == "v") {
      double x, y, z;
      if (!(line >> x >> y >> z)) throw InputError(file.string(), line_number, "v", "bad vertex");
      const double largest = std::max({std::abs(x), std::abs(y), std::abs(z)}) * scale;
      if (!(largest <= limits::kMaxCoordinateMetres)) {
        std::ostringstream message;
        message << "a coordinate of " << largest << " m (scale " << scale
                << "), above the limit of " << limits::kMaxCoordinateMetres << " m";
        throw InputError(file.string(), line_number, "v", message.str());
      }
      vertices->emplace_back(Eigen::Vector3d(x, y, z).cast<float>() * static_cast<float>(scale));
    } else if (tag == "f") {
      std::vector<long> polygon;
      std::string token;
      const long count = static_cast<long>(vertices->size());
      while (line >> token)
        polygon.push_back(parse_index(token, count, file.string(), line_number));
      if (polygon.size() < 3)
        throw InputError(file.string(), line_number, "f", "fewer than 3 vertices");
      for (size_t i = 1; i + 1 < polygon.size(); ++i) {
        triangles->emplace_back(static_cast<unsigned>(polygon[0]),
                                static_cast<unsigned>(polygon[i]),
                                static_cast<unsigned>(polygon[i + 1]));
      }
    }
  }
  if (triangles->empty()) throw InputError(file.string(), 0, "", "OBJ file has no faces");
}

}  // namespace omni3d::sim
