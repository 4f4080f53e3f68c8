#pragma once
// Builds a task object from primitives: one free-floating MJCF body whose geoms are named
// "<object>/<part>/<index>", so that every geom belongs to exactly one named part (anchors and
// masks are per part). Object geoms live in geom group kObjectGeomGroup.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/model/xml_node.hpp"

namespace gv2r::sim {

inline constexpr int kSceneGeomGroup = 0;                   ///< table, floor, target zones
inline constexpr const char* kTableMaterial = "tex/table";  ///< the table's texture and material
inline constexpr int kObjectGeomGroup = 1;                  ///< task objects
/// Objects are created this much above their nominal position and settle onto the table.
inline constexpr double kSpawnClearanceM = 0.001;
/// Height of the square foot under round containers (see ObjectBuilder::container_floor).
inline constexpr double kContainerFootHeightM = 0.002;

struct PartGeoms {
  std::string part;
  std::vector<std::string> geoms;  ///< MJCF geom names
};

/// A task object as the rest of the twin sees it: body (== object) name and its parts.
struct SceneObject {
  std::string name;
  std::vector<PartGeoms> parts;
  /// Names of the parts, in declaration order.
  std::vector<std::string> part_names() const;
};

/// Contact material of the geoms added next.
struct ContactMaterial {
  std::vector<double> friction = {0.6, 0.005, 0.0001};  ///< slide, torsion, roll
  int condim = 3;
};

/// Friction surfaces meant to be grasped (the fingers' recipe: condim 4, friction 1).
ContactMaterial grasp_material();

class ObjectBuilder {
 public:
  /// A body named `name` with a free joint "<name>/free", at `position` (base frame, metres;
  /// raised by kSpawnClearanceM) rotated by `yaw_rad` about z; geoms use MJCF material
  /// `material` (may be "").
  ObjectBuilder(std::string name, const Eigen::Vector3d& position, double yaw_rad,
                std::string material);

  /// Density (kg/m^3) and contact material of the geoms added after this call.
  ObjectBuilder& density(double kg_per_m3);
  ObjectBuilder& contact(const ContactMaterial& material);
  ObjectBuilder& material(const std::string& mjcf_material);

  /// Geoms in the object frame. Sizes are half extents / radius / half height (MuJoCo's).
  XmlNode& box(const std::string& part, const Eigen::Vector3d& half_size,
               const Eigen::Vector3d& position, double yaw_rad = 0.0);
  XmlNode& cylinder(const std::string& part, double radius, double half_height,
                    const Eigen::Vector3d& position);
  XmlNode& sphere(const std::string& part, double radius, const Eigen::Vector3d& position);
  /// A vertical polygonal wall of `sides` boxes around the object's z axis whose inner faces
  /// lie at `inner_radius`; closed (the outer corners of neighbouring boxes touch).
  void wall_ring(const std::string& part, int sides, double inner_radius, double thickness,
                 double z_bottom, double z_top);

  /// Floor of a round container standing on the table: a square foot (half side
  /// outer_radius / sqrt 2, height kContainerFootHeightM) carries the object on the table
  /// and a disk of `outer_radius` above it closes the floor; returns the height of the floor's
  /// top face. (MuJoCo 2.2.2's plane-cylinder contacts lose a flat-lying cylinder every few
  /// hundred steps when the noslip solver is on; plane-box contacts are robust.)
  double container_floor(const std::string& part, double outer_radius, double thickness);

  const XmlNode& body() const { return body_; }
  const SceneObject& object() const { return object_; }

 private:
  XmlNode& add_geom(const std::string& part, const std::string& type);
  XmlNode body_{"body"};
  SceneObject object_;
  std::string material_;
  double density_ = 1000.0;
  ContactMaterial contact_;
};

}  // namespace gv2r::sim
