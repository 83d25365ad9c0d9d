#include "omni3d/sim/pov_export.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/limits.h"
#include "omni3d/sim/pov_geometry.h"
#include "omni3d/sim/texture.h"

namespace omni3d::sim {
namespace {

// The in-face axes (s, t) of a face whose normal is along `axis`, as the renderer uses them
// (tracer.cpp face_axes): on side faces t is vertical.
void face_axes(int axis, int* s_axis, int* t_axis) {
  *s_axis = axis == 0 ? 1 : 0;
  *t_axis = axis == 2 ? 1 : 2;
}

// One planar face of an object: the plane coordinate along `axis` and the face's extent along
// the two other axes (object frame). Surface coordinates s, t start at the face's low corner.
struct Face {
  int axis = 2;
  double plane = 0.0;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // extent along each object axis
};

std::vector<Face> object_faces(const Shape& shape) {
  if (const auto* quad = std::get_if<QuadObject>(&shape)) {
    return {Face{2, 0.0, Eigen::Vector3d(quad->size_x, quad->size_y, 0.0)}};
  }
  std::vector<Face> faces;
  if (const auto* box = std::get_if<BoxObject>(&shape)) {
    // Face k: normal along axis k / 2, on the negative (even k) or positive (odd k) side.
    for (int k = 0; k < 6; ++k) {
      faces.push_back(Face{k / 2, (k % 2 ? 0.5 : -0.5) * box->size[k / 2], box->size});
    }
  }
  return faces;
}

const Material* object_material(const Shape& shape) {
  if (const auto* quad = std::get_if<QuadObject>(&shape)) return &quad->material;
  if (const auto* box = std::get_if<BoxObject>(&shape)) return &box->material;
  if (const auto* mesh = std::get_if<MeshObject>(&shape)) return &mesh->material;
  return nullptr;
}

// Every string from a scene, a rig or a caller reaches the .pov through this (names in comments,
// file names in string literals): letters, digits, '_' and '-' only, so it can neither end a
// comment or a string nor start a directive.
std::string sanitized(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return out.empty() ? "object" : out;
}

// A caller's title in a comment: as sanitized(), but spaces, commas and dots stay.
std::string comment_safe(const std::string& text) {
  std::string out;
  for (char c : text) out += c == ' ' || c == ',' || c == '.' ? c : sanitized(std::string(1, c))[0];
  return out;
}

InputError object_error(const Scene& scene, size_t index, const std::string& key,
                        const std::string& message) {
  return InputError(scene.name, 0, "objects[" + std::to_string(index) + "]." + key,
                    "'" + scene.objects[index].name + "': " + message);
}

// A closed loop of a POV-Ray polygon: the four corners of [x0, x1] x [y0, y1] on the plane
// `axis` = plane, and the first again.
std::vector<Eigen::Vector3d> rectangle_loop(int axis, double plane, double x0, double x1, double y0,
                                            double y1) {
  int sa, ta;
  face_axes(axis, &sa, &ta);
  std::vector<Eigen::Vector3d> loop;
  const double xs[5] = {x0, x1, x1, x0, x0}, ys[5] = {y0, y0, y1, y1, y0};
  for (int i = 0; i < 5; ++i) {
    Eigen::Vector3d p;
    p[axis] = plane;
    p[sa] = xs[i];
    p[ta] = ys[i];
    loop.push_back(p);
  }
  return loop;
}

std::string polygon(const PovWriter& pov, const std::vector<Eigen::Vector3d>& points,
                    const std::string& texture, const Rigid3d& world_from_object) {
  std::ostringstream out;
  out << "polygon { " << points.size();
  for (size_t i = 0; i < points.size(); ++i) {
    out << (i % 5 == 0 ? ",\n    " : ", ") << pov.point(points[i]);
  }
  out << "\n  " << texture << "\n  no_image\n  " << pov.transform(world_from_object) << "\n}\n";
  return out.str();
}

}  // namespace

std::string PovExportOptions::invalid_reason() const {
  if (!(units_per_metre > 0)) return "units_per_metre must be > 0";
  if (!(texels_per_metre > 0 && texels_per_metre <= limits::kMaxTexelsPerMetre)) {
    std::ostringstream reason;
    reason << "texels_per_metre must be in (0, " << limits::kMaxTexelsPerMetre << "]";
    return reason.str();
  }
  if (max_texture_size < 2) return "max_texture_size must be >= 2";
  if (!(exposure > 0)) return "exposure must be > 0";
  if (samples_per_axis < 1 || samples_per_axis > 9) return "samples_per_axis must be in 1..9";
  return "";
}

double scene_extent(const Scene& scene) {
  double extent = 0.0;
  auto add = [&](const Rigid3d& world_from_object, const Eigen::Vector3d& p) {
    extent = std::max(extent, (world_from_object * p).norm());
  };
  for (const SceneObject& object : scene.objects) {
    if (const auto* mesh = std::get_if<MeshObject>(&object.shape)) {
      for (const auto& v : mesh->vertices) add(object.world_from_object, v.cast<double>());
      continue;
    }
    Eigen::Vector3d half = Eigen::Vector3d::Zero(), centre = Eigen::Vector3d::Zero();
    if (const auto* board = std::get_if<BoardObject>(&object.shape)) {
      const CheckerboardPattern& p = board->pattern;
      half = Eigen::Vector3d(0.5 * p.width(), 0.5 * p.height(), 0.0);
      centre = Eigen::Vector3d(0.5 * (p.inner_cols - 1) * p.square,
                               0.5 * (p.inner_rows - 1) * p.square, 0.0);
    } else {
      for (const Face& face : object_faces(object.shape)) half = half.cwiseMax(0.5 * face.size);
    }
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d sign(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
      add(object.world_from_object, centre + sign.cwiseProduct(half));
    }
  }
  return extent;
}

PovExporter::PovExporter(const Scene& scene, PovExportOptions options)
    : scene_(scene), options_(options) {
  if (std::string reason = options_.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("PovExportOptions: " + reason);
  }
  plan_textures();
  if (const std::int64_t texels = texture_texels(); texels > limits::kMaxPovTextureTexels) {
    std::ostringstream message;
    message << "the POV-Ray image maps of its " << textures_.size() << " textured faces at "
            << options_.texels_per_metre << " texels per metre hold " << texels
            << " texels, above the limit of " << limits::kMaxPovTextureTexels
            << "; give fewer texels per metre";
    throw InputError(scene_.name, 0, "texels_per_metre", message.str());
  }
}

std::int64_t PovExporter::texture_texels() const {
  std::int64_t texels = 0;
  for (const auto& [key, map] : textures_) texels += std::int64_t{map.width} * map.height;
  return texels;
}

void PovExporter::plan_textures() {
  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    const SceneObject& object = scene_.objects[i];
    const Material* material = object_material(object.shape);
    if (material == nullptr || std::holds_alternative<ConstantTexture>(material->texture)) {
      continue;
    }
    if (std::holds_alternative<MeshObject>(object.shape)) {
      throw object_error(scene_, i, "material.texture",
                         "a textured mesh cannot be exported to POV-Ray (its texture follows "
                         "each triangle's dominant axis; only constant textures are supported)");
    }
    const std::vector<Face> faces = object_faces(object.shape);
    for (size_t f = 0; f < faces.size(); ++f) {
      int sa, ta;
      face_axes(faces[f].axis, &sa, &ta);
      TextureMap map;
      map.extent_s = faces[f].size[sa];
      map.extent_t = faces[f].size[ta];
      auto texels = [&](double metres) {
        const double n = std::ceil(metres * options_.texels_per_metre);
        return static_cast<int>(std::clamp(n, 2.0, double(options_.max_texture_size)));
      };
      map.width = texels(map.extent_s);
      map.height = texels(map.extent_t);
      map.file = "tex_" + std::to_string(i) + "_" + sanitized(object.name) + "_" +
                 std::to_string(f) + ".png";
      textures_[{i, static_cast<int>(f)}] = map;
    }
  }
}

