#include "stratagem/robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "robot_model_builder.h"
#include "stratagem/core/pose.h"

namespace stratagem::robot {

namespace {

template <class Item>
const Item* findByName(const std::vector<Item>& items, std::string_view name) {
  const auto it =
      std::find_if(items.begin(), items.end(), [&](const Item& item) { return item.name == name; });
  return it == items.end() ? nullptr : &*it;
}

template <class Item>
std::optional<int> indexByName(const std::vector<Item>& items, std::string_view name) {
  const Item* item = findByName(items, name);
  if (!item) return std::nullopt;
  return static_cast<int>(item - items.data());
}

/// How far outside its limits a file's value may be and still be clamped in (rad or m), so
/// values rounded to a few decimals at a limit are accepted.
constexpr double kLimitSlack = 1e-6;

std::string valuesText(const std::vector<double>& values) {
  std::ostringstream text;
  text << '[';
  for (std::size_t i = 0; i < values.size(); ++i) text << (i ? ", " : "") << values[i];
  text << ']';
  return text.str();
}

/// A limit in the file's unit, for messages.
std::string limitText(double value, bool angular) {
  std::ostringstream text;
  text << (angular ? radToDeg(value) : value);
  return text.str();
}

}  // namespace

RobotModel RobotModel::load(const std::filesystem::path& setup, const LoadOptions& options) {
  return readSetup(setup, options);
}

RobotModel RobotModel::loadUrdf(const std::filesystem::path& urdf, const LoadOptions& options) {
  return readUrdfModel(urdf, {}, options);
}

std::optional<LinkId> RobotModel::findLink(std::string_view name) const {
  return indexByName(links_, name);
}

std::optional<JointId> RobotModel::findJoint(std::string_view name) const {
  return indexByName(joints_, name);
}

const Manipulator* RobotModel::findManipulator(std::string_view name) const {
  return findByName(manipulators_, name);
}

const Hand* RobotModel::findHand(std::string_view name) const { return findByName(hands_, name); }

const Sensor* RobotModel::findSensor(std::string_view name) const {
  return findByName(sensors_, name);
}

std::vector<std::string> RobotModel::jointNames() const {
  std::vector<std::string> names;
  for (const JointId j : active_joints_) names.push_back(joints_[j].name);
  return names;
}

const std::vector<int>* RobotModel::findGroup(std::string_view name) const {
  if (const Manipulator* manipulator = findManipulator(name)) return &manipulator->q_indices;
  if (const Hand* hand = findHand(name)) return &hand->q_indices;
  return nullptr;
}

Eigen::VectorXd RobotModel::configurationFromGroups(const std::vector<GroupValues>& groups,
                                                    const Eigen::VectorXd& base) const {
  if (base.size() != dof()) throw UsageError("configurationFromGroups: base has the wrong size");
  Eigen::VectorXd q = base;
  for (const GroupValues& group : groups) {
    const auto fail = [&](const std::string& problem) {
      throw InputError(group.where, problem, group.group, valuesText(group.values));
    };
    const std::vector<int>* indices = findGroup(group.group);
    if (!indices) fail("unknown group (not a manipulator or hand of robot '" + name_ + "')");
    if (group.values.size() != indices->size()) {
      fail("expected " + std::to_string(indices->size()) + " values, one per joint of the group");
    }
    for (std::size_t i = 0; i < indices->size(); ++i) {
      const int index = (*indices)[i];
      const Joint& joint = joints_[active_joints_[index]];
      const bool angular = joint.type != JointType::kPrismatic;
      const double value = angular ? degToRad(group.values[i]) : group.values[i];
      if (!std::isfinite(value)) fail("joint '" + joint.name + "' value must be finite");
      if (value < lower_[index] - kLimitSlack || value > upper_[index] + kLimitSlack) {
        const std::string unit = angular ? " deg" : " m";
        fail("joint '" + joint.name + "' value " + limitText(value, angular) + unit +
             " is outside its limits [" + limitText(lower_[index], angular) + ", " +
             limitText(upper_[index], angular) + "]" + unit);
      }
      q[index] = std::clamp(value, lower_[index], upper_[index]);
    }
  }
  return q;
}

bool RobotModel::collisionDisabled(LinkId a, LinkId b) const {
  return std::binary_search(disabled_pairs_.begin(), disabled_pairs_.end(),
                            std::pair<LinkId, LinkId>(std::min(a, b), std::max(a, b)));
}

}  // namespace stratagem::robot
