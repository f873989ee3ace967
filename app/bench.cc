#include "app/bench.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace imubench {

namespace {

std::string capture(const std::string& cmd) {
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run: " + cmd);
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  const int rc = ::pclose(p);
  if (rc != 0) throw std::runtime_error("failed (" + std::to_string(rc) + "): " + cmd);
  return out;
}

// text, data, bss of an ELF (avr-size's Berkeley format).
void elfSize(const std::string& elf, long& flash, long& ram) {
  std::istringstream ss(capture("avr-size '" + elf + "' | tail -1"));
  long text = 0, data = 0, bss = 0;
  ss >> text >> data >> bss;
  if (!ss) throw std::runtime_error("cannot read avr-size output for " + elf);
  flash = text + data;
  ram = data + bss;
}

}  // namespace

int runBench(const std::string& json_path) {
  const std::string fw = std::string(IMUBENCH_BUILD_DIR) + "/firmware";
  const std::string out = capture("simavr -m atmega328p -f 16000000 '" + fw + "/avr/cycle_bench.elf' 2>&1");
  std::map<std::string, long> cycles;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    std::string clean;
    for (size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '\x1b') {
        while (i < line.size() && line[i] != 'm') ++i;
        continue;
      }
      clean += line[i];
    }
    std::istringstream ss(clean);
    std::string tag, name;
    long c = 0;
    if (ss >> tag >> name >> c && tag == "cycles") cycles[name] = c;
  }
  if (cycles.empty()) throw std::runtime_error("the AVR cycle bench printed no result:\n" + out);
  long flash = 0, ram = 0, bench_flash = 0, bench_ram = 0;
  elfSize(fw + "/arduino/ImubenchRig.elf", flash, ram);
  elfSize(fw + "/avr/cycle_bench.elf", bench_flash, bench_ram);

  const double clock = 16e6;
  nlohmann::ordered_json avr;
  avr["clock_hz"] = 16000000;
  std::printf("ATmega328p at 16 MHz (simavr), -Os\n%-20s %10s %12s %9s %9s %9s\n", "estimator", "cycles", "max rate Hz",
              "CPU@104", "CPU@250", "CPU@416");
  for (const auto& [name, c] : cycles) {
    avr["cycles_per_update"][name] = c;
    avr["max_rate_hz"][name] = std::round(clock / c * 10) / 10;
    std::printf("%-20s %10ld %12.0f %8.1f%% %8.1f%% %8.1f%%\n", name.c_str(), c, clock / c, 100 * c * 104 / clock,
                100 * c * 250 / clock, 100 * c * 416 / clock);
  }
  avr["flash_bytes"] = flash;
  avr["ram_bytes"] = ram;
  avr["flash_ram_of"] = "estimators/arduino/examples/ImubenchRig (the rig sketch on this library, Wire and Serial included)";
  avr["bench_flash_bytes"] = bench_flash;
  avr["bench_ram_bytes"] = bench_ram;
  std::printf("ImubenchRig sketch: flash %ld / 32256 bytes, RAM %ld / 2048 bytes\n", flash, ram);
  if (!json_path.empty()) {
    nlohmann::ordered_json j;
    j["avr"] = avr;
    std::ofstream f(json_path);
    f << j.dump(2) << "\n";
    f.close();
    if (!f) throw std::runtime_error(json_path + ": write error");
    std::printf("written: %s\n", json_path.c_str());
  }
  return 0;
}

}  // namespace imubench
