// Fails a C API call's allocations one after another and checks each failure left the state as it was.
#pragma once

#include <linea/linea.h>

#include <gtest/gtest.h>

#include <string>

#include "support/failing_allocator.h"

namespace linea::test {

// Runs `call` with its 1st, 2nd, ... allocation failing until it succeeds;
// each failure must be LINEA_ERROR_OUT_OF_MEMORY with a message saying so,
// and leave `state()` equal to what it was. Returns how many allocations
// failed before the call succeeded (-1 after a test failure). Calls that
// refine or evaluate pass `osd_leaks` to keep LeakSanitizer quiet about
// OpenSubdiv's own leaks on bad_alloc (LeaksIgnored).
template <typename Call, typename State>
long fail_every_allocation(Call call, State state, bool osd_leaks = false) {
  const LeaksIgnored ignored(osd_leaks);
  const auto before = state();
  for (long n = 1; n < 1000000; ++n) {
    allocations = 0;
    fail_at = n;
    const linea_status status = call();
    fail_at = 0;
    if (status == LINEA_OK) return n - 1;
    EXPECT_EQ(status, LINEA_ERROR_OUT_OF_MEMORY)
        << "allocation " << n << ": " << linea_status_name(status) << ": " << linea_last_error_message();
    EXPECT_NE(std::string(linea_last_error_message()).find("out of memory"), std::string::npos);
    EXPECT_TRUE(state() == before) << "allocation " << n << " failed and the state changed";
    if (::testing::Test::HasFailure()) return -1;
  }
  ADD_FAILURE() << "the call never succeeded";
  return -1;
}

}  // namespace linea::test
