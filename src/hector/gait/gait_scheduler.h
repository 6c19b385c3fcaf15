// Gait scheduler (SPEC section 8): a ContactSchedule with gait switching at phase-consistent
// moments, per-leg swing and stance phases, and the MPC's HorizonSchedule.
//
// Switching rules (each switch is scheduled at a switch time t_s; until then the old gait
// holds, from t_s on the new one, and queries about future times, e.g. the MPC horizon, see
// the switch coming):
//  - standing -> walking gait: t_s = request time + GaitLibrary::start_delay; the new schedule
//    is phased so that the chosen first swing leg lifts off exactly at t_s (the other leg is
//    then in stance).
//  - walking -> standing: t_s = the next touchdown of any leg (with duty >= 0.5 that is a
//    moment with both feet down), so the robot never stops with a foot in the air.
//  - walking -> another walking gait (period, duty or step in place): t_s = the next touchdown
//    of any leg, the new schedule phased so that this leg's stance starts at t_s.
// A new request replaces a pending one (re-planned from the gait in effect now).
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/gait/contact_schedule.h"

namespace hector::gait {

/// Gaits known by name.
enum class GaitId : int { kStanding = 0, kWalk = 1, kStepInPlace = 2 };
inline constexpr EnumName<GaitId> kGaitNames[] = {{GaitId::kStanding, "standing"},
                                                  {GaitId::kWalk, "walk"},
                                                  {GaitId::kStepInPlace, "step_in_place"}};
/// Name table of GaitId (common/visit.h): the keys of GaitLibrary and of command scripts.
constexpr std::span<const EnumName<GaitId>> EnumNames(GaitId) { return kGaitNames; }

/// "standing", "walk", "step_in_place".
const char* GaitName(GaitId id);
/// The id of a gait name, or nullopt for an unknown name (no allocation).
std::optional<GaitId> GaitIdFromName(std::string_view name);

/// The gaits by name and the switching parameters (config/gaits.yaml; key names = fields).
/// step_in_place has the contact pattern of a walk; the controller commands zero horizontal
/// velocity while it is active (GaitScheduler::stepping_in_place()).
struct GaitLibrary {
  GaitConfig standing{0.4, 1.0, Vec2(0.0, 0.0), true};
  GaitConfig walk{0.4, 0.5, Vec2(0.0, 0.5), false, 0.10};
  GaitConfig step_in_place{0.5, 0.6, Vec2(0.0, 0.5), false, 0.08};
  double min_period = 0.3;    // s, walking periods allowed (SPEC section 8: 0.3 to 0.7 s)
  double max_period = 0.7;    // s
  int first_swing_leg = kLeft;  // leg that lifts first when walking starts (0 left, 1 right)
  double start_delay = 0.0;   // s, from a walk request while standing to the first liftoff

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("standing", &standing, "standing (both feet down)");
    a->Visit("walk", &walk, "walking gait");
    a->Visit("step_in_place", &step_in_place, "stepping in place (zero velocity command)");
    a->Visit("min_period", &min_period, "smallest walking period allowed [s]", Range{0.1, 2.0});
    a->Visit("max_period", &max_period, "largest walking period allowed [s]", Range{0.1, 2.0});
    a->Visit("first_swing_leg", &first_swing_leg, "first swing leg on start (0 left, 1 right)",
             Range{0, 1});
    a->Visit("start_delay", &start_delay, "delay from walk request to first liftoff [s]",
             Range{0.0, 5.0});
  }

  /// The gait of an id.
  const GaitConfig& Get(GaitId id) const;
  /// Throws hector::ConfigError if a walking gait's period is outside [min_period,
  /// max_period], standing is not standing, walking gaits are standing, or the legs' stance
  /// phases leave no leg down when walking starts.
  void Validate() const;
};

/// Schedule quantities of one leg at one time.
struct LegPhase {
  bool contact = true;            // scheduled stance
  double stance_phase = 0.0;      // progress through the stance in [0, 1] (0 when standing)
  double swing_phase = 0.0;       // progress through the swing in [0, 1] (0 in stance)
  double time_to_touchdown = 0.0; // s, 0 in stance
  double time_to_liftoff = 0.0;   // s, infinite when standing and no walk is pending
  double stance_duration = 0.0;   // s, of the walking gait in effect or last/next used
  double swing_duration = 0.0;    // s, same
};

/// Contact schedule with gait switching (see the file comment). Everything but Setup() and
/// Validate() is allocation-free.
class GaitScheduler {
 public:
  GaitScheduler() = default;
  /// Validates the library (throws ConfigError) and starts standing at time t.
  explicit GaitScheduler(const GaitLibrary& library, double t = 0.0) { Setup(library, t); }
  void Setup(const GaitLibrary& library, double t = 0.0);

  /// Requests a gait from time t on; returns false (and changes nothing) for an unknown name.
  bool RequestGait(std::string_view name, double t);
  /// Requests gait `id` at time t. first_swing_leg (-1: the library's) is used when starting
  /// from standing.
  void RequestGait(GaitId id, double t, int first_swing_leg = -1);
  /// Commits a pending switch whose time has come. Call once per tick with the current time.
  void Update(double t);

  /// The gait in effect at time t (the pending one from its switch time on).
  GaitId GaitAt(double t) const;
  /// The contact schedule in effect at time t.
  const ContactSchedule& ScheduleAt(double t) const;
  /// Scheduled contact of `leg` at time t.
  bool InContact(int leg, double t) const { return ScheduleAt(t).InContact(leg, t); }
  /// Phases and timing of `leg` at time t.
  LegPhase PhaseOf(int leg, double t) const;
  /// Fills sigma[leg][k] = InContact(leg, t + k dt), k < steps (<= kMaxHorizon), and
  /// out->horizon = steps; sigma_o is left alone (LoadSchedule fills it).
  void FillHorizon(double t, double dt, int steps, HorizonSchedule* out) const;

  /// Gait currently committed, and the pending switch if any.
  GaitId current_gait() const { return current_; }
  bool switch_pending() const { return pending_.has_value(); }
  std::optional<GaitId> pending_gait() const { return pending_; }
  double switch_time() const { return switch_time_; }
  /// True while the committed gait is step_in_place.
  bool stepping_in_place() const { return current_ == GaitId::kStepInPlace; }
  const GaitLibrary& library() const { return library_; }

 private:
  // the walking gait used for durations when standing (the pending or the last one)
  const GaitConfig& DurationGait(double t) const;

  GaitLibrary library_;
  GaitId current_ = GaitId::kStanding;
  ContactSchedule current_schedule_;
  std::optional<GaitId> pending_;
  ContactSchedule pending_schedule_;
  double switch_time_ = 0.0;
  GaitId last_walking_ = GaitId::kWalk;
};

}  // namespace hector::gait
