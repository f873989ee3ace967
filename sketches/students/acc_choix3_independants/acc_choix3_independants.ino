/*
 * acc_choix3_independants - tilt from the accelerometer, the course's choice N°3 (§8.3, annex §18.2.6): roll and pitch
 * measured independently, each against the horizontal plane:
 *   roll  = atan2(ay, sqrt(ax² + az²))
 *   pitch = atan2(-ax, sqrt(ay² + az²))     (the course's §8.3 prints +ax; the minus keeps pitch > 0 nose-down as in
 *                                            choices 1 and 2, so the three agree on a single-axis tilt)
 * Both lie in [-90°, 90°]. Also prints the tilt of Z from the vertical and |a| (≈ 1 g at rest).
 * English labels, 115200 baud, 5 lines per second.
 *
 * Scenarios: verification_table, rig_sweep, wedge_45 / 60 / 75 / 90.
 * A correct run prints "Roll = r deg, Pitch = p deg, Tilt = t deg, |a| = n g":
 *   - static_flat: Roll ≈ 0, Pitch ≈ 0, Tilt ≈ 0, |a| ≈ 1.00
 *   - wedge_45: f = g(-sin45°, 0, cos45°) -> Roll = 0, Pitch = atan2(sin45, 1·cos45) = 45, Tilt = 45
 *   - wedge_90 -> Pitch = 90, Roll = atan2(0, 1) = 0, Tilt = 90
 *   - on the rig with roll φ and pitch θ together (rig_sweep's combined moves), f = g(-cosφ sinθ, sinφ, cosφ cosθ):
 *     Roll3 = atan2(sinφ, √(cos²φ sin²θ + cos²φ cos²θ)) = φ, Pitch3 = atan2(cosφ sinθ, √(sin²φ + cos²φ cos²θ)) ≠ θ
 *     (e.g. φ = 45°, θ = -30° gives Pitch3 = -20.7°) - choice 3 is not the rig's convention.
 *   Tolerance ±2° (seed 1, uncalibrated bias), ±7° any seed; |a| within ±0.05 g (1 % scale + 40 mg bias, 1σ).
 * Convention: choice3.
 */
#include <Wire.h>
#include <LSM6DS3.h>

LSM6DS3 myIMU(I2C_MODE, 0x6A);

void setup() {
  Serial.begin(115200);
  while (myIMU.begin() != 0) {
    Serial.println("IMU not found, retrying");
    delay(1000);
  }
}

void loop() {
  float ax = myIMU.readFloatAccelX();
  float ay = myIMU.readFloatAccelY();
  float az = myIMU.readFloatAccelZ();

  float roll = degrees(atan2(ay, sqrt(ax * ax + az * az)));
  float pitch = degrees(atan2(-ax, sqrt(ay * ay + az * az)));
  float norm = sqrt(ax * ax + ay * ay + az * az);
  float tilt = degrees(acos(constrain(az / norm, -1.0, 1.0)));

  Serial.print("Roll = "); Serial.print(roll, 1);
  Serial.print(" deg, Pitch = "); Serial.print(pitch, 1);
  Serial.print(" deg, Tilt = "); Serial.print(tilt, 1);
  Serial.print(" deg, |a| = "); Serial.print(norm, 2); Serial.println(" g");
  delay(200);
}
