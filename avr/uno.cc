#include "avr/uno.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

extern "C" {
#include <simavr/avr_adc.h>
#include <simavr/avr_ioport.h>
#include <simavr/avr_twi.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_cycle_timers.h>
#include <simavr/sim_elf.h>
#include <simavr/sim_io.h>
#include <simavr/sim_irq.h>
#include <simavr/sim_time.h>
}

namespace imubench::avr {

namespace {
constexpr uint16_t kTwbr = 0xB8, kTwsr = 0xB9;  // ATmega328p data-space addresses

// The TWI modules of the live Unos (their avr_twi_t), for the bus timing below.
std::mutex twi_mu;
std::vector<std::pair<void*, bool*>> twi_modules;  // module, its Uno's "SLA+W just sent" flag

bool* twiFlag(void* param) {
  std::lock_guard<std::mutex> lock(twi_mu);
  for (const auto& m : twi_modules)
    if (m.first == param) return m.second;
  return nullptr;
}
}  // namespace

// One SCL period in CPU cycles from the registers the sketch wrote: 16 + 2 TWBR 4^TWPS (ATmega328p §21.5.2).
static uint32_t twiClockDiv(const avr_t* avr) {
  const uint32_t twbr = avr->data[kTwbr];
  const uint32_t twps = avr->data[kTwsr] & 3u;
  return 16u + 2u * twbr * (1u << (2u * twps));
}

}  // namespace imubench::avr

// simavr 1.6's TWI times its state changes with avr_cycle_timer_register_usec(avr, bits, ...): one bit per microsecond
// whatever TWBR says. After SLA+W it also reports at once, with the status of a data byte (0x28 / 0x30) instead of
// SLA+W's (0x18 ACK / 0x20 NACK), so that a sketch never sees an address NACK on a write (Wire would return 3, not 2).
// This definition takes the library's place (the library calls it through its PLT): for a TWI module it counts bits
// at the configured SCL rate and gives SLA+W its 9 bits and its status; for everything else it is the library's own
// conversion (sim_time.h: cycles = frequency * usec / 1e6).
extern "C" void avr_cycle_timer_register_usec(struct avr_t* avr, uint32_t when, avr_cycle_timer_t timer, void* param) {
  if (bool* sla_w = imubench::avr::twiFlag(param)) {
    auto* twi = static_cast<avr_twi_t*>(param);
    uint32_t bits = when;
    if (*sla_w && bits == 0 && (twi->next_twstate == 0x28 || twi->next_twstate == 0x30)) {
      twi->next_twstate = twi->next_twstate == 0x28 ? 0x18 : 0x20;
      bits = 9;
    }
    *sla_w = false;
    avr_cycle_timer_register(avr, static_cast<avr_cycle_count_t>(bits) * imubench::avr::twiClockDiv(avr), timer, param);
    return;
  }
  avr_cycle_timer_register(avr, avr_usec_to_cycles(avr, when), timer, param);
}

namespace imubench::avr {

struct Uno::Impl {
  Uno* self = nullptr;
  avr_t* avr = nullptr;
  elf_firmware_t fw{};
  avr_io_t* twi_io = nullptr;
  avr_irq_t* twi_in = nullptr;
  avr_irq_t* adc[6] = {};
  std::map<uint8_t, I2cDevice*> devices;
  I2cDevice* selected = nullptr;
  uint8_t selected_addr = 0;
  bool sla_w = false;  // the last message was START + SLA+W (see avr_cycle_timer_register_usec)
  struct PinEvent {
    uint64_t cycle;
    int pin;
    bool high;
  };
  std::vector<PinEvent> pins;  // pending, sorted by cycle
  uint32_t loop_pc = 0, main_pc = 0;  // byte addresses of loop() and main(); 0: no such symbol
  uint64_t loop_entry = 0, starts_at_entry = 0;
  bool in_loop = false;

  void loopEntered() {
    UnoStats& st = self->stats_;
    if (in_loop && st.twi_starts != starts_at_entry) {
      st.loop_busy_cycles += avr->cycle - loop_entry;
      if (st.loop_busy_calls++ == 0) st.loop_busy_first = loop_entry;
      st.loop_busy_last = loop_entry;
    }
    if (!in_loop) st.loop_first_cycle = avr->cycle;
    in_loop = true;
    ++st.loop_calls;
    st.loop_last_cycle = avr->cycle;
    loop_entry = avr->cycle;
    starts_at_entry = st.twi_starts;
  }

  uint32_t clockDiv() const { return twiClockDiv(avr); }

  void reply(uint8_t msg, uint8_t data) {
    avr_raise_irq(twi_in, avr_twi_irq_msg(msg, selected_addr, data));
  }

