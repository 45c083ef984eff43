//! The paper's speed controller for the slowly increasing steer: a
//! proportional torque on the rear axle, split between the rear wheels so
//! that both deliver the same power (the slower inner wheel gets more torque).

use super::data::ControllerArm;

/// Rear-wheel torques (left, right), N·m, for the desired speed `target`,
/// the CG forward speed `speed` and the yaw rate `yaw_rate` (rad/s, ISO:
/// positive turning left). Total `K·(target − speed)`, never braking;
/// `T_rl·V_rl = T_rr·V_rr` with `V_rl,rr = speed ∓ yaw_rate·arm`.
pub fn rear_torques(gain: f64, target: f64, speed: f64, yaw_rate: f64, arm: f64) -> [f64; 2] {
    let total = (gain * (target - speed)).max(0.0);
    let v_left = speed - yaw_rate * arm;
    let v_right = speed + yaw_rate * arm;
    let sum = v_left + v_right;
    if sum <= 0.0 || v_left <= 0.0 || v_right <= 0.0 {
        return [total / 2.0, total / 2.0];
    }
    [total * v_right / sum, total * v_left / sum]
}

/// The lever of the wheel-speed estimate: √(b² + c²) (paper) or c = t/2.
pub fn arm_length(arm: ControllerArm, cg_to_rear: f64, track: f64) -> f64 {
    let c = track / 2.0;
    match arm {
        ControllerArm::Paper => cg_to_rear.hypot(c),
        ControllerArm::HalfTrack => c,
    }
}
