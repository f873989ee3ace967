/*
 * rgb_lcd.h - the Grove LCD RGB Backlight (a 16x2 HD44780-compatible character display on I2C at 0x3E and a PCA9633
 * RGB LED driver at 0x62), with the interface of Seeed's Grove_LCD_RGB_Backlight Arduino library (class rgb_lcd),
 * which the course's sketches use:
 *
 *     #include <Wire.h>
 *     #include "rgb_lcd.h"
 *     rgb_lcd lcd;
 *     void setup() { lcd.begin(16, 2); lcd.setRGB(0, 128, 255); lcd.print("ROULIS"); }
 *     void loop()  { lcd.setCursor(0, 1); lcd.print(angle, 1); }
 *
 * Clean-room implementation (imubench), written from the documented API, the HD44780 instruction set and the PCA9633
 * datasheet. The class derives from Arduino's Print, so every print()/println() overload works.
 *
 * Bytes on the bus, one I2C transfer each (beginTransmission, the bytes, endTransmission):
 *   text controller 0x3E: {0x80, instruction} (control byte: Co = 1, RS = 0) and {0x40, character...} (RS = 1);
 *   PCA9633 0x62: {register, value} (control byte = register address, no auto-increment).
 * Only the v4 board (PCA9633 at 0x62) is driven; the v5 board's different LED chip at 0x30 is not supported.
 */
#ifndef IMUBENCH_COMPAT_RGB_LCD_H
#define IMUBENCH_COMPAT_RGB_LCD_H

#include <inttypes.h>

#include <Print.h>
#include <Wire.h>

/* 7-bit I2C addresses */
#define LCD_ADDRESS (0x7c >> 1)    /* 0x3E: text controller */
#define RGB_ADDRESS (0xc4 >> 1)    /* 0x62: PCA9633 backlight (v4 board) */
#define RGB_ADDRESS_V5 (0x30)      /* the v5 board's backlight chip (not driven by this implementation) */

/* Colours for setColor() */
#define WHITE 0
#define RED 1
#define GREEN 2
#define BLUE 3

/* PCA9633 registers */
#define REG_MODE1 0x00
#define REG_MODE2 0x01
#define REG_BLUE 0x02  /* PWM0 */
#define REG_GREEN 0x03 /* PWM1 */
#define REG_RED 0x04   /* PWM2 */
#define REG_PWM3 0x05
#define REG_GRPPWM 0x06  /* group duty cycle (blinking: on-time ratio) */
#define REG_GRPFREQ 0x07 /* group blinking period, (value + 1) / 24 s */
#define REG_OUTPUT 0x08  /* LEDOUT: 2 bits per output */
#define REG_ONLY 0x02    /* the first PWM register */

/* HD44780 instructions */
#define LCD_CLEARDISPLAY 0x01
#define LCD_RETURNHOME 0x02
#define LCD_ENTRYMODESET 0x04
#define LCD_DISPLAYCONTROL 0x08
#define LCD_CURSORSHIFT 0x10
#define LCD_FUNCTIONSET 0x20
#define LCD_SETCGRAMADDR 0x40
#define LCD_SETDDRAMADDR 0x80

/* Entry mode flags */
#define LCD_ENTRYRIGHT 0x00
#define LCD_ENTRYLEFT 0x02
#define LCD_ENTRYSHIFTINCREMENT 0x01
#define LCD_ENTRYSHIFTDECREMENT 0x00

/* Display control flags */
#define LCD_DISPLAYON 0x04
#define LCD_DISPLAYOFF 0x00
#define LCD_CURSORON 0x02
#define LCD_CURSOROFF 0x00
#define LCD_BLINKON 0x01
#define LCD_BLINKOFF 0x00

/* Cursor / display shift flags */
#define LCD_DISPLAYMOVE 0x08
#define LCD_CURSORMOVE 0x00
#define LCD_MOVERIGHT 0x04
#define LCD_MOVELEFT 0x00

/* Function set flags */
#define LCD_8BITMODE 0x10
#define LCD_4BITMODE 0x00
#define LCD_2LINE 0x08
#define LCD_1LINE 0x00
#define LCD_5x10DOTS 0x04
#define LCD_5x8DOTS 0x00

class rgb_lcd : public Print {
  public:
    rgb_lcd();

    /* Starts the bus (wire.begin()), runs the controller's initialisation (function set 4 times with the datasheet's
       waits, display on without cursor or blink, clear, entry mode left-to-right) and the backlight's (normal mode,
       outputs under PWM and group control, white). charsize LCD_5x10DOTS only applies to a 1-row display. */
    void begin(uint8_t cols, uint8_t rows, uint8_t charsize = LCD_5x8DOTS, TwoWire& wire = Wire);

    void clear();  /* clears and homes; waits 2 ms */
    void home();   /* cursor to (0, 0), undoes shifts; waits 2 ms */

    void noDisplay();
    void display();
    void noBlink();
    void blink();
    void noCursor();
    void cursor();
    void scrollDisplayLeft();
    void scrollDisplayRight();
    void leftToRight();
    void rightToLeft();
    void autoscroll();
    void noAutoscroll();

    /* Custom character location 0..7 from 8 rows of 5 bits. Leaves the controller addressing CGRAM: call
       setCursor() or clear() before printing again. */
    void createChar(uint8_t location, uint8_t charmap[]);
    /* Row 0 is DDRAM 0x00 + col, any other row 0x40 + col. */
    void setCursor(uint8_t col, uint8_t row);

    /* One character: {0x40, value}. Returns 1. */
    virtual size_t write(uint8_t value);
    using Print::write;
    /* One instruction: {0x80, value}. */
    void command(uint8_t value);

    /* Backlight */
    void setReg(uint8_t addr, uint8_t data); /* one PCA9633 register */
    void setRGB(unsigned char r, unsigned char g, unsigned char b);
    void setPWM(unsigned char color, unsigned char pwm); /* color = a PWM register: REG_RED, REG_GREEN, REG_BLUE */
    void setColor(unsigned char color);                  /* WHITE, RED, GREEN, BLUE; others ignored */
    void setColorAll() { setRGB(0, 0, 0); }              /* all channels 0 (backlight off) */
    void setColorWhite() { setRGB(255, 255, 255); }
    void blinkLED(void);   /* the backlight blinks: 1 s period, half on */
    void noBlinkLED(void); /* steady backlight again */

  private:
    void send(uint8_t address, uint8_t first, uint8_t second);

    TwoWire* _wire;
    uint8_t _displayfunction;
    uint8_t _displaycontrol;
    uint8_t _displaymode;
};

#endif
