/*
 * potentiometres_boutons - the rig's potentiometers (A0 roll, A1 pitch) and its two buttons (D4, D5 to ground,
 * INPUT_PULLUP, as on the ImubenchRig sketch):
 *   D4 = tare: the current pot readings become 0° (the rig must be level when it is pressed),
 *   D5 = toggle the printout between degrees ("potRoll:…,potPitch:…") and raw ADC counts ("A0:…,A1:…").
 * Buttons are read on their falling edge with a 50 ms debounce. Degrees: the rig's -90/+90° points (876/158 counts
 * roll, 161/885 pitch) give the slope; before the first tare the zero is the midpoint of those two points.
 * 20 lines/s, plus a line "tare" or "mode raw" / "mode deg" when a button acts. Serial 9600 baud.
 *
 * Scenarios: rig_sweep or verification_table with firmware.press, e.g.
 *   press: [ { pin: 4, at_s: 2, hold_s: 0.3 }, { pin: 5, at_s: 20, hold_s: 0.3 } ]
 * A correct run prints (pot model: parabola through 875/520/157 and 153/530/880 counts, 0.5 count noise):
 *   - level, before the tare: potRoll ≈ -0.75, potPitch ≈ +1.74 (A0 ≈ 520, A1 ≈ 530)
 *   - after D4 at level: potRoll ≈ 0.00, potPitch ≈ 0.00 (±0.3); at roll +45° then ≈ +45.1 (44.4 + 0.75),
 *     at pitch +45° ≈ +44.3
 *   - after D5: "mode raw" then A0/A1 counts: level 520/530, roll ±90 -> A0 ≈ 157/875, pitch ±90 -> A1 ≈ 880/153
 * Convention: course (the pots are the rig's joint angles); no IMU is read by this sketch.
 */
const int PIN_TARE = 4;
const int PIN_MODE = 5;
const float ROLL_DEG_PER_COUNT = 180.0 / (158 - 876);
const float PITCH_DEG_PER_COUNT = 180.0 / (885 - 161);

float rollZero = (876 + 158) / 2.0;
float pitchZero = (161 + 885) / 2.0;
bool rawMode = false;
int lastTare = HIGH, lastMode = HIGH;
unsigned long lastEdge = 0, lastPrint = 0;

void setup() {
  Serial.begin(9600);
  pinMode(PIN_TARE, INPUT_PULLUP);
  pinMode(PIN_MODE, INPUT_PULLUP);
}

void loop() {
  int a0 = analogRead(A0);
  int a1 = analogRead(A1);
  int tare = digitalRead(PIN_TARE);
  int mode = digitalRead(PIN_MODE);

  if (millis() - lastEdge > 50) {
    if (tare == LOW && lastTare == HIGH) {
      rollZero = a0;
      pitchZero = a1;
      Serial.println("tare");
      lastEdge = millis();
    }
    if (mode == LOW && lastMode == HIGH) {
      rawMode = !rawMode;
      Serial.println(rawMode ? "mode raw" : "mode deg");
      lastEdge = millis();
    }
  }
  lastTare = tare;
  lastMode = mode;

  if (millis() - lastPrint >= 50) {
    lastPrint = millis();
    if (rawMode) {
      Serial.print("A0:"); Serial.print(a0);
      Serial.print(",A1:"); Serial.println(a1);
    } else {
      Serial.print("potRoll:"); Serial.print((a0 - rollZero) * ROLL_DEG_PER_COUNT);
      Serial.print(",potPitch:"); Serial.println((a1 - pitchZero) * PITCH_DEG_PER_COUNT);
    }
  }
}
