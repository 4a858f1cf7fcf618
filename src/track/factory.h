// The one place that knows every tracker: names in a fixed order and a
// factory by name. Adding a tracker is one entry in each (docs/trackers.md).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"
#include "track/params.h"
#include "track/tracker.h"

namespace ka::track {

// naive, naive-odo, ekf, rolling-kf (outputs list trackers in this order).
std::vector<std::string> TrackerNames();

// A fresh tracker by name; an unknown name or invalid parameters give an
// error naming the problem.
Result<std::unique_ptr<BallTracker>> MakeTracker(std::string_view name, const TrackParams& params);
// One fresh tracker per name, in the names' order; the first error stops it.
Result<std::vector<std::unique_ptr<BallTracker>>> MakeTrackers(const std::vector<std::string>& names, const TrackParams& params);

}  // namespace ka::track
