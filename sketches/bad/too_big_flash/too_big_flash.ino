/*
 * too_big_flash - intentional failure: two tables in flash (PROGMEM) of 17,000 bytes each, both used, so the program
 * needs more than 34,000 bytes of flash - more than the Uno's 32,256 bytes (32 KiB minus the 512-byte bootloader),
 * and more than the ATmega328P's 32,768. (One table cannot simply be made 40,000 bytes: avr-gcc limits an object to
 * 32,767 bytes, which would be a compile error, not a size error.)
 * It must compile (syntax check passes) and fail at the size step: the linker reports
 *   "region `text' overflowed by N bytes" (N ≈ 3,600: 34,000 + ≈ 2,350 bytes of code and vectors - 32,768; the
 *   Uno's 32,256 is exceeded by ≈ 4,100), and the IDE says
 *   "Sketch too big; see https://support.arduino.cc/hc/en-us/articles/360013825179 for tips on reducing it."
 */
#include <avr/pgmspace.h>

#define TAILLE 17000

const uint8_t table_a[TAILLE] PROGMEM = { 1, 2, 3 };
const uint8_t table_b[TAILLE] PROGMEM = { 4, 5, 6 };

void setup() {
  Serial.begin(115200);
}

void loop() {
  static uint16_t i = 0;
  uint8_t a = pgm_read_byte(&table_a[i]);
  uint8_t b = pgm_read_byte(&table_b[i]);
  Serial.println(a + b);
  i = (i + 1) % TAILLE;
  delay(100);
}
