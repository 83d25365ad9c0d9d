#pragma once
// The scene data model of the renderer: plain structs, no behaviour beyond small helpers, so that
// every consumer (the Embree renderer, the POV-Ray exporter, truth writers) reads the same thing.
//
// Units are metres and radians. Every object has a pose `world_from_object`; its geometry is
// described in its own frame. Textures are grey reflectances in [0, 1] (the renderer is
// monochrome, like the paper's cameras) indexed by surface coordinates (s, t) in metres.
//
//   Scene scene = load_scene("scenes/calib_board.yaml");   // scene_io.h
//   for (const SceneObject& object : scene.objects) {
//     if (const auto* board = std::get_if<BoardObject>(&object.shape)) { ... }
//   }
//
// The YAML form of every struct is documented in sim/README.md.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/model/rigid3.h"

namespace omni3d::sim {

// ---------------------------------------------------------------------------------------------
// Textures. Each maps surface coordinates (s, t) in metres to a reflectance in [0, 1].

struct ConstantTexture {
  double value = 0.8;  // reflectance
};

// A checkerboard with `inner_cols` x `inner_rows` inner corners (so inner_cols + 1 by
// inner_rows + 1 squares) and a white margin around it. Used only through BoardObject, whose
// frame fixes where the corners are. The square at the first inner corner's upper left (s < 0,
// t < 0 in board coordinates) is dark.
struct CheckerboardPattern {
  int inner_cols = 9;    // inner corners along the board's x axis
  int inner_rows = 6;    // inner corners along the board's y axis
  double square = 0.04;  // side of a square, metres
  double margin = 0.04;  // white border around the squares, metres
  double dark = 0.05;    // reflectance of the dark squares
  double light = 0.95;   // reflectance of the light squares and the margin

  double width() const { return (inner_cols + 1) * square + 2.0 * margin; }   // along x
  double height() const { return (inner_rows + 1) * square + 2.0 * margin; }  // along y
  int corner_count() const { return inner_cols * inner_rows; }
  // Inner corner k (row-major: k = row * inner_cols + col) in the board frame, on z = 0.
  Eigen::Vector3d corner(int k) const {
    const int col = k % inner_cols, row = k / inner_cols;
    return Eigen::Vector3d(col * square, row * square, 0.0);
  }
};

// Value noise (smoothly interpolated random lattice values), summed over octaves: a
// natural-looking texture (foliage, stone, grass) that gives SIFT features.
struct ValueNoiseTexture {
  double feature_size = 0.1;  // lattice spacing of the first octave, metres
  int octaves = 4;            // each octave halves the spacing and the amplitude
  double mean = 0.5;          // mean reflectance
  double contrast = 0.4;      // peak-to-peak amplitude of the sum (clamped to [0, 1])
  std::uint64_t seed = 1;     // lattice values are a hash of (seed, lattice point)
};

// A running-bond brick wall: rows of bricks offset by half a brick, mortar lines between them.
struct BrickTexture {
  double brick_width = 0.22;   // metres, along s
  double brick_height = 0.07;  // metres, along t
  double mortar = 0.012;       // mortar line width, metres
  double brick_value = 0.45;   // mean brick reflectance
  double mortar_value = 0.8;   // mortar reflectance
  double variation = 0.15;     // per-brick random reflectance offset, +- this much
  std::uint64_t seed = 1;      // per-brick values are a hash of (seed, brick index)
};

// A poster of random flat shapes (discs, rectangles, triangles) of random grey levels on a
// uniform background: man-made texture with many corners and blobs.
struct PosterTexture {
  int shape_count = 40;     // number of shapes
  double min_size = 0.05;   // smallest shape extent, metres
  double max_size = 0.3;    // largest shape extent, metres
  double background = 0.9;  // background reflectance
  std::uint64_t seed = 1;   // shapes are drawn from a generator seeded with this
  // Filled by the loader (surface extent the shapes are scattered over, metres).
  double extent_s = 1.0, extent_t = 1.0;
};

// An image file (read through omni3d_io, converted to grey) stretched over width x height metres,
// repeated outside. Bilinear lookup.
struct ImageTexture {
  std::filesystem::path file;  // resolved path of the image
  double width = 1.0;          // metres covered by the image along s
  double height = 1.0;         // metres covered by the image along t
  cv::Mat image;               // CV_32F grey in [0, 1], filled by the loader
};

using Texture =
    std::variant<ConstantTexture, ValueNoiseTexture, BrickTexture, PosterTexture, ImageTexture>;

struct Material {
  Texture texture = ConstantTexture{};  // reflectance map
  double albedo = 1.0;                  // scale applied to the texture's reflectance
};

// ---------------------------------------------------------------------------------------------
// Shapes, each in its own frame.

// A rectangle on the object's z = 0 plane, centred on the origin, size_x by size_y metres.
// Surface coordinates: s = x + size_x / 2, t = y + size_y / 2. Both faces are visible.
struct QuadObject {
  double size_x = 1.0;
  double size_y = 1.0;
  Material material;
};

// An axis-aligned box centred on the object's origin. Each face is textured with its own surface
// coordinates (metres from the face's corner). Seen from outside and inside (a room is a box).
struct BoxObject {
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // metres along x, y, z
  Material material;
};

// A triangle mesh read from a Wavefront OBJ file (v and f lines; polygons are fanned), scaled
// by `scale`. Surface coordinates are the object's (x, y) or (x, z) or (y, z), whichever plane
// the triangle faces most.
struct MeshObject {
  std::filesystem::path file;  // resolved path of the OBJ file
  double scale = 1.0;          // applied to the vertices before world_from_object
  Material material;
  // Filled by the loader.
  std::vector<Eigen::Vector3f> vertices;                 // object frame, already scaled
  std::vector<Eigen::Matrix<unsigned, 3, 1>> triangles;  // vertex indices
};

// A calibration checkerboard. Board frame: origin at inner corner 0, x along the columns of
// corners, y along the rows, z = x cross y. The quad spans the squares plus the margin. Both
// faces show the pattern. The truth lists every inner corner of every board.
struct BoardObject {
  CheckerboardPattern pattern;
};

using Shape = std::variant<QuadObject, BoxObject, MeshObject, BoardObject>;

struct SceneObject {
  std::string name;           // unique in the scene; boards are named in truth.json by it
  Rigid3d world_from_object;  // pose of the object's frame
  Shape shape;
};

// ---------------------------------------------------------------------------------------------
// Lighting: Lambertian surfaces, radiance = reflectance * (ambient + sum of directional terms).

struct DirectionalLight {
  Eigen::Vector3d direction = Eigen::Vector3d(0, 0, -1);  // world direction the light travels
  double intensity = 0.5;  // irradiance on a surface facing the light (ambient = 1 scale)
  bool shadows = false;    // trace a shadow ray toward the light
};

struct Lighting {
  double ambient = 1.0;  // irradiance from everywhere, unshadowed
  std::vector<DirectionalLight> directional;
};

struct Scene {
  std::string name;  // the file's stem, for messages and truth
  std::vector<SceneObject> objects;
  Lighting lighting;
  double background = 0.0;  // radiance of rays that hit nothing
};

}  // namespace omni3d::sim
