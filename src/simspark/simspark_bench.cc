// Decoding speed of the real server's messages (target: a full Nao
// perceptor message of ~1.5 KB in under 5 microseconds).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/io.h"
#include "simspark/framing.h"
#include "simspark/monitor.h"
#include "simspark/perceptors.h"
#include "simspark/transcript.h"

namespace ka::simspark {
namespace {

// the repository's testdata/, found from this source file's location
// (benchmarks do not get KA_TESTDATA_DIR)
std::string TestdataDir() {
#ifdef KA_TESTDATA_DIR
  return KA_TESTDATA_DIR;
#else
  std::string f = __FILE__;
  const auto p = f.rfind("src/simspark/");
  return (p == std::string::npos ? std::string(".") : f.substr(0, p)) + "testdata";
#endif
}

std::string Fixture(const char* name) {
  auto r = ReadFile(TestdataDir() + "/simspark/" + name);
  return r.ok() ? *r : std::string();
}

// the largest vision message of the recording: time, GS, IMU, 24 joints,
// FRP, See with ball, flags, posts, a robot and field lines
std::string FullNaoMessage() {
  static const std::string text = Fixture("pair_alpha.txt");
  std::string_view best;
  for (std::string_view l : TranscriptLines(text))
    if (l.find("(See") != std::string_view::npos && l.find("(P ") != std::string_view::npos && l.size() > best.size() &&
        l.size() <= 1600)
      best = l;
  return std::string(best);
}

void BM_DecodeFullNaoMessage(benchmark::State& state) {
  const std::string msg = FullNaoMessage();
  SexpDoc doc;
  AgentMessage m;
  for (auto _ : state) {
    const Status s = DecodeAgentMessage(msg, &doc, &m);
    benchmark::DoNotOptimize(s.ok());
    benchmark::DoNotOptimize(m.see.ball);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * msg.size()));
  state.counters["message_bytes"] = static_cast<double>(msg.size());
}
BENCHMARK(BM_DecodeFullNaoMessage);

void BM_ParseOnly(benchmark::State& state) {
  const std::string msg = FullNaoMessage();
  SexpDoc doc;
  for (auto _ : state) benchmark::DoNotOptimize(doc.Parse(msg).ok());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * msg.size()));
}
BENCHMARK(BM_ParseOnly);

void BM_DecodeWholeTranscript(benchmark::State& state) {
  const std::string text = Fixture("pair_alpha.txt");
  const auto lines = TranscriptLines(text);
  SexpDoc doc;
  AgentMessage m;
  for (auto _ : state)
    for (auto l : lines) benchmark::DoNotOptimize(DecodeAgentMessage(l, &doc, &m).ok());
  state.counters["messages"] = static_cast<double>(lines.size());
}
BENCHMARK(BM_DecodeWholeTranscript)->Unit(benchmark::kMillisecond);

void BM_MonitorDelta(benchmark::State& state) {
  const std::string text = Fixture("pair_monitor.txt");
  const auto lines = TranscriptLines(text);
  MonitorScene scene;
  std::string_view full, delta;
  // the full frame with two robots and a delta after it
  for (std::size_t i = 0; i + 1 < lines.size(); ++i)
    if (lines[i].find("(RSG") != std::string_view::npos && lines[i].size() > full.size()) {
      full = lines[i];
      delta = lines[i + 1];
    }
  (void)scene.Apply(full);
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.Apply(delta).ok());
    benchmark::DoNotOptimize(scene.Ball());
  }
}
BENCHMARK(BM_MonitorDelta);

void BM_FrameDecoder(benchmark::State& state) {
  const std::string msg = FullNaoMessage();
  const std::string frame = EncodeFrame(msg);
  FrameDecoder d;
  for (auto _ : state) {
    d.Append(frame);
    std::string_view out;
    benchmark::DoNotOptimize(d.Next(&out));
  }
}
BENCHMARK(BM_FrameDecoder);

}  // namespace
}  // namespace ka::simspark
