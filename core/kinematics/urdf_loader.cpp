#include "core/kinematics/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <functional>
#include <mutex>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/text_file.hpp"

namespace gv2r::core::urdf_loader {
namespace {

// urdfdom reports why it rejects a document through console_bridge; this handler keeps the
// first error so the InputError can say which joint or link is wrong.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty())
      first_error = text;
  }
  std::string first_error;
};

std::string single_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = to_vector(pose.position);
  return T;
}

urdf::ModelInterfaceSharedPtr parse(const std::string& urdf_xml, const std::string& origin) {
  urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  {
    // console_bridge's handler is process-global: serialise parses that swap it.
    static std::mutex handler_mutex;
    const std::lock_guard<std::mutex> lock(handler_mutex);
    CapturingOutputHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(urdf_xml);
    } catch (const std::exception& e) {
      handler.first_error = e.what();
      model.reset();
    }
    console_bridge::restorePreviousOutputHandler();
    reason = handler.first_error;
  }
  if (!model)
    throw InputError(origin + ": not a valid URDF" +
                     (reason.empty() ? std::string() : " (" + single_line(reason) + ")"));
  for (const auto& [name, joint] : model->joints_) {
    const bool limited =
        joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC;
    if (!limited || !joint->limits) continue;
    const auto& limits = *joint->limits;
    require_input(std::isfinite(limits.lower) && std::isfinite(limits.upper),
                  origin + ": joint '" + name + "': limits must be finite");
    if (limits.lower > limits.upper) {
      std::ostringstream message;
      message << origin << ": joint '" << name << "': limit lower " << limits.lower << " > upper "
              << limits.upper;
      throw InputError(message.str());
    }
    require_input(limits.velocity >= 0.0,
                  origin + ": joint '" + name + "': velocity limit must not be negative");
  }
  return model;
}

std::string last_revolute_link(const urdf::ModelInterface& model, const std::string& base_link,
                               const std::string& origin) {
  std::string deepest;
  int deepest_depth = 0;
  bool tie = false;
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& link, int depth) {
        for (const auto& joint : link->child_joints) {
          const auto child = model.getLink(joint->child_link_name);
          if (!child) continue;
          const int child_depth = depth + (joint->type == urdf::Joint::REVOLUTE ? 1 : 0);
          if (joint->type == urdf::Joint::REVOLUTE) {
            if (child_depth > deepest_depth) {
              deepest = child->name;
              deepest_depth = child_depth;
              tie = false;
            } else if (child_depth == deepest_depth) {
              tie = true;
            }
          }
          visit(child, child_depth);
        }
      };
  const auto base = model.getLink(base_link);
  require_input(base != nullptr, origin + ": link '" + base_link + "' not found");
  visit(base, 0);
  require_input(!deepest.empty(), origin + ": no revolute joint below link '" + base_link + "'");
  require_input(!tie, origin + ": two branches below '" + base_link + "' have " +
                          std::to_string(deepest_depth) +
                          " revolute joints; set robot.flange_link to the flange link");
  return deepest;
}

std::vector<std::string> mesh_files(const urdf::ModelInterface& model) {
  std::vector<std::string> files;
  auto add = [&](const urdf::GeometrySharedPtr& geometry) {
    if (geometry && geometry->type == urdf::Geometry::MESH)
      files.push_back(static_cast<const urdf::Mesh&>(*geometry).filename);
  };
  for (const auto& [name, link] : model.links_) {
    for (const auto& visual : link->visual_array)
      if (visual) add(visual->geometry);
    for (const auto& collision : link->collision_array)
      if (collision) add(collision->geometry);
  }
  return files;
}

urdf::ModelInterfaceSharedPtr parse_file(const std::string& path) {
  return parse(require_file_text(path, "cannot open URDF file"), path);
}

}  // namespace gv2r::core::urdf_loader
