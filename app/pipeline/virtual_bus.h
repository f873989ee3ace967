// The bench's side of the firmware's ImuBus: I2C transactions to the virtual LSM6DS3 at its address. A transaction to
// another address is not acknowledged, as on a real bus.
#pragma once

#include "estimators/imu_bus.h"
#include "sensors/lsm6ds3.h"

namespace imubench {

struct VirtualBus {
  Lsm6ds3Chip* chip = nullptr;
  uint8_t address = 0x6A;

  ImuBus bus() {
    ImuBus b;
    b.context = this;
    b.write = [](void* ctx, uint8_t addr, uint8_t reg, uint8_t value) {
      auto* self = static_cast<VirtualBus*>(ctx);
      if (addr != self->address) return false;
      self->chip->registers().write(reg, value);
      return true;
    };
    b.read = [](void* ctx, uint8_t addr, uint8_t reg, uint8_t n, uint8_t* buf) {
      auto* self = static_cast<VirtualBus*>(ctx);
      if (addr != self->address) return false;
      self->chip->registers().read(reg, n, buf);
      return true;
    };
    return b;
  }
};

}  // namespace imubench
