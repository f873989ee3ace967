/*
 * rgb_lcd.cpp - see rgb_lcd.h. Clean-room implementation (imubench) of Seeed's rgb_lcd API.
 */
#include "rgb_lcd.h"

#include <Arduino.h>

rgb_lcd::rgb_lcd() : _wire(&Wire), _displayfunction(0), _displaycontrol(0), _displaymode(0) {}

void rgb_lcd::send(uint8_t address, uint8_t first, uint8_t second) {
    _wire->beginTransmission(address);
    _wire->write(first);
    _wire->write(second);
    _wire->endTransmission();
}

void rgb_lcd::command(uint8_t value) { send(LCD_ADDRESS, 0x80, value); }

size_t rgb_lcd::write(uint8_t value) {
    send(LCD_ADDRESS, 0x40, value);
    return 1;
}

void rgb_lcd::setReg(uint8_t addr, uint8_t data) { send(RGB_ADDRESS, addr, data); }

void rgb_lcd::begin(uint8_t cols, uint8_t rows, uint8_t charsize, TwoWire& wire) {
    (void)cols; /* the controller addresses 40 columns per line whatever the glass shows */
    _wire = &wire;
    _wire->begin();

    _displayfunction = LCD_4BITMODE | LCD_1LINE | LCD_5x8DOTS;
    if (rows > 1) _displayfunction |= LCD_2LINE;
    if (charsize != 0 && rows == 1) _displayfunction |= LCD_5x10DOTS;

    /* Power-on wait (> 40 ms after Vcc rises), then function set four times with the datasheet's waits. */
    delayMicroseconds(50000);
    command(LCD_FUNCTIONSET | _displayfunction);
    delayMicroseconds(4500);
    command(LCD_FUNCTIONSET | _displayfunction);
    delayMicroseconds(150);
    command(LCD_FUNCTIONSET | _displayfunction);
    command(LCD_FUNCTIONSET | _displayfunction);

    _displaycontrol = LCD_DISPLAYON | LCD_CURSOROFF | LCD_BLINKOFF;
    display();
    clear();
    _displaymode = LCD_ENTRYLEFT | LCD_ENTRYSHIFTDECREMENT;
    command(LCD_ENTRYMODESET | _displaymode);

    /* Backlight: MODE1 = 0 (oscillator on, no sub-addresses), every output under its PWM register and the group
       control (LEDOUT = 0xFF, needed for blinkLED()), group control = blinking (MODE2.DMBLNK) with the power-on
       GRPPWM/GRPFREQ (steady light), then white. */
    setReg(REG_MODE1, 0x00);
    setReg(REG_OUTPUT, 0xFF);
    setReg(REG_MODE2, 0x20);
    setColorWhite();
}

void rgb_lcd::clear() {
    command(LCD_CLEARDISPLAY);
    delayMicroseconds(2000);
}

void rgb_lcd::home() {
    command(LCD_RETURNHOME);
    delayMicroseconds(2000);
}

void rgb_lcd::setCursor(uint8_t col, uint8_t row) {
    command(row == 0 ? (uint8_t)(col | 0x80) : (uint8_t)(col | 0xC0));
}

void rgb_lcd::noDisplay() {
    _displaycontrol &= (uint8_t)~LCD_DISPLAYON;
    command(LCD_DISPLAYCONTROL | _displaycontrol);
}
void rgb_lcd::display() {
    _displaycontrol |= LCD_DISPLAYON;
    command(LCD_DISPLAYCONTROL | _displaycontrol);
}
void rgb_lcd::noCursor() {
    _displaycontrol &= (uint8_t)~LCD_CURSORON;
    command(LCD_DISPLAYCONTROL | _displaycontrol);
}
void rgb_lcd::cursor() {
    _displaycontrol |= LCD_CURSORON;
    command(LCD_DISPLAYCONTROL | _displaycontrol);
}
void rgb_lcd::noBlink() {
    _displaycontrol &= (uint8_t)~LCD_BLINKON;
    command(LCD_DISPLAYCONTROL | _displaycontrol);
}
void rgb_lcd::blink() {
    _displaycontrol |= LCD_BLINKON;
    command(LCD_DISPLAYCONTROL | _displaycontrol);
}

void rgb_lcd::scrollDisplayLeft(void) { command(LCD_CURSORSHIFT | LCD_DISPLAYMOVE | LCD_MOVELEFT); }
void rgb_lcd::scrollDisplayRight(void) { command(LCD_CURSORSHIFT | LCD_DISPLAYMOVE | LCD_MOVERIGHT); }

void rgb_lcd::leftToRight(void) {
    _displaymode |= LCD_ENTRYLEFT;
    command(LCD_ENTRYMODESET | _displaymode);
}
void rgb_lcd::rightToLeft(void) {
    _displaymode &= (uint8_t)~LCD_ENTRYLEFT;
    command(LCD_ENTRYMODESET | _displaymode);
}
void rgb_lcd::autoscroll(void) {
    _displaymode |= LCD_ENTRYSHIFTINCREMENT;
    command(LCD_ENTRYMODESET | _displaymode);
}
void rgb_lcd::noAutoscroll(void) {
    _displaymode &= (uint8_t)~LCD_ENTRYSHIFTINCREMENT;
    command(LCD_ENTRYMODESET | _displaymode);
}

void rgb_lcd::createChar(uint8_t location, uint8_t charmap[]) {
    location &= 0x7;
    command(LCD_SETCGRAMADDR | (uint8_t)(location << 3));
    /* One transfer: the data control byte, then the 8 rows (the controller stays in data mode after Co = 0). */
    _wire->beginTransmission(LCD_ADDRESS);
    _wire->write((uint8_t)0x40);
    for (uint8_t i = 0; i < 8; ++i) _wire->write(charmap[i]);
    _wire->endTransmission();
}

void rgb_lcd::setRGB(unsigned char r, unsigned char g, unsigned char b) {
    setReg(REG_RED, r);
    setReg(REG_GREEN, g);
    setReg(REG_BLUE, b);
}

void rgb_lcd::setPWM(unsigned char color, unsigned char pwm) { setReg(color, pwm); }

void rgb_lcd::setColor(unsigned char color) {
    switch (color) {
        case WHITE: setRGB(255, 255, 255); break;
        case RED: setRGB(255, 0, 0); break;
        case GREEN: setRGB(0, 255, 0); break;
        case BLUE: setRGB(0, 0, 255); break;
        default: break;
    }
}

void rgb_lcd::blinkLED(void) {
    /* Group blinking: period (0x17 + 1) / 24 Hz = 1 s, on for 0x7F / 256 of it. */
    setReg(REG_GRPFREQ, 0x17);
    setReg(REG_GRPPWM, 0x7F);
}

void rgb_lcd::noBlinkLED(void) {
    setReg(REG_GRPFREQ, 0x00);
    setReg(REG_GRPPWM, 0xFF);
}
