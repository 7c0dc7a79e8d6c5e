#include "base/memory_budget.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace hds {

namespace {

std::atomic<size_t> gBudget{0};  // 0: not set yet

size_t DefaultBudget() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  size_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024 / 2;
  return size_t(4) << 30;
}

}  // namespace

size_t MemoryBudgetBytes() {
  size_t b = gBudget.load();
  if (b == 0) {
    b = DefaultBudget();
    gBudget.store(b);
  }
  return b;
}

void SetMemoryBudgetBytes(size_t bytes) { gBudget.store(bytes); }

std::string MemoryText(double bytes) {
  const char* units[] = {"bytes", "KB", "MB", "GB", "TB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 4) bytes /= 1024.0, ++u;
  char text[32];
  std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return text;
}

bool ParseMemorySize(const std::string& text, size_t* bytes) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(v) || v <= 0) return false;
  double scale = 1;
  const std::string unit(end);
  if (unit == "K" || unit == "k")
    scale = 1024.0;
  else if (unit == "M" || unit == "m")
    scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "g")
    scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "t")
    scale = 1024.0 * 1024 * 1024 * 1024;
  else if (!unit.empty())
    return false;
  const double b = v * scale;
  if (b < 1 || b > 1.8e19) return false;
  *bytes = size_t(b);
  return true;
}

}  // namespace hds
