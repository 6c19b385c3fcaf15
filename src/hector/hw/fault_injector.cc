#include "hector/hw/fault_injector.h"

#include <algorithm>

#include "hector/common/error.h"

namespace hector::hw {

FaultInjector::FaultInjector(const LinkFaultConfig& config)
    : config_(config),
      rng_(static_cast<std::uint64_t>(config.seed)),
      slots_(static_cast<std::size_t>(std::max(config.max_held, 1))),
      window_started_(config.outages.size(), false) {
  for (Slot& slot : slots_) slot.bytes.resize(kMaxDatagram);
}

bool FaultInjector::Chance(double p) {
  // one draw per question, whatever p is, so the sequence of draws does not depend on rates
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
  return u < p;
}

bool FaultInjector::InOutage(double now) const {
  if (now >= outage_start_ && now < outage_end_) return true;
  for (const OutageWindow& w : config_.outages) {
    if (now >= w.t && now < w.t + w.duration) return true;
  }
  return false;
}

void FaultInjector::StartOutage(double t, double duration) {
  outage_start_ = t;
  outage_end_ = t + duration;
  ++counts_.outages;
}

void FaultInjector::DropNext(int count) {
  burst_left_ = std::max(burst_left_, count);
  ++counts_.bursts;
}

void FaultInjector::CorruptNext(int count) { corrupt_next_ += count; }
void FaultInjector::DuplicateNext(int count) { duplicate_next_ += count; }
void FaultInjector::ReorderNext(int count) { reorder_next_ += count; }

void FaultInjector::DelayNext(int count, double delay) {
  delay_next_ = count;
  delay_next_amount_ = delay;
}

void FaultInjector::Push(std::span<const std::uint8_t> datagram, double now) {
  ++counts_.offered;
  // the draws of this datagram, always all of them (deterministic for a seed)
  const bool random_loss = Chance(config_.loss_probability);
  const bool burst_start = Chance(config_.burst_probability);
  const bool reorder = Chance(config_.reorder_probability);
  const bool duplicate = Chance(config_.duplicate_probability);
  const bool corrupt = Chance(config_.corrupt_probability);
  const double jitter = std::uniform_real_distribution<double>(0.0, 1.0)(rng_) * config_.jitter;

  // outages: scheduled windows count once, when first hit
  for (std::size_t i = 0; i < config_.outages.size(); ++i) {
    const OutageWindow& w = config_.outages[i];
    if (!window_started_[i] && now >= w.t && now < w.t + w.duration) {
      window_started_[i] = true;
      ++counts_.outages;
    }
  }
  if (InOutage(now)) {
    ++counts_.dropped_outage;
    return;
  }
  // loss: a burst in progress, a new burst, or a single random loss
  if (burst_left_ == 0 && burst_start) {
    burst_left_ = config_.burst_length;
    ++counts_.bursts;
  }
  if (burst_left_ > 0) {
    --burst_left_;
    ++counts_.dropped_burst;
    return;
  }
  if (random_loss) {
    ++counts_.dropped_random;
    return;
  }
  // delay, reordering, corruption, duplication
  double delay = config_.delay + jitter;
  if (delay_next_ > 0) {
    --delay_next_;
    delay += delay_next_amount_;
  }
  if (reorder || reorder_next_ > 0) {
    if (reorder_next_ > 0) --reorder_next_;
    delay += config_.reorder_delay;
    ++counts_.reordered;
  }
  if (delay > 0.0) ++counts_.delayed;
  const bool do_corrupt = corrupt || corrupt_next_ > 0;
  if (corrupt_next_ > 0) --corrupt_next_;
  if (do_corrupt) ++counts_.corrupted;
  Hold(datagram, now + delay, do_corrupt);
  if (duplicate || duplicate_next_ > 0) {
    if (duplicate_next_ > 0) --duplicate_next_;
    ++counts_.duplicated;
    Hold(datagram, now + delay, do_corrupt);
  }
}

void FaultInjector::Hold(std::span<const std::uint8_t> datagram, double due, bool corrupt) {
  auto free_slot =
      std::find_if(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.used; });
  if (free_slot == slots_.end()) {
    ++counts_.dropped_overflow;
    return;
  }
  Slot& slot = *free_slot;
  slot.used = true;
  slot.due = due;
  slot.order = next_order_++;
  slot.size = std::min(datagram.size(), kMaxDatagram);
  std::copy_n(datagram.begin(), slot.size, slot.bytes.begin());
  if (corrupt && slot.size > 0) {
    // xor a non-zero value into corrupt_bytes random bytes
    std::uniform_int_distribution<std::size_t> at(0, slot.size - 1);
    std::uniform_int_distribution<int> value(1, 255);
    for (int i = 0; i < config_.corrupt_bytes; ++i) {
      slot.bytes[at(rng_)] ^= static_cast<std::uint8_t>(value(rng_));
    }
  }
  ++held_;
}

