/*
 * jump_to_zero - robustness: every 2 s the sketch calls a null function pointer, i.e. jumps to address 0 (the reset
 * vector) the way a corrupted pointer does: the code restarts from the beginning WITHOUT a hardware reset (registers,
 * timers and the UART keep part of their state; the C runtime re-initialises RAM and re-runs setup()). The pointer is
 * volatile so the compiler cannot drop the call (a call through a known-null pointer is undefined behaviour).
 * The inline-assembly equivalent would be asm volatile("jmp 0").
 * Expected serial output: "démarrage" then "tic 1" ... "tic 4" (every 500 ms), then again "démarrage", "tic 1" ...:
 * the counter never exceeds 4 and "démarrage" appears once every ≈ 2 s of simulated time.
 */
void (*volatile redemarrer)(void) = 0;
int tics = 0;

void setup() {
  Serial.begin(115200);
  Serial.println("démarrage");
}

void loop() {
  delay(500);
  tics++;
  Serial.print("tic ");
  Serial.println(tics);
  if (tics >= 4) {
    Serial.flush();
    redemarrer();
  }
}
