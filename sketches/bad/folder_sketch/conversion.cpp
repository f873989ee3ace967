// conversion.cpp - a .cpp file in a sketch folder is compiled as is (no prototypes, no automatic #include): it
// includes Arduino.h itself.
#include <Arduino.h>
#include "conversion.h"

Angles anglesChoix1(float ax, float ay, float az) {
  Angles a;
  a.roll = atan2(ay, sqrt(ax * ax + az * az)) * RAD_TO_DEG;
  a.pitch = atan2(-ax, az) * RAD_TO_DEG;
  return a;
}
