// Benchmarks of the reference on the committed model: pose evaluation for all bones per frame
// (stages 4, 5 and 1), and a whole headless frame (draw + read back) at two sizes.
// Run: build/default/bench/bench_reference   (medians: --benchmark_repetitions=5)

#include "app/animation.hpp"
#include "app/scene_renderer.hpp"
#include "gl/headless_context.hpp"
#include "gl/render_target.hpp"
#include "model/load_model.hpp"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

const std::filesystem::path source_dir = SKINNING_SOURCE_DIR;

const model& human() {
    static const model m = fw::load_model(source_dir / "assets/human");
    return m;
}

void BM_ReferencePoseEvaluation(benchmark::State& state) {
    const model& m = human();
    float time = 0.f;
    for (auto _ : state) {
        benchmark::DoNotOptimize(fw::animate(m, time));
        time += 1.f / 60.f;
    }
    state.counters["bones"] = static_cast<double>(m.bones.size());
}
BENCHMARK(BM_ReferencePoseEvaluation);

void BM_HeadlessFrame(benchmark::State& state) {
    static fw::headless_context context; // one per process, as in the programs
    const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
    fw::scene_renderer renderer(human(), {source_dir / "reference/skinning.vert", {}}, false,
                                source_dir / "shaders");
    fw::render_target target(width, height);
    const fw::orbit_camera camera;
    float time = 0.f;
    for (auto _ : state) {
        target.bind();
        renderer.draw(fw::animate(human(), time), camera, width, height, {});
        benchmark::DoNotOptimize(target.read()); // reading back waits for the frame to finish
        time += 1.f / 60.f;
    }
    state.counters["vertices"] = static_cast<double>(human().skin.vertices.size());
}
BENCHMARK(BM_HeadlessFrame)->Args({512, 512})->Args({1280, 720})->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
