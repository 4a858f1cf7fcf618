// libFuzzer target over the SimSpark client's input side: the framer, the
// S-expression parser, the perceptor decoder and the monitor scene graph.
// Any input must give a clean result or an error, never a crash, a leak or
// undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "simspark/framing.h"
#include "simspark/monitor.h"
#include "simspark/perceptors.h"
#include "simspark/sexp.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  using namespace ka::simspark;

  // the input as one message: parse, decode as an agent message, apply as monitor frames
  SexpDoc doc;
  AgentMessage msg;
  (void)DecodeAgentMessage(text, &doc, &msg);
  MonitorScene scene;
  (void)scene.Apply(text);
  // a full frame followed by the input as a delta exercises the delta walk
  static const char kFull[] =
      "((time 1))(RSG 0 1)((nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 1 2 0.04 1)(nd StaticMesh (load models/soccerball.obj)))"
      "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)(nd TRF (SLT 0 -1 0 0 1 0 0 0 0 0 1 0 -3 1 0.38 1)"
      "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)(nd StaticMesh (load models/naobody0.obj) (resetMaterials matNum1 matLeft))))))";
  if (scene.Apply(kFull).ok()) {
    (void)scene.Apply(text);
    (void)scene.Ball();
    (void)scene.Robots();
  }

  // the input as a byte stream: frames cut at every 7th byte
  FrameDecoder dec(1 << 16);
  for (std::size_t i = 0; i < size; i += 7) {
    dec.Append(text.substr(i, 7));
    std::string_view frame;
    while (dec.Next(&frame) == FrameResult::kFrame) (void)DecodeAgentMessage(frame, &doc, &msg);
  }
  return 0;
}
