#include <chrono>
#include <utility>

#include "stratagem/api/data_directory.h"
#include "stratagem/api/pipelines.h"
#include "stratagem/core/error.h"
#include "stratagem/learning/segmenter.h"

namespace stratagem::api {
namespace {

/// The keyframes of every demonstration, as the request chooses them.
std::vector<std::vector<double>> keyframesOf(const std::vector<learning::Demonstration>& demos,
                                             const LearnRequest& request) {
  if (request.true_keyframes) {
    std::vector<std::vector<double>> keyframes;
    for (const learning::Demonstration& demo : demos) {
      keyframes.push_back(trueKeyframeChain(demo, demo.source));
    }
    return keyframes;
  }
  const learning::SegmenterModel model =
      learning::loadSegmenter(request.segmenter.value_or(defaultSegmenter()));
  return learning::alignDemonstrations(model, demos, request.alignment).keyframes;
}

}  // namespace

std::vector<double> trueKeyframeChain(const learning::Demonstration& demo,
                                      const std::filesystem::path& csv) {
  if (!demo.keyframes) {
    std::filesystem::path yaml = csv.empty() ? std::filesystem::path(demo.name) : csv;
    yaml.replace_extension(".yaml");
    throw InputError({yaml.string()}, "--true-keyframes needs the demonstration's keyframes",
                     "keyframes");
  }
  constexpr double kSame = 1e-6;
  std::vector<double> chain = *demo.keyframes;
  if (chain.empty() || chain.front() - demo.times.front() > kSame) {
    chain.insert(chain.begin(), demo.times.front());
  }
  chain.front() = demo.times.front();
  if (demo.times.back() - chain.back() > kSame) chain.push_back(demo.times.back());
  chain.back() = demo.times.back();
  return chain;
}

learning::LearnedStrategy learnStrategy(const std::vector<learning::Demonstration>& demos,
                                        LearnRequest request) {
  if (demos.empty()) throw UsageError("learnStrategy: no demonstrations");
  const std::vector<std::vector<double>> keyframes = keyframesOf(demos, request);
  learning::LearningOptions& options = request.learning;
  if (!options.robot.empty()) options.robot = std::filesystem::absolute(options.robot);
  if (!options.scene.empty()) {
    options.scene = std::filesystem::absolute(options.scene);
    options.target_frames = learning::targetFrames(robot::loadScene(options.scene));
  }
  return learning::learnStrategy(demos, keyframes, options);
}

DemoBatch makeDemonstrations(const Problem& problem, const demos::DemoGenOptions& options,
                             const std::filesystem::path& folder, bool resume,
                             const std::function<void(const demos::DemoProgress&)>& progress) {
  demos::checkDemoGenOptions(options);
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw InputError({folder.string()}, "cannot create the output folder");
  const auto began = std::chrono::steady_clock::now();
  const auto cancelled = [&] { return options.cancel != nullptr && options.cancel->load(); };
  DemoBatch batch;
  for (int index = 0; index < options.count && !cancelled(); ++index) {
    const std::string stem = demos::demoName(options.name, index, options.count);
    if (resume && std::filesystem::is_regular_file(folder / (stem + ".csv")) &&
        std::filesystem::is_regular_file(folder / (stem + ".yaml"))) {
      ++batch.kept;  // both written whole (renamed into place)
      continue;
    }
    const auto demo = demos::generateDemonstration(
        problem.robot, problem.scene, problem.expanded, options, index, [&](demos::DemoProgress p) {
          p.elapsed_s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
          if (progress) progress(p);
        });
    if (cancelled()) break;  // abandoned midway
    if (!demo) {
      ++batch.missing;
      continue;
    }
    batch.written.push_back(learning::writeDemonstration(folder, demo->demo));
    batch.motion_seconds += demo->demo.times.back();
    batch.samples += demo->demo.times.size();
    batch.keyframes = demo->demo.keyframes->size();
  }
  batch.interrupted = cancelled();
  return batch;
}

std::vector<learning::Demonstration> generateDemonstrations(
    const Problem& problem, const demos::DemoGenOptions& options,
    const std::function<void(const demos::DemoProgress&)>& progress) {
  demos::checkDemoGenOptions(options);
  std::vector<learning::Demonstration> made;
  for (int index = 0; index < options.count; ++index) {
    if (options.cancel != nullptr && options.cancel->load()) break;
    auto demo = demos::generateDemonstration(problem.robot, problem.scene, problem.expanded,
                                             options, index, progress);
    if (demo) made.push_back(std::move(demo->demo));
  }
  return made;
}

}  // namespace stratagem::api
