/*
 * cli_while1 - robustness: after 1 s of normal output the loop disables interrupts and spins: cli(); while(1);
 * millis() stops, the UART's interrupt-driven buffer is never drained (whatever is still in it is lost), the MCU is
 * dead until a reset. A bench must keep its own clock (the simulated time goes on) and report the silence.
 * Expected serial output: "compte 1" ... "compte 10" (every 100 ms), each flushed, then nothing ever again.
 */
int compte = 0;

void setup() {
  Serial.begin(115200);
}

void loop() {
  compte++;
  Serial.print("compte ");
  Serial.println(compte);
  Serial.flush();
  delay(100);
  if (compte >= 10) {
    cli();
    while (1);
  }
}
