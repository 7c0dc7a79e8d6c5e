// Every fuzz target runs under libFuzzer's -rss_limit_mb=2048 (tools/fuzz.sh). The readers'
// memory budget defaults to half the machine's free memory, which on a large machine is above
// that limit, so an input declaring a 2.5 GB array would be killed by libFuzzer instead of
// refused by the reader. A 512 MB budget keeps the refusal, the behaviour under test, in
// reach on every machine.

#include <cstddef>

#include "base/memory_budget.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hds::SetMemoryBudgetBytes(size_t(512) << 20);
  return 0;
}