std::vector<std::string> PovExporter::write_textures(const std::filesystem::path& dir) const {
  std::vector<std::string> files;
  for (const auto& [key, map] : textures_) {
    const Material& material = *object_material(scene_.objects[key.first].shape);
    const TextureSampler sampler(material.texture);
    // POV-Ray puts the image's bottom row at y = 0 of the unit square: row r holds
    // t = (H - r - 0.5) / H * extent_t. Texel centres are sampled.
    cv::Mat image(map.height, map.width, CV_32F);
    for (int r = 0; r < map.height; ++r) {
      const double t = (map.height - r - 0.5) / map.height * map.extent_t;
      for (int c = 0; c < map.width; ++c) {
        const double s = (c + 0.5) / map.width * map.extent_s;
        image.at<float>(r, c) = static_cast<float>(material.albedo * sampler.reflectance(s, t));
      }
    }
    write_image(dir / map.file, image, ImageBits::k16);
    files.push_back(map.file);
  }
  return files;
}

std::string PovExporter::face_pigment(size_t object, int face, const Material& material) const {
  const PovWriter pov(options_.units_per_metre);
  const auto found = textures_.find({object, face});
  if (found == textures_.end()) {
    const double value = material.albedo * std::get<ConstantTexture>(material.texture).value;
    return "pigment { rgb " + pov.number(value) + " }";
  }
  const TextureMap& map = found->second;
  const Face f = object_faces(scene_.objects[object].shape)[face];
  int sa, ta;
  face_axes(f.axis, &sa, &ta);
  // Image space (x, y) in [0, 1]^2 -> object frame: local[sa] = x * extent_s - size[sa] / 2 and
  // local[ta] = y * extent_t - size[ta] / 2 (s, t start at the face's low corner); z along the
  // face normal (a planar map does not vary along it).
  Eigen::Matrix3d linear = Eigen::Matrix3d::Zero();
  linear(sa, 0) = map.extent_s;
  linear(ta, 1) = map.extent_t;
  linear(f.axis, 2) = 1.0;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  translation[sa] = -0.5 * f.size[sa];
  translation[ta] = -0.5 * f.size[ta];
  std::ostringstream out;
  out << "pigment { image_map { png \"" << map.file << "\" gamma 1.0 interpolate 2 }  // "
      << map.width << " x " << map.height << " texels over " << pov.number(map.extent_s) << " x "
      << pov.number(map.extent_t) << " m\n    " << pov.affine(linear, translation) << " }";
  return out.str();
}

