// libFuzzer harness: a URDF under a fixed robot setup: the input is written as robot.urdf and
// loaded through data/robots/arm6_ft_hand.yaml with its `urdf:` pointed there (the setup's
// groups name the arm6 links, so inputs mutated from that URDF reach them); then the robot is
// checked as `robot check` does. A setup that names nothing else (`urdf:` alone) follows, so that
// URDFs of other link names are loaded and checked too.

#include <regex>
#include <sstream>

#include "fuzz_support.h"
#include "robot_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stratagem;
  const auto& dir = fuzz::scratchDir();
  static const bool written = [&] {
    std::ifstream in(fuzz::sourceDir() / "data/robots/arm6_ft_hand.yaml");
    std::stringstream text;
    text << in.rdbuf();
    fuzz::writeFile(dir / "robot.yaml",
                    std::regex_replace(text.str(), std::regex("urdf: .*"), "urdf: robot.urdf"));
    fuzz::writeFile(dir / "bare.yaml", "urdf: robot.urdf\n");
    return true;
  }();
  (void)written;
  fuzz::writeFile(dir / "robot.urdf", fuzz::asText(data, size));
  fuzz::expectOnlyInputErrors(
      [&] { fuzz::checkRobot(robot::RobotModel::load(dir / "robot.yaml")); });
  return fuzz::expectOnlyInputErrors(
      [&] { fuzz::checkRobot(robot::RobotModel::load(dir / "bare.yaml")); });
}