std::size_t FaultInjector::Pop(double now, std::span<std::uint8_t> out) {
  HECTOR_DEMAND(out.size() >= kMaxDatagram);
  Slot* next = nullptr;
  for (Slot& slot : slots_) {
    if (!slot.used || slot.due > now) continue;
    if (next == nullptr || slot.due < next->due ||
        (slot.due == next->due && slot.order < next->order)) {
      next = &slot;
    }
  }
  if (next == nullptr) return 0;
  std::copy_n(next->bytes.begin(), next->size, out.begin());
  next->used = false;
  --held_;
  ++counts_.released;
  return next->size;
}

void SensorFaultInjector::StartImuSpike(double t, double duration, const Vec3& gyro_offset_B,
                                        const Vec3& accel_offset_B) {
  imu_ = {t, t + duration};
  gyro_offset_B_ = gyro_offset_B;
  accel_offset_B_ = accel_offset_B;
  ++started_[static_cast<int>(SensorFaultKind::kImuSpike)];
}

void SensorFaultInjector::StartImuSpike(double t, double duration) {
  StartImuSpike(t, duration, Vec3::Constant(config_.imu_spike_gyro),
                Vec3::Constant(config_.imu_spike_accel));
}

void SensorFaultInjector::StartStuckEncoder(int joint, double t, double duration) {
  HECTOR_DEMAND(joint >= 0 && joint < kMaxJoints);
  stuck_[joint] = {t, t + duration};
  stuck_captured_[joint] = false;
  ++started_[static_cast<int>(SensorFaultKind::kStuckEncoder)];
}

void SensorFaultInjector::StartVelocityGlitch(int joint, double t, double duration,
                                              double qd_offset) {
  HECTOR_DEMAND(joint >= 0 && joint < kMaxJoints);
  glitch_[joint] = {t, t + duration};
  glitch_offset_[joint] = qd_offset;
  ++started_[static_cast<int>(SensorFaultKind::kVelocityGlitch)];
}

void SensorFaultInjector::StartVelocityGlitch(int joint, double t, double duration) {
  StartVelocityGlitch(joint, t, duration, config_.velocity_glitch);
}

void SensorFaultInjector::StartTorqueLoss(int joint, double t, double duration) {
  HECTOR_DEMAND(joint >= 0 && joint < kMaxJoints);
  torque_loss_[joint] = {t, t + duration};
  ++started_[static_cast<int>(SensorFaultKind::kTorqueLoss)];
}

void SensorFaultInjector::Apply(double now, StateMessage* state) {
  if (imu_.Contains(now)) {
    state->imu.gyro_B += gyro_offset_B_;
    state->imu.accel_B += accel_offset_B_;
    ++applied_[static_cast<int>(SensorFaultKind::kImuSpike)];
  }
  bool stuck = false;
  bool glitch = false;
  for (int j = 0; j < kMaxJoints; ++j) {
    if (stuck_[j].Contains(now)) {
      // hold the first reading of the fault
      if (!stuck_captured_[j]) {
        stuck_q_[j] = state->joints.q[j];
        stuck_captured_[j] = true;
      }
      state->joints.q[j] = stuck_q_[j];
      state->joints.qd[j] = 0.0;
      stuck = true;
    }
    if (glitch_[j].Contains(now)) {
      state->joints.qd[j] += glitch_offset_[j];
      glitch = true;
    }
  }
  if (stuck) ++applied_[static_cast<int>(SensorFaultKind::kStuckEncoder)];
  if (glitch) ++applied_[static_cast<int>(SensorFaultKind::kVelocityGlitch)];
}

void SensorFaultInjector::Apply(double now, CommandMessage* command) {
  bool lost = false;
  for (int j = 0; j < kMaxJoints; ++j) {
    if (!torque_loss_[j].Contains(now)) continue;
    command->command.tau_ff[j] = 0.0;
    command->command.kp[j] = 0.0;
    command->command.kd[j] = 0.0;
    lost = true;
  }
  if (lost) ++applied_[static_cast<int>(SensorFaultKind::kTorqueLoss)];
}

void SensorFaultInjector::ApplyToTorque(double now, JointVector* tau) {
  bool lost = false;
  for (int j = 0; j < kMaxJoints; ++j) {
    if (!torque_loss_[j].Contains(now)) continue;
    (*tau)[j] = 0.0;
    lost = true;
  }
  if (lost) ++applied_[static_cast<int>(SensorFaultKind::kTorqueLoss)];
}

bool SensorFaultInjector::Active(SensorFaultKind kind, double now) const {
  const auto any = [now](const std::array<Window, kMaxJoints>& windows) {
    return std::any_of(windows.begin(), windows.end(),
                       [now](const Window& w) { return w.Contains(now); });
  };
  switch (kind) {
    case SensorFaultKind::kImuSpike:
      return imu_.Contains(now);
    case SensorFaultKind::kStuckEncoder:
      return any(stuck_);
    case SensorFaultKind::kVelocityGlitch:
      return any(glitch_);
    case SensorFaultKind::kTorqueLoss:
      return any(torque_loss_);
  }
  return false;
}

}  // namespace hector::hw
