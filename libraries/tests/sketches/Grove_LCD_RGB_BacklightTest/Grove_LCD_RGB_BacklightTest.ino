// Grove_LCD_RGB_BacklightTest - the Grove LCD RGB Backlight API as the rig's sketch uses it (16x2, roll/pitch on two lines).
#include <Wire.h>
#include "rgb_lcd.h"

rgb_lcd lcd;
byte heart[8] = {0b00000, 0b01010, 0b11111, 0b11111, 0b11111, 0b01110, 0b00100, 0b00000};

void setup() {
  lcd.begin(16, 2);
  lcd.setRGB(0, 128, 255);
  lcd.createChar(0, heart);
  lcd.clear();
  lcd.print("ROULIS");
  lcd.setCursor(0, 1);
  lcd.write((uint8_t)0);
  lcd.print(F(" TANGAGE"));
  lcd.display();
  lcd.noDisplay();
  lcd.display();
  lcd.cursor();
  lcd.noCursor();
  lcd.blink();
  lcd.noBlink();
  lcd.scrollDisplayLeft();
  lcd.scrollDisplayRight();
  lcd.rightToLeft();
  lcd.leftToRight();
  lcd.autoscroll();
  lcd.noAutoscroll();
  lcd.home();
  lcd.setPWM(REG_RED, 100);
  lcd.setColor(RED);
  lcd.setColor(GREEN);
  lcd.setColor(BLUE);
  lcd.setColor(WHITE);
  lcd.setColorAll();
  lcd.setColorWhite();
  lcd.blinkLED();
  lcd.noBlinkLED();
  lcd.command(LCD_CLEARDISPLAY);
}

void loop() {
  static float angle = 0;
  lcd.setCursor(0, 0);
  lcd.print("Acc = ");
  lcd.print(angle, 1);
  lcd.print((char)223);  // degree sign of the HD44780 ROM
  lcd.setCursor(0, 1);
  lcd.print(12);
  lcd.print(' ');
  lcd.println(3.25);
  angle += 0.5;
  delay(100);
}
