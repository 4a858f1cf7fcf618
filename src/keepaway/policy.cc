#include "keepaway/policy.h"

namespace ka::keepaway {

int HandCodedPolicy::Choose(std::span<const double> state) const {
  KA_CHECK(static_cast<int>(state.size()) == NumStateVars(layout_.keepers, layout_.takers));
  // the receiver whose pass lane is farthest in angle from every taker
  int best = 1;
  for (int i = 3; i <= layout_.keepers; ++i)
    if (state[layout_.MinAngleKeeperTaker(i)] > state[layout_.MinAngleKeeperTaker(best + 1)]) best = i - 1;
  return best;
}

std::vector<std::string> BaselineNames() { return {"random", "always-hold", "hand-coded"}; }

Result<std::unique_ptr<KeeperPolicy>> MakeBaselinePolicy(std::string_view name, int keepers, int takers) {
  if (keepers < 2 || takers < 1) return Status::Error("a keeper policy needs at least 2 keepers and 1 taker");
  // one case per baseline
  if (name == "random") return std::unique_ptr<KeeperPolicy>(std::make_unique<RandomPolicy>(keepers));
  if (name == "always-hold") return std::unique_ptr<KeeperPolicy>(std::make_unique<AlwaysHoldPolicy>());
  if (name == "hand-coded") return std::unique_ptr<KeeperPolicy>(std::make_unique<HandCodedPolicy>(keepers, takers));
  std::string known;
  for (const auto& n : BaselineNames()) known += (known.empty() ? "" : ", ") + n;
  return Status::Error("unknown keeper policy '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace ka::keepaway
