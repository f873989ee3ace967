/*
 * floods_uart - robustness: prints in a tight loop at 115200 baud with no delay, so the UART is busy 100 % of the
 * time (11,520 bytes/s; Serial.print blocks whenever its 64-byte buffer is full). Every line has the course's shape,
 * so a parser has to keep up: "| ROULIS Acc = 12° | TANGAGE Acc = -3° | n = 123456".
 * The angles are fake (a counter), the IMU is not read.
 * Expected serial output: ≈ 11,520 bytes per simulated second (baud / 10, 8N1), lines of 49 to 58 bytes (the ° is
 * 2 bytes in UTF-8): ≈ 200-230 lines/s; n counts up by 1 per line with no gap; ROULIS = n % 181 - 90,
 * TANGAGE = 180 - n % 361.
 */
unsigned long n = 0;

void setup() {
  Serial.begin(115200);
}

void loop() {
  Serial.print("| ROULIS Acc = ");
  Serial.print((long)(n % 181) - 90);
  Serial.print("° | TANGAGE Acc = ");
  Serial.print(180 - (long)(n % 361));
  Serial.print("° | n = ");
  Serial.println(n);
  n++;
}
