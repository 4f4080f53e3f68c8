#include "sim/model/scene_mjcf.hpp"

#include "sim/sensor/camera_model.hpp"
#include "sim/tasks/object_builder.hpp"

namespace gv2r::sim {

namespace {

// Compiler, solver and size settings.
void add_physics_settings(XmlNode& root, const PhysicsOptions& physics) {
  root.add("compiler").set("angle", "radian").set("autolimits", "true");
  root.add("option")
      .set("timestep", physics.timestep_s)
      .set("cone", "elliptic")
      .set("impratio", physics.impratio)
      .set("noslip_iterations", physics.noslip_iterations)
      .set("integrator", "Euler");
  // The compile time grows with njmax squared (stack size); these bounds hold every task scene.
  root.add("size").set("njmax", 1000).set("nconmax", 200);
}

// Offscreen buffer, depth range and lighting of the renderer.
void add_visual_settings(XmlNode& root, const SceneMjcfOptions& options) {
  // Depth conversion uses znear/zfar times extent: fix extent so that n = 0.01 m, f = 6 m.
  root.add("statistic").set("extent", 1.0).set("center", "0.4 0 0.1");
  XmlNode& visual = root.add("visual");
  visual.add("global").set("offwidth", options.image_width).set("offheight", options.image_height);
  visual.add("map").set("znear", 0.01).set("zfar", 6.0);
  // No multisampling: segmentation colours must not blend at edges.
  visual.add("quality").set("offsamples", 0).set("shadowsize", 1024);
  visual.add("headlight")
      .set("ambient", "0.35 0.35 0.35")
      .set("diffuse", "0.45 0.45 0.45")
      .set("specular", "0.1 0.1 0.1");
}

TextureSpec table_texture_spec(const SceneMjcfOptions& options) {
  TextureSpec table_texture;
  table_texture.name = kTableMaterial;
  table_texture.seed = core::Random::derive(options.seed, 11);
  table_texture.style = TextureStyle::kWood;
  table_texture.base_rgb = {0.72, 0.60, 0.45};
  table_texture.accent_rgb = {0.55, 0.42, 0.30};
  table_texture.face_size_px = options.texture_size_px;
  return table_texture;
}

// The table's and the task's textures, as assets and in `out.textures`.
void add_assets(XmlNode& root, const TextureSpec& table_texture, const TaskScene& task,
                SceneMjcf& out) {
  XmlNode& asset = root.add("asset");
  for (auto& node : texture_assets(table_texture)) asset.add(node);
  out.textures.push_back(table_texture);
  for (const auto& node : task.assets) asset.add(node);
  out.textures.insert(out.textures.end(), task.textures.begin(), task.textures.end());
}

void add_light_floor_and_table(XmlNode& world, const std::string& table_material) {
  world.add("light")
      .set("name", "key")
      .set("directional", "true")
      .set("pos", "0.6 -0.6 2.0")
      .set("dir", "-0.2 0.3 -1")
      .set("diffuse", "0.55 0.55 0.55")
      .set("castshadow", "false");
  world.add("geom")
      .set("name", "floor")
      .set("type", "plane")
      .set("size", "3 3 0.1")
      .set("pos", "0 0 -0.75")
      .set("rgba", "0.45 0.46 0.48 1")
      .set("group", kSceneGeomGroup)
      // Drawn only: the table's collision plane (z = 0, infinite for collisions) keeps
      // everything above it, so the floor can never be touched; colliding it would only
      // test every geom against it each step.
      .set("contype", 0)
      .set("conaffinity", 0);
  // Table: top surface at z = 0. It is drawn as a box and collides as a plane (plane-box
  // contacts are the most robust MuJoCo has for resting objects).
  world.add("geom")
      .set("name", "table")
      .set("type", "box")
      .set("size", "0.65 0.6 0.02")
      .set("pos", "0.35 0 -0.02")
      .set("material", table_material)
      .set("group", kSceneGeomGroup)
      .set("contype", 0)
      .set("conaffinity", 0);
  world.add("geom")
      .set("name", "table_surface")
      .set("type", "plane")
      .set("size", "0.65 0.6 0.01")
      .set("pos", "0.35 0 0")
      .set("friction", "0.5 0.005 0.0001")
      .set("rgba", "0 0 0 0")
      .set("group", 3)
      .set("contype", 1)
      .set("conaffinity", 3);
}

void add_camera(XmlNode& world, const char* name, const CameraMount& camera) {
  const core::Pose T_base_camera = look_at(camera.position_m, camera.target_m);
  const Eigen::Matrix3d R_base_mjcam = T_base_camera.linear() * R_mujoco_camera_opencv();
  world.add("camera")
      .set("name", name)
      .set("mode", "fixed")
      .set("pos", camera.position_m)
      .set("xyaxes", format_numbers({R_base_mjcam(0, 0), R_base_mjcam(1, 0), R_base_mjcam(2, 0),
                                     R_base_mjcam(0, 1), R_base_mjcam(1, 1), R_base_mjcam(2, 1)}))
      .set("fovy", camera.fovy_deg * 1.0);
}

}  // namespace

SceneMjcf build_scene_mjcf(const SceneMjcfOptions& options, const TaskScene& task) {
  SceneMjcf out;
  XmlNode root("mujoco");
  root.set("model", "genvid2robot_twin");
  add_physics_settings(root, options.physics);
  add_visual_settings(root, options);
  // Stiffer contacts than MuJoCo's defaults: resting objects sink < 1 mm instead of ~5 mm.
  root.add("default").add("geom").set("solref", "0.004 1").set("solimp", "0.95 0.99 0.001");
  const TextureSpec table_texture = table_texture_spec(options);
  add_assets(root, table_texture, task, out);

  XmlNode& world = root.add("worldbody");
  add_light_floor_and_table(world, table_texture.name);
  add_camera(world, kCameraName, options.camera);
  add_camera(world, kWitnessCameraName, options.witness);
  const RobotMjcf robot = robot_mjcf_from_urdf(options.urdf, options.robot);
  world.add(robot.root_body);
  for (const auto& body : task.bodies) world.add(body);

  XmlNode& actuators = root.add("actuator");
  for (const auto& a : robot.actuators) actuators.add(a);
  XmlNode& equality = root.add("equality");
  for (const auto& e : robot.equalities) equality.add(e);

  out.xml = root.to_string();
  return out;
}

}  // namespace gv2r::sim
