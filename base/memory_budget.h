#pragma once
// How much memory one run may spend on what it loads and builds (--memory-limit). Large
// allocations are estimated against it first, so an input declaring 20000×20000 texels or a
// mesh refined to level 8 is refused or reduced with a message instead of exhausting the
// machine.

#include <cstddef>
#include <string>

namespace hds {

// The budget in bytes: what SetMemoryBudget set, else half of the machine's MemAvailable
// (/proc/meminfo) when the process started to ask, else 4 GiB.
size_t MemoryBudgetBytes();
void SetMemoryBudgetBytes(size_t bytes);

// "1.5 GB", "640 MB", "12 KB": for messages.
std::string MemoryText(double bytes);

// Parses "512M", "2G", "1.5G", "4096" (bytes; K, M, G, T are powers of 1024); false when it
// is not a positive size.
bool ParseMemorySize(const std::string& text, size_t* bytes);

}  // namespace hds
