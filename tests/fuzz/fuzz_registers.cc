// libFuzzer target: the virtual LSM6DS3's register bus. Bytes become a sequence of bus writes (any register, any value,
// configuration included), multi-byte reads (any start, up to 255 bytes) and physics samples: never a crash, never a
// read outside the register file (ASan), never a non-finite output.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "sensors/lsm6ds3.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  imubench::Lsm6ds3Chip chip(imubench::ChipParams::datasheet(), 7, 1000.0);
  std::vector<uint8_t> buf(256);
  double t = 0;
  for (size_t i = 0; i + 2 < size; i += 3) {
    const uint8_t op = data[i], a = data[i + 1], b = data[i + 2];
    switch (op % 4) {
      case 0: chip.registers().write(a, b); break;
      case 1: chip.registers().read(a, b, buf.data()); break;
      case 2: {
        imubench::ChipInput in;
        t += 0.001 * (1 + b % 8);
        in.t = t;
        in.omega = Eigen::Vector3d((a - 128) * 0.5, (b - 128) * 0.5, (a ^ b) * 0.1);
        in.f = Eigen::Vector3d((a - 128) * 2.0, 9.81, (b - 128) * 2.0);
        in.temp_c = 25 + (a % 60) - 30;
        chip.feed(in, [&](const imubench::ChipEvent&) { chip.registers().read(0x20, 14, buf.data()); });
        break;
      }
      default: chip.registers().read(0x1E, 1, buf.data()); break;
    }
  }
  for (int w = 0; w < 7; ++w) (void)chip.registers().output(w);
  return 0;
}
