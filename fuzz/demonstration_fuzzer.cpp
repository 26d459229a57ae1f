// libFuzzer harness: a demonstration, CSV and YAML (learning::loadDemonstration), then its
// keyframes by the default segmenter (data/models/segmenter.json), as `stratagem learn` does.
// The input is the CSV, a line "---8<---", then the YAML (demo.csv and demo.yaml side by side;
// a copy of data/scenes/kitchen_demo.yaml is beside them as scene.yaml).

#include "fuzz_support.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/segmenter.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stratagem;
  const auto& dir = fuzz::scratchDir();
  static const learning::SegmenterModel model = [&] {
    std::filesystem::copy_file(fuzz::sourceDir() / "data/scenes/kitchen_demo.yaml",
                               dir / "scene.yaml",
                               std::filesystem::copy_options::overwrite_existing);
    return learning::loadSegmenter(fuzz::sourceDir() / "data/models/segmenter.json");
  }();
  const auto parts = fuzz::splitParts(fuzz::asText(data, size), "\n---8<---\n");
  fuzz::writeFile(dir / "demo.csv", parts[0]);
  if (parts.size() > 1) {
    fuzz::writeFile(dir / "demo.yaml", parts[1]);
  } else {
    std::filesystem::remove(dir / "demo.yaml");
  }
  return fuzz::expectOnlyInputErrors([&] {
    const learning::Demonstration demo = learning::loadDemonstration(dir / "demo.csv");
    learning::detectKeyframes(model, demo);
  });
}
