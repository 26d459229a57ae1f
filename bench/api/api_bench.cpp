// The library face's plan pipeline (plan -> shortcut -> time) on D2.3, the CLI's work without
// file loading and writing: the reference the Python face's overhead is measured against
// (python/bench/plan_overhead.py runs both side by side).
#include <benchmark/benchmark.h>

#include "stratagem/api/pipelines.h"
#include "stratagem/api/problem.h"

namespace {

using namespace stratagem;

void BM_PlanD23(benchmark::State& state) {
  const api::Problem problem =
      api::loadProblem(STRATAGEM_SOURCE_DIR "/data/strategies/d2_3_slide.yaml", {}, {}, {});
  api::PlanRequest request;
  request.parameters.seed = static_cast<std::uint64_t>(state.range(0));
  for (auto _ : state) {
    const api::PlannedStrategy planned = api::planStrategy(problem, request);
    if (!planned.solved()) state.SkipWithError("no plan");
    benchmark::DoNotOptimize(planned.path.times.data());
  }
}
BENCHMARK(BM_PlanD23)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