std::string PovExporter::board_text(const SceneObject& object, const BoardObject& board) const {
  const PovWriter pov(options_.units_per_metre);
  const CheckerboardPattern& p = board.pattern;
  // Square (i, j), i in [-1, inner_cols - 1], spans [i, i + 1] x [j, j + 1] squares and is dark
  // when i + j is even (board_reflectance in texture.cpp).
  std::vector<Eigen::Vector3d> dark_loops;
  for (int j = -1; j < p.inner_rows; ++j) {
    for (int i = -1; i < p.inner_cols; ++i) {
      if ((i + j) % 2 != 0) continue;
      const auto loop = rectangle_loop(2, 0.0, i * p.square, (i + 1) * p.square, j * p.square,
                                       (j + 1) * p.square);
      dark_loops.insert(dark_loops.end(), loop.begin(), loop.end());
    }
  }
  std::vector<Eigen::Vector3d> light_loops =
      rectangle_loop(2, 0.0, -p.square - p.margin, p.inner_cols * p.square + p.margin,
                     -p.square - p.margin, p.inner_rows * p.square + p.margin);
  light_loops.insert(light_loops.end(), dark_loops.begin(), dark_loops.end());  // holes
  const std::string finish = " finish { Omni3d_Finish } }";
  return "// Board '" + sanitized(object.name) +
         "': light squares and margin (dark squares are holes).\n" +
         polygon(pov, light_loops, "texture { pigment { rgb " + pov.number(p.light) + " }" + finish,
                 object.world_from_object) +
         "// Board '" + sanitized(object.name) + "': dark squares.\n" +
         polygon(pov, dark_loops, "texture { pigment { rgb " + pov.number(p.dark) + " }" + finish,
                 object.world_from_object);
}

std::string PovExporter::object_text(size_t index) const {
  const PovWriter pov(options_.units_per_metre);
  const SceneObject& object = scene_.objects[index];
  if (const auto* board = std::get_if<BoardObject>(&object.shape))
    return board_text(object, *board);
  const Material& material = *object_material(object.shape);
  if (const auto* mesh = std::get_if<MeshObject>(&object.shape)) {
    std::ostringstream out;
    out << "// Mesh '" << sanitized(object.name) << "' (" << mesh->triangles.size()
        << " triangles).\n"
        << "mesh {\n";
    for (const auto& tri : mesh->triangles) {
      out << "  triangle { " << pov.point(mesh->vertices[tri[0]].cast<double>()) << ", "
          << pov.point(mesh->vertices[tri[1]].cast<double>()) << ", "
          << pov.point(mesh->vertices[tri[2]].cast<double>()) << " }\n";
    }
    out << "  texture { " << face_pigment(index, 0, material) << " finish { Omni3d_Finish } }\n"
        << "  no_image\n  " << pov.transform(object.world_from_object) << "\n}\n";
    return out.str();
  }
  std::string text = "// '" + sanitized(object.name) + "'.\n";
  const std::vector<Face> faces = object_faces(object.shape);
  for (size_t f = 0; f < faces.size(); ++f) {
    int sa, ta;
    face_axes(faces[f].axis, &sa, &ta);
    const double hs = 0.5 * faces[f].size[sa], ht = 0.5 * faces[f].size[ta];
    text += polygon(pov, rectangle_loop(faces[f].axis, faces[f].plane, -hs, hs, -ht, ht),
                    "texture { " + face_pigment(index, static_cast<int>(f), material) +
                        " finish { Omni3d_Finish } }",
                    object.world_from_object);
  }
  return text;
}

