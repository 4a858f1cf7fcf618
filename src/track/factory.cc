#include "track/factory.h"

#include "track/ekf.h"
#include "track/naive.h"
#include "track/naive_odo.h"
#include "track/rolling_kf.h"

namespace ka::track {

std::vector<std::string> TrackerNames() { return {"naive", "naive-odo", "ekf", "rolling-kf"}; }

Result<std::unique_ptr<BallTracker>> MakeTracker(std::string_view name, const TrackParams& params) {
  // refuse bad parameters before building anything
  if (Status s = params.Validate(); !s.ok()) return s;

  // one case per tracker
  std::unique_ptr<BallTracker> t;
  if (name == "naive") t = std::make_unique<NaiveTracker>(params.divergence);
  if (name == "naive-odo") t = std::make_unique<NaiveOdoTracker>(params.divergence);
  if (name == "ekf") t = std::make_unique<PaperEkf>(params.ekf, params.divergence);
  if (name == "rolling-kf") t = std::make_unique<RollingKf>(params.rolling, params.divergence);
  if (t) return t;

  // unknown: name it and list the known ones
  std::string known;
  for (const std::string& n : TrackerNames()) known += (known.empty() ? "" : ", ") + n;
  return Status::Error("unknown tracker '" + std::string(name) + "' (known: " + known + ")");
}

Result<std::vector<std::unique_ptr<BallTracker>>> MakeTrackers(const std::vector<std::string>& names, const TrackParams& params) {
  std::vector<std::unique_ptr<BallTracker>> out;
  for (const std::string& n : names) {
    auto t = MakeTracker(n, params);
    if (!t.ok()) return t.status();
    out.push_back(std::move(t).value());
  }
  return out;
}

}  // namespace ka::track