  static void onTwi(avr_irq_t*, uint32_t value, void* param) {
    auto* impl = static_cast<Impl*>(param);
    Uno* u = impl->self;
    avr_twi_msg_irq_t m;
    m.u.v = value;
    const uint8_t msg = m.u.twi.msg;
    if (msg & TWI_COND_STOP) {
      if (impl->selected) impl->selected->stop();
      impl->selected = nullptr;
    }
    if (msg & TWI_COND_START) {  // START (or repeated START) and the address byte
      ++u->stats_.twi_starts;
      u->stats_.twi_scl_hz = static_cast<uint32_t>(kUnoHz / impl->clockDiv());
      impl->selected_addr = m.u.twi.addr;
      impl->sla_w = (m.u.twi.addr & 1) == 0;
      auto it = impl->devices.find(static_cast<uint8_t>(m.u.twi.addr >> 1));
      impl->selected = it == impl->devices.end() ? nullptr : it->second;
      if (impl->selected && impl->selected->start(m.u.twi.addr & 1)) {
        impl->reply(TWI_COND_ACK, 1);
      } else {
        impl->selected = nullptr;
        ++u->stats_.twi_nacks;
        const uint8_t a7 = static_cast<uint8_t>((m.u.twi.addr >> 1) & 0x7F);
        u->stats_.nacked[a7 >> 6] |= uint64_t{1} << (a7 & 63);
        impl->reply(TWI_COND_ACK, 0);  // SDA stays high: NACK (clears an ACK left from the previous byte)
      }
    } else if (msg & TWI_COND_WRITE) {
      ++u->stats_.twi_bytes;
      const bool ack = impl->selected && impl->selected->write(m.u.twi.data);
      impl->reply(TWI_COND_ACK, ack ? 1 : 0);
    } else if (msg & TWI_COND_READ) {
      ++u->stats_.twi_bytes;
      const uint8_t b = impl->selected ? impl->selected->read() : 0xFF;  // nobody drives SDA: it reads high
      impl->reply(TWI_COND_READ, b);
    }
  }

  static void onUart(avr_irq_t*, uint32_t value, void* param) {
    Uno* u = static_cast<Impl*>(param)->self;
    const char c = static_cast<char>(value & 0xFF);
    ++u->stats_.uart_bytes;
    u->serial_ += c;
    if (c == '\n') {
      if (u->on_line) u->on_line(u->line_, static_cast<Impl*>(param)->avr->cycle);
      u->line_.clear();
    } else if (c != '\r') {
      u->line_ += c;
    }
  }

  void drive(int pin, bool high) {
    const char port = pin < 8 ? 'D' : 'B';
    const int bit = pin < 8 ? pin : pin - 8;
    avr_raise_irq(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(port), bit), high ? 1 : 0);
  }

  void runTo(uint64_t target, const std::string& where) {
    while (avr->cycle < target) {
      const uint32_t from = avr->pc;
      const int st = avr_run(avr);  // one instruction (and the timers due)
      // Called from main() (not a return from an interrupt taken at loop()'s first instruction).
      if (avr->pc == loop_pc && loop_pc && from >= main_pc && from < main_pc + 256) loopEntered();
      if (avr->pc == 0 && from != 0) ++self->stats_.resets;
      if (st == cpu_Done || st == cpu_Crashed || st == cpu_Stopped) {
        char msg[160];
        std::snprintf(msg, sizeof(msg), ": the AVR %s at cycle %llu (PC 0x%04X)",
                      st == cpu_Crashed ? "crashed" : "stopped", static_cast<unsigned long long>(avr->cycle),
                      static_cast<unsigned>(avr->pc));
        throw std::runtime_error(where + msg);
      }
    }
  }
  std::string elf;
};