std::string PovExporter::lights_text(double extent) const {
  const PovWriter pov(options_.units_per_metre);
  std::ostringstream out;
  // Parallel lights: rays along `direction`, from a plane beyond everything in the scene.
  const double distance = 2.0 * extent + 10.0;
  for (const DirectionalLight& light : scene_.lighting.directional) {
    const Eigen::Vector3d d = light.direction.normalized();
    out << "light_source {\n  " << pov.point(-distance * d) << "\n  color rgb "
        << pov.number(light.intensity * options_.exposure) << "\n  parallel point_at "
        << pov.point(Eigen::Vector3d::Zero()) << (light.shadows ? "" : "\n  shadowless") << "\n}\n";
  }
  return out.str();
}

std::string PovExporter::sensor_scene(const DesignSensor& sensor, const Rigid3d& world_from_rig,
                                      const std::string& title) const {
  const SensorSpec& spec = sensor.spec;
  if (spec.lens) {
    // POV-Ray's fisheye and ultra_wide_angle cameras have their own fixed mappings, with no
    // xi, distortion or principal point: the export would not be the same sensor.
    throw InputError(sensor.name, 0, "lens",
                     std::string("a wide-angle lens (law ") + lens_law_name(spec.lens->law) +
                         ") cannot be exported: POV-Ray's cameras do not have its projection");
  }
  if (spec.camera.k1 != 0.0 || spec.camera.k2 != 0.0) {
    throw InputError(sensor.name, 0, "camera.k1",
                     "radial lens distortion (k1, k2) cannot be exported: POV-Ray's perspective "
                     "camera is an ideal pinhole");
  }
  const PovWriter pov(options_.units_per_metre);
  const Rigid3d world_from_sensor = world_from_rig * sensor.rig_from_sensor;
  const Rigid3d sensor_from_camera = spec.sensor_from_camera();
  const double e = options_.exposure;
  std::ostringstream out;
  out << "// omni3d POV-Ray export: " << comment_safe(title) << "\n"
      << "// Scene '" << sanitized(scene_.name) << "', sensor '" << sanitized(sensor.name)
      << "'. Units: " << pov.number(options_.units_per_metre)
      << " POV-Ray units per metre; world frame as in "
      << "omni3d (right-handed, z up; camera vectors given explicitly, nothing flipped).\n"
      << "// Render " << spec.camera.width << " x " << spec.camera.height
      << " (any n-times multiple samples omni3d's stratified sub-pixel grid); linear output.\n"
      << "#version 3.7;\n"
      << "global_settings { assumed_gamma 1.0 ambient_light rgb 1 max_trace_level 5 "
         "adc_bailout 0 }\n"
      << "background { rgb " << pov.number(scene_.background * e) << " }\n"
      << "#declare Omni3d_Finish = finish { ambient " << pov.number(scene_.lighting.ambient * e)
      << " emission 0 diffuse 1 brilliance 1 specular 0 phong 0 reflection 0 }\n\n"
      << pov.camera(pov_camera(spec.camera, world_from_sensor * sensor_from_camera)) << "\n"
      << pov.mirror(spec.mirror, world_from_sensor) << pov.blocker(spec.mirror, world_from_sensor);
  if (spec.camera_body_radius > 0) {
    out << pov.camera_body(sensor_from_camera.translation, spec.camera_body_radius,
                           spec.body_radiance * e, world_from_sensor);
  }
  out << "\n" << lights_text(scene_extent(scene_)) << "\n";
  for (size_t i = 0; i < scene_.objects.size(); ++i) out << object_text(i);
  return out.str();
}

std::string PovExporter::ini_file(const DesignSensor& sensor, const std::string& pov_name) const {
  const std::string stem = std::filesystem::path(pov_name).stem().string();
  std::ostringstream out;
  out << "; POV-Ray's own anti-aliasing: " << options_.samples_per_axis << " x "
      << options_.samples_per_axis
      << " rays plus the pixel centre's ray per pixel.\n"
         "; (omni3d compare-renderers instead renders n times larger without anti-aliasing and\n"
         "; box-filters: exactly omni3d's stratified n x n samples.)\n"
      << "Input_File_Name=" << pov_name << "\n"
      << "Output_File_Name=" << stem << ".exr\nOutput_File_Type=E\nOutput_Alpha=off\n"
      << "Width=" << sensor.spec.camera.width << "\nHeight=" << sensor.spec.camera.height << "\n"
      << "Antialias=on\nSampling_Method=1\nAntialias_Threshold=0.0\nAntialias_Depth="
      << options_.samples_per_axis << "\nJitter=off\n"
      << "File_Gamma=1.0\nDisplay=off\nPause_When_Done=off\n";
  return out.str();
}

}  // namespace omni3d::sim
