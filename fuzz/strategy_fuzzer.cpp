// libFuzzer harness: strategy YAML with sub-strategy includes (strategy::loadStrategy), then what
// `stratagem consistent` does before its search: hierarchy expansion and the temporal network.
// The input is up to three files separated by a line "---8<---": main.yaml, sub.yaml and
// sub2.yaml, written side by side, so that `strategy: sub.yaml` (and includes of main.yaml
// itself, cycles) are exercised.

#include "fuzz_support.h"
#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"
#include "stratagem/strategy/temporal_mapping.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stratagem;
  const auto& dir = fuzz::scratchDir();
  const auto parts = fuzz::splitParts(fuzz::asText(data, size), "\n---8<---\n");
  const char* names[] = {"main.yaml", "sub.yaml", "sub2.yaml"};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto file = dir / names[i];
    if (i < parts.size()) {
      fuzz::writeFile(file, parts[i]);
    } else {
      std::filesystem::remove(file);
    }
  }
  return fuzz::expectOnlyInputErrors([&] {
    const strategy::StrategyGraph graph = strategy::loadStrategy(dir / "main.yaml");
    const strategy::StrategyGraph expanded = strategy::expandHierarchy(graph);
    strategy::toTemporalNetwork(expanded, 0.01);
  });
}
