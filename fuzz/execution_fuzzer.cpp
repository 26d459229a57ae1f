// libFuzzer harness: execution JSON (viewer::parseExecution) for data/robots/arm6_ft_hand, then
// the executed motion as the validator reads it, interpolated at its ends and middle.

#include "fuzz_support.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/viewer/execution_record.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stratagem;
  static const robot::RobotModel robot_model =
      robot::RobotModel::load(fuzz::sourceDir() / "data/robots/arm6_ft_hand.yaml");
  return fuzz::expectOnlyInputErrors([&] {
    const viewer::ExecutionRecord record = viewer::parseExecution(
        std::string(fuzz::asText(data, size)), "fuzz.execution.json", robot_model);
    const validation::Trajectory motion = viewer::executedTrajectory(record, robot_model.name());
    const double first = motion.points.front().t;
    const double last = motion.points.back().t;
    motion.at(first);
    motion.at(first + (last - first) / 2);
    motion.at(last);
  });
}
