/*
 * stack_overflow - robustness: unbounded recursion. Each call keeps a 16-byte local array (volatile, so neither the
 * array nor the recursion can be optimised into a loop) and prints its depth every 10 levels. The stack grows down
 * from the top of the 2 KiB SRAM through .bss/.data (the UART's buffers, Serial's state) and then into the I/O
 * registers: the output becomes garbage and the MCU ends up resetting, hanging or running wild - there is no stack
 * guard on an AVR.
 * Expected serial output: "profondeur 10", "profondeur 20", ... up to roughly 60-90 (about 2 KiB / (16 + ~6) bytes
 * per frame), then corrupted text or nothing, possibly a restart ("début" again). What a bench must show: no crash
 * of the bench itself, and the output stops or degrades (it must not invent data).
 */
int descendre(int n) {
  volatile char pile[16];
  pile[0] = (char)n;
  if (n % 10 == 0) {
    Serial.print("profondeur ");
    Serial.println(n);
    Serial.flush();
  }
  return descendre(n + 1) + pile[0];
}

void setup() {
  Serial.begin(115200);
  Serial.println("début");
}

void loop() {
  Serial.println(descendre(1));
}
