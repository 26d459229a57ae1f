// libFuzzer harness: scene YAML (robot::loadScene), then what `stratagem robot check` does with
// it: validated against the bimanual robot, its collision model and broad phase built, and the
// start configuration checked for collisions.

#include "fuzz_support.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stratagem;
  static const robot::RobotModel robot_model =
      robot::RobotModel::load(fuzz::sourceDir() / "data/robots/bimanual_lwr.yaml");
  const auto file = fuzz::scratchDir() / "scene.yaml";
  fuzz::writeFile(file, fuzz::asText(data, size));
  return fuzz::expectOnlyInputErrors([&] {
    const robot::Scene scene = robot::loadScene(file);
    robot::validateScene(scene, robot_model);
    const robot::CollisionModel collision(robot_model, scene);
    robot::RobotData robot_data(robot_model);
    robot::forwardKinematics(robot_model, robot_data,
                             robot::startConfiguration(robot_model, scene));
    robot::CollisionData collision_data(collision);
    robot::checkCollisions(collision, collision_data, robot_data);
  });
}
