/*
 * too_big_ram - intentional failure: a global array of 2,100 bytes (a student buffering samples) on a chip with
 * 2,048 bytes of SRAM. It compiles and links into flash, but .data + .bss (≈ 2,100 + Serial's ≈ 180 bytes) exceed
 * 2,048: the IDE refuses it ("Not enough memory"; its size check compares data + bss with 2,048), and avr-ld already
 * fails: "address 0x800b19 of sketch.elf section `.bss' is not within region `data'" (the data region of the
 * ATmega328P ends at 0x800900). It must never be run.
 */
#include "LSM6DS3.h"
#include "Wire.h"

#define N 1050

LSM6DS3 imu(I2C_MODE, 0x6A);
int16_t echantillons[N];   // 2 x 1050 = 2100 bytes
int n = 0;

void setup() {
  Serial.begin(115200);
  imu.begin();
}

void loop() {
  echantillons[n] = imu.readRawGyroZ();
  n++;
  if (n == N) {
    long somme = 0;
    for (int i = 0; i < N; i++) somme += echantillons[i];
    Serial.println(somme / N);
    n = 0;
  }
}
