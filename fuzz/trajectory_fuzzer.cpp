// libFuzzer harness: trajectory JSON (validation::parseTrajectory) for data/robots/arm6_ft_hand,
// then the trajectory interpolated at its ends and middle (Trajectory::at) as the validator does.

#include "fuzz_support.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/validation/trajectory.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stratagem;
  static const robot::RobotModel robot_model =
      robot::RobotModel::load(fuzz::sourceDir() / "data/robots/arm6_ft_hand.yaml");
  return fuzz::expectOnlyInputErrors([&] {
    const validation::Trajectory trajectory = validation::parseTrajectory(
        std::string(fuzz::asText(data, size)), "fuzz.trajectory.json", robot_model);
    const double first = trajectory.points.front().t;
    const double last = trajectory.points.back().t;
    trajectory.at(first);
    trajectory.at(first + (last - first) / 2);
    trajectory.at(last);
  });
}
