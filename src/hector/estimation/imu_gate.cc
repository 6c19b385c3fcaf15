#include "hector/estimation/imu_gate.h"

namespace hector::estimation {
namespace {

// one sensor: accept, or replace with the last accepted value while the hold lasts
bool GateOne(double dt, double jump, double max_hold_s, Vec3* last, double* held_s,
             Vec3* sample) {
  const bool outlier = (*sample - *last).cwiseAbs().maxCoeff() > jump;
  if (outlier && *held_s + dt <= max_hold_s + 1e-12) {
    *held_s += dt;
    *sample = *last;
    return true;
  }
  *held_s = 0.0;
  *last = *sample;
  return false;
}

}  // namespace

void ImuGate::Filter(double dt, Vec3* gyro_B, Vec3* accel_B) {
  gyro_replaced_ = accel_replaced_ = false;
  if (!config_.enabled) return;
  if (!have_) {
    have_ = true;
    gyro_ = *gyro_B;
    accel_ = *accel_B;
    return;
  }
  gyro_replaced_ = GateOne(dt, config_.gyro_jump, config_.max_hold_s, &gyro_, &gyro_held_s_,
                           gyro_B);
  accel_replaced_ = GateOne(dt, config_.accel_jump, config_.max_hold_s, &accel_,
                            &accel_held_s_, accel_B);
  replaced_ += (gyro_replaced_ ? 1 : 0) + (accel_replaced_ ? 1 : 0);
}

}  // namespace hector::estimation
