// libFuzzer harness: the keyframe model JSON (learning::loadSegmenter), then used on a fixed
// short demonstration (fuzz/data/short_demo.csv) as `stratagem learn` does.

#include "fuzz_support.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/segmenter.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stratagem;
  static const learning::Demonstration demo =
      learning::loadDemonstration(fuzz::sourceDir() / "fuzz/data/short_demo.csv");
  const auto file = fuzz::scratchDir() / "segmenter.json";
  fuzz::writeFile(file, fuzz::asText(data, size));
  return fuzz::expectOnlyInputErrors([&] {
    const learning::SegmenterModel model = learning::loadSegmenter(file);
    learning::detectKeyframes(model, demo);
  });
}
