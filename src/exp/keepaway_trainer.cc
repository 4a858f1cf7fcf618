#include "exp/keepaway_trainer.h"

#include <utility>

#include "core/params.h"

namespace ka::exp {

KeepawayTrainer::KeepawayTrainer(const KeepawayTrainerParams& p, const keepaway::KeepawayParams& kp,
                                 std::vector<keepaway::EpisodeStart> starts, KeepawayTrainerHost* host)
    : p_(p), kp_(kp), starts_(std::move(starts)), host_(host), referee_(kp) {
  // the first pause: the robots stand first (they were just made)
  pause_.Begin(true);
}

Status KeepawayTrainer::Step(const TrainerClocks& c, const simspark::MonitorScene& scene) {
  switch (stage_) {
    case TrainerStage::kPause: {
      // the robots stand, the clock goes back to 0; then the next episode's placement
      if (next_ >= static_cast<int>(starts_.size())) {
        stage_ = TrainerStage::kDone;
        break;
      }
      auto send = [this](const std::string& m) { return host_->SendMonitor(m); };
      auto ready = pause_.Step(send, scene.time_s(), c.agent_s, c.game_s, c.busy);
      if (!ready.ok()) return ready.status();
      if (*ready) KA_RETURN_IF_ERROR(Place(c));
      break;
    }
    case TrainerStage::kSettle:
      // the referee starts once the monitor shows everyone placed, or after settle_max_s
      if (Placed(scene) || c.agent_s - stage_since_s_ > p_.settle_max_s) {
        referee_.Reset(scene);
        host_->PlayStarted();
        restores_ = 0;
        last_play_on_s_ = -1e9;
        monitor_t_ = scene.time_s();
        monitor_wall_s_ = c.wall_s;
        host_->PauseAgents(false);
        stage_ = TrainerStage::kPlay;
      }
      break;
    case TrainerStage::kPlay:
      return Play(c, scene);
    case TrainerStage::kDone:
      break;
  }
  return Status::Ok();
}

Status KeepawayTrainer::Place(const TrainerClocks& c) {
  current_ = next_++;
  const keepaway::EpisodeStart& start = starts_[static_cast<std::size_t>(current_)];
  auto cmds = KeepawayPlacementCommands(start, p_.torso_z_m, p_.ball_radius_m);
  if (!cmds.ok()) return cmds.status();
  for (const auto& m : *cmds) KA_RETURN_IF_ERROR(host_->SendMonitor(m));
  KA_RETURN_IF_ERROR(host_->EpisodePlaced(current_, start));
  stage_ = TrainerStage::kSettle;
  stage_since_s_ = c.agent_s;
  return Status::Ok();
}

bool KeepawayTrainer::Placed(const simspark::MonitorScene& scene) const {
  const keepaway::EpisodeStart& start = starts_[static_cast<std::size_t>(current_)];
  const auto t = KeepawayTruthFromScene(scene, kp_.keepers, kp_.takers);
  if (!t || Distance(t->ball, start.ball) > p_.placed_m) return false;
  for (std::size_t k = 0; k < t->keepers.size(); ++k)
    if (Distance(t->keepers[k], start.keepers[k].p) > p_.placed_m) return false;
  for (std::size_t j = 0; j < t->takers.size(); ++j)
    if (Distance(t->takers[j], start.takers[j].p) > p_.placed_m) return false;
  return true;
}

Status KeepawayTrainer::Play(const TrainerClocks& c, const simspark::MonitorScene& scene) {
  // the referee judges each new monitor time
  const long long judged = referee_.judged();
  const keepaway::EndReason reason = referee_.Update(scene);
  if (referee_.judged() > judged) host_->Judged(scene);
  // a server whose clock stands still stalls the run
  if (scene.time_s() > monitor_t_) {
    monitor_t_ = scene.time_s();
    monitor_wall_s_ = c.wall_s;
  } else if (c.wall_s - monitor_wall_s_ > p_.stall_s) {
    return Status::Error("the server stalls: the monitor's game clock stood still for " + FormatDouble(p_.stall_s) + " s");
  }
  if (reason != keepaway::EndReason::kNone) {
    referee_.passes().Finish();  // the kick followed ends with the episode
    KA_RETURN_IF_ERROR(host_->EpisodeEnded(current_, referee_, restores_));
    host_->PauseAgents(true);
    stage_ = TrainerStage::kPause;
    pause_.Begin(true);
    return Status::Ok();
  }
  // the server's rules stopped play (a foul's free kick): play on
  if (c.play_mode && *c.play_mode != simspark::ServerPlayMode::kPlayOn && *c.play_mode != simspark::ServerPlayMode::kUnknown &&
      c.game_s - last_play_on_s_ >= p_.play_on_retry_s) {
    KA_RETURN_IF_ERROR(host_->SendMonitor(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kPlayOn)));
    last_play_on_s_ = c.game_s;
    ++restores_;
  }
  return Status::Ok();
}

}  // namespace ka::exp
