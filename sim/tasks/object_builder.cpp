#include "sim/tasks/object_builder.hpp"

#include <cmath>

namespace gv2r::sim {

std::vector<std::string> SceneObject::part_names() const {
  std::vector<std::string> names;
  for (const auto& p : parts) names.push_back(p.part);
  return names;
}

ContactMaterial grasp_material() { return {{1.0, 0.01, 0.001}, 4}; }

ObjectBuilder::ObjectBuilder(std::string name, const Eigen::Vector3d& position, double yaw_rad,
                             std::string material)
    : material_(std::move(material)) {
  object_.name = name;
  // Spawned 1 mm high: MuJoCo 2.2.2's box-box collision can return bogus deep contacts for
  // exactly coplanar faces (a wall standing exactly on the table); objects settle at once.
  body_.set("name", name)
      .set("pos", Eigen::Vector3d(position + Eigen::Vector3d(0, 0, kSpawnClearanceM)))
      .set("quat", format_numbers({std::cos(yaw_rad / 2), 0.0, 0.0, std::sin(yaw_rad / 2)}));
  body_.add("freejoint").set("name", name + "/free");
}

ObjectBuilder& ObjectBuilder::density(double kg_per_m3) {
  density_ = kg_per_m3;
  return *this;
}

ObjectBuilder& ObjectBuilder::contact(const ContactMaterial& material) {
  contact_ = material;
  return *this;
}

ObjectBuilder& ObjectBuilder::material(const std::string& mjcf_material) {
  material_ = mjcf_material;
  return *this;
}

XmlNode& ObjectBuilder::add_geom(const std::string& part, const std::string& type) {
  PartGeoms* entry = nullptr;
  for (auto& p : object_.parts)
    if (p.part == part) entry = &p;
  if (entry == nullptr) {
    object_.parts.push_back({part, {}});
    entry = &object_.parts.back();
  }
  const std::string name = object_.name + "/" + part + "/" + std::to_string(entry->geoms.size());
  entry->geoms.push_back(name);
  XmlNode& geom = body_.add("geom");
  geom.set("name", name)
      .set("type", type)
      .set("group", kObjectGeomGroup)
      .set("contype", 1)
      .set("conaffinity", 3)
      .set("density", density_)
      .set("condim", contact_.condim)
      .set("friction", contact_.friction);
  if (!material_.empty()) geom.set("material", material_);
  return geom;
}

XmlNode& ObjectBuilder::box(const std::string& part, const Eigen::Vector3d& half_size,
                            const Eigen::Vector3d& position, double yaw_rad) {
  XmlNode& geom = add_geom(part, "box");
  geom.set("size", half_size).set("pos", position);
  if (yaw_rad != 0.0)
    geom.set("quat", format_numbers({std::cos(yaw_rad / 2), 0.0, 0.0, std::sin(yaw_rad / 2)}));
  return geom;
}

XmlNode& ObjectBuilder::cylinder(const std::string& part, double radius, double half_height,
                                 const Eigen::Vector3d& position) {
  XmlNode& geom = add_geom(part, "cylinder");
  geom.set("size", std::vector<double>{radius, half_height}).set("pos", position);
  return geom;
}

XmlNode& ObjectBuilder::sphere(const std::string& part, double radius,
                               const Eigen::Vector3d& position) {
  XmlNode& geom = add_geom(part, "sphere");
  geom.set("size", std::vector<double>{radius}).set("pos", position);
  return geom;
}

void ObjectBuilder::wall_ring(const std::string& part, int sides, double inner_radius,
                              double thickness, double z_bottom, double z_top) {
  const double outer = inner_radius + thickness;
  const double half_width = outer * std::tan(M_PI / sides);
  const double centre_radius = inner_radius + thickness / 2.0;
  const double half_height = (z_top - z_bottom) / 2.0;
  for (int i = 0; i < sides; ++i) {
    const double angle = 2.0 * M_PI * i / sides;
    box(part, {thickness / 2.0, half_width, half_height},
        {centre_radius * std::cos(angle), centre_radius * std::sin(angle), z_bottom + half_height},
        angle);
  }
}

}  // namespace gv2r::sim
