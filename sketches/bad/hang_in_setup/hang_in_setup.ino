/*
 * hang_in_setup - robustness: setup() never returns. It prints one line, then spins forever in while(1); with
 * interrupts on (millis() keeps counting, the UART drains its buffer). loop() is never reached.
 * Expected serial output: exactly "setup: avant while(1)\r\n", then nothing, for the whole run.
 * A bench must neither hang itself nor wait for a line that never comes (timeout, then report "no data").
 */
void setup() {
  Serial.begin(115200);
  Serial.println("setup: avant while(1)");
  while (1);
}

void loop() {
  Serial.println("jamais affiché");
}