Uno::Uno(const std::string& elf_path) : impl_(std::make_unique<Impl>()) {
  Impl& i = *impl_;
  i.self = this;
  i.elf = elf_path;
  static std::once_flag quiet;
  std::call_once(quiet, [] {  // simavr's messages ("Loaded 7012 .text ...") go nowhere; failures are exceptions
    avr_global_logger_set([](avr_t*, const int, const char*, va_list) {});
  });
  if (elf_read_firmware(elf_path.c_str(), &i.fw) != 0) throw std::runtime_error(elf_path + ": not an AVR ELF file");
  i.avr = avr_make_mcu_by_name("atmega328p");
  if (!i.avr) throw std::runtime_error("simavr has no atmega328p core");
  avr_init(i.avr);
  i.avr->log = LOG_NONE;
  i.fw.frequency = static_cast<uint32_t>(kUnoHz);
  i.fw.vcc = i.fw.avcc = i.fw.aref = 5000;
  avr_load_firmware(i.avr, &i.fw);
  for (uint32_t k = 0; k < i.fw.symbolcount; ++k)
    if (i.fw.symbol[k]) {
      if (std::strcmp(i.fw.symbol[k]->symbol, "loop") == 0) i.loop_pc = i.fw.symbol[k]->addr;
      if (std::strcmp(i.fw.symbol[k]->symbol, "main") == 0) i.main_pc = i.fw.symbol[k]->addr;
    }
  if (!i.main_pc) i.loop_pc = 0;
  i.avr->frequency = static_cast<uint32_t>(kUnoHz);
  i.avr->vcc = i.avr->avcc = i.avr->aref = 5000;
  i.avr->log = LOG_NONE;
  for (avr_io_t* io = i.avr->io_port; io; io = io->next)
    if (io->kind && std::strcmp(io->kind, "twi") == 0) i.twi_io = io;
  if (!i.twi_io) throw std::runtime_error("simavr's atmega328p has no TWI");
  {
    std::lock_guard<std::mutex> lock(twi_mu);
    twi_modules.emplace_back(i.twi_io, &i.sla_w);
  }
  i.twi_in = avr_io_getirq(i.avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT);
  avr_irq_register_notify(avr_io_getirq(i.avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT), Impl::onTwi, &i);
  uint32_t flags = 0;
  avr_ioctl(i.avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~static_cast<uint32_t>(AVR_UART_FLAG_STDIO);
  avr_ioctl(i.avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  avr_irq_register_notify(avr_io_getirq(i.avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), Impl::onUart, &i);
  for (int c = 0; c < 6; ++c) i.adc[c] = avr_io_getirq(i.avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + c);
  // Inputs nobody presses read high (INPUT_PULLUP).
  for (int pin = 2; pin <= 13; ++pin) i.drive(pin, true);
}

Uno::~Uno() {
  {
    std::lock_guard<std::mutex> lock(twi_mu);
    twi_modules.erase(std::remove_if(twi_modules.begin(), twi_modules.end(),
                                     [&](const auto& m) { return m.first == impl_->twi_io; }),
                      twi_modules.end());
  }
  if (impl_->avr) {
    avr_terminate(impl_->avr);
    std::free(impl_->avr);
  }
  std::free(impl_->fw.flash);
  std::free(impl_->fw.eeprom);
}

void Uno::attach(uint8_t address7, I2cDevice* device) { impl_->devices[address7] = device; }

void Uno::setAnalogMillivolts(int channel, double mv) {
  if (channel < 0 || channel > 5) throw std::invalid_argument("analog channel out of A0..A5");
  // The datasheet's conversion is ADC = Vin 1024 / Vref (§24.7); simavr 1.6 computes Vin 1023 / Vref: scale by
  // 1024/1023 so that the counts are the datasheet's.
  const double v = std::clamp(mv, 0.0, 5000.0) * 1024.0 / 1023.0;
  avr_raise_irq(impl_->adc[channel], static_cast<uint32_t>(v + 0.5));
}

void Uno::setDigitalPin(int pin, bool high, uint64_t cycle) {
  if (pin < 0 || pin > 13) throw std::invalid_argument("digital pin out of 0..13");
  if (cycle <= impl_->avr->cycle) return impl_->drive(pin, high);
  auto& v = impl_->pins;
  const Impl::PinEvent e{cycle, pin, high};
  v.insert(std::upper_bound(v.begin(), v.end(), e, [](const auto& a, const auto& b) { return a.cycle < b.cycle; }), e);
}

void Uno::advanceTo(uint64_t cycle) {
  Impl& i = *impl_;
  while (!i.pins.empty() && i.pins.front().cycle <= cycle) {
    const Impl::PinEvent e = i.pins.front();
    i.runTo(e.cycle, i.elf);
    i.drive(e.pin, e.high);
    i.pins.erase(i.pins.begin());
  }
  i.runTo(cycle, i.elf);
}

uint64_t Uno::cycle() const { return impl_->avr->cycle; }

uint8_t Uno::data(uint16_t address) const { return impl_->avr->data[address]; }

double Uno::baud() const {
  const uint8_t* d = impl_->avr->data;
  if (!(d[0xC1] & 0x08)) return 0;  // UCSR0B.TXEN0: the transmitter is off
  const unsigned ubrr = static_cast<unsigned>(d[0xC4]) | (static_cast<unsigned>(d[0xC5] & 0x0F) << 8);
  return kUnoHz / ((d[0xC0] & 0x02 ? 8.0 : 16.0) * (ubrr + 1));  // ATmega328p §20.3.1 (U2X0 in UCSR0A)
}

}  // namespace imubench::avr
