// libFuzzer harness: a robot setup YAML (robot::RobotModel::load) over fixed URDFs: the input is
// written as robot.yaml beside copies of data/robots/arm6_ft_hand.urdf and bimanual_lwr.urdf
// (so `urdf: arm6_ft_hand.urdf` resolves); the loaded robot is then checked as `robot check` does.

#include "fuzz_support.h"
#include "robot_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stratagem;
  static const bool copied = [] {
    for (const char* urdf : {"arm6_ft_hand.urdf", "bimanual_lwr.urdf"}) {
      std::filesystem::copy_file(fuzz::sourceDir() / "data/robots" / urdf,
                                 fuzz::scratchDir() / urdf,
                                 std::filesystem::copy_options::overwrite_existing);
    }
    return true;
  }();
  (void)copied;
  const auto file = fuzz::scratchDir() / "robot.yaml";
  fuzz::writeFile(file, fuzz::asText(data, size));
  return fuzz::expectOnlyInputErrors([&] { fuzz::checkRobot(robot::RobotModel::load(file)); });
}
