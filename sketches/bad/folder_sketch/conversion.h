// conversion.h - folder_sketch's helper module (compiled as its own translation unit, conversion.cpp).
#ifndef FOLDER_SKETCH_CONVERSION_H
#define FOLDER_SKETCH_CONVERSION_H

struct Angles {
  float roll;   // degrees, choice N°1: atan2(ay, sqrt(ax² + az²))
  float pitch;  // degrees, choice N°1: atan2(-ax, az)
};

Angles anglesChoix1(float ax, float ay, float az);

#endif
